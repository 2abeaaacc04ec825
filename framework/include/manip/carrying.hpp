// The hand model a carrying search shares: how a carried object may move in the table plane,
// and how a plane motion becomes joint waypoints. A motion constraint that knows its hand
// offers a CarryingModel (MotionConstraint::carrying()); planners grow along its moves and map
// them to joints with the one IK follower here, and the constraint stays the judge of every
// straight joint piece. A planner holds no constant of any hand: without a model (no
// constraint, or one that does not describe its moves) it plans in joint space.
#pragma once

#include <type_traits>
#include <vector>

#include "manip/dubins.hpp"
#include "manip/ik_solver.hpp"
#include "manip/motion_constraint.hpp"
#include "manip/types.hpp"

namespace manip {

// The moves of a pushing hand, in the plane of the tool.
struct CarryingModel {
  // rad: the directions of motion off the fingers a push may keep, 0 first.
  std::vector<double> push_offsets{0.0};
  // m, the tightest arc a planner should propose: one the constraint admits when followed by
  // IK points a few millimetres apart (the constraint's own steering may turn tighter).
  double turn_radius = 0.010;
  double max_joint_jump = 0.3;  // rad between neighbouring IK points: more is a branch change
  // rad, the largest turn MotionConstraint::pivot() makes in one go; 0: the hand has none.
  double max_pivot = 0.0;
  // m, the straight pushes along the fingers a pivot makes before and after it turns.
  double pivot_lead_in = 0.0;
  double pivot_lead_out = 0.0;
};

// A forward Dubins path (manip/dubins.hpp) of a car whose heading is the fingers' turned by
// `turn`: the push offset, plus pi for a motion that will be run backwards (traced from its
// end). at() is the bracket's pose, the car's heading turned back.
class FingerDubins {
 public:
  // From the bracket at `from` to the car at `car_to` (its heading the direction of motion).
  FingerDubins(const PlanarPose& from, const PlanarPose& car_to, double radius, double turn,
               int rank = 0)
      : path_(turned(from, turn), car_to, radius, rank), turn_(turn) {}
  // The car's pose for a bracket pose.
  static PlanarPose turned(PlanarPose pose, double by) {
    pose.heading = wrapAngle(pose.heading + by);
    return pose;
  }
  bool valid() const { return path_.valid(); }
  double length() const { return path_.length(); }
  const DubinsPath& path() const { return path_; }
  PlanarPose at(double distance) const { return turned(path_.at(distance), -turn_); }

 private:
  DubinsPath path_;
  double turn_;
};

// The one IK follower: follows a plane curve (`pose_at(distance)`, the tool's pose) from
// `from_distance` to `to_distance` by IK on the branch of `q`, each IK point the solution
// nearest the one before, within `max_joint_jump`. Each straight joint piece between IK points
// must be admissible for `judge` when run the way `motion` says (backward: from the later
// point to the earlier); where it is not, the piece is halved, at most `max_halvings` times
// (near a stretched or folded arm a few IK points are not dense enough). The IK points are
// appended to `waypoints` and `q` becomes the last. False where IK leaves the reach, the limits
// or the branch, or halving does not help; what was appended is then still such a motion.
// `judge` is a MotionConstraint (its admissible()) or a callable of (from, to) that a
// constraint uses for a motion admissible() does not describe alone, such as a pivot's turn.
template <class Judge, class PoseAt>
bool followCurve(const IkSolver& ik, const Judge& judge, const PoseAt& pose_at,
                 double from_distance, double to_distance, Motion motion, double max_joint_jump,
                 int max_halvings, JointVector& q, Path& waypoints) {
  JointVector next = q;
  if (!ik.nearestSolution(pose_at(to_distance), max_joint_jump, next)) return false;
  const auto admits = [&judge](const JointVector& from, const JointVector& to) {
    if constexpr (std::is_base_of_v<MotionConstraint, Judge>)
      return judge.admissible(from, to);
    else
      return judge(from, to);
  };
  const bool ok = motion == Motion::forward ? admits(q, next) : admits(next, q);
  if (!ok) {
    if (max_halvings <= 0) return false;
    const double middle = (from_distance + to_distance) / 2;
    return followCurve(ik, judge, pose_at, from_distance, middle, motion, max_joint_jump,
                       max_halvings - 1, q, waypoints) &&
           followCurve(ik, judge, pose_at, middle, to_distance, motion, max_joint_jump,
                       max_halvings - 1, q, waypoints);
  }
  waypoints.push_back(next);
  q = next;
  return true;
}

}  // namespace manip
