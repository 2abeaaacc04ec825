#include "plane_moves.hpp"

#include <algorithm>
#include <cmath>

#include "manip/planar_chain.hpp"

namespace manip::rrt {
namespace {

// Halvings of one piece before a move is given up: near a stretched or folded arm a few IK
// points are not dense enough for the joint interpolation between them to stay admissible.
constexpr int kMaxHalvings = 6;

}  // namespace

PlaneMoves::PlaneMoves(const ArmModel& arm, const IkSolver& ik, const MotionConstraint& constraint,
                       const PlaneMoveParameters& parameters)
    : arm_(arm),
      ik_(ik),
      constraint_(constraint),
      planar_(arm.planarChain()),
      parameters_(parameters) {
  for (const double offset : parameters_.push_offsets)
    moves_.push_back({parameters_.push_length, offset, 0.0});
  const double arc = parameters_.turn_radius * parameters_.turn_angle;
  moves_.push_back({arc, 0.0, 1.0 / parameters_.turn_radius});
  moves_.push_back({arc, 0.0, -1.0 / parameters_.turn_radius});
}

PlanarPose PlaneMoves::toolPose(const JointVector& q) const {
  return planar_ ? planar_->toolPose(q) : arm_.toolPose(q);
}

PlanarPose PlaneMoves::along(const PlanarPose& from, const PlaneMove& move, double distance) {
  const double direction = from.heading + move.offset;  // of the motion, at the start
  const double k = move.curvature;
  if (std::abs(k) < 1e-12)
    return {from.x + distance * std::cos(direction), from.y + distance * std::sin(direction),
            from.heading};
  const double turned = k * distance;
  return {from.x + (std::sin(direction + turned) - std::sin(direction)) / k,
          from.y + (std::cos(direction) - std::cos(direction + turned)) / k,
          wrapAngle(from.heading + turned)};
}

bool PlaneMoves::follow(const JointVector& q, const PlanarPose& from, const PlaneMove& move,
                        Motion motion, Path& waypoints) const {
  const size_t first = waypoints.size();
  const double turning = std::abs(move.curvature) * move.length;
  const int pieces =
      std::max({1, static_cast<int>(std::ceil(move.length / parameters_.waypoint_spacing)),
                static_cast<int>(std::ceil(turning / parameters_.waypoint_turn))});
  JointVector previous = q;
  for (int k = 1; k <= pieces; ++k) {
    if (!followPiece(from, move, motion, move.length * (k - 1) / pieces, move.length * k / pieces,
                     previous, waypoints, 0)) {
      waypoints.resize(first);
      return false;
    }
  }
  return true;
}

bool PlaneMoves::followPiece(const PlanarPose& from, const PlaneMove& move, Motion motion,
                             double from_distance, double to_distance, JointVector& previous,
                             Path& waypoints, int depth) const {
  const bool forward = motion == Motion::forward;
  JointVector next = previous;
  if (!ik_.nearestSolution(along(from, move, forward ? to_distance : -to_distance),
                           parameters_.max_joint_jump, next))
    return false;
  if (!(forward ? constraint_.admissible(previous, next)
                : constraint_.admissible(next, previous))) {
    if (depth >= kMaxHalvings) return false;
    const double middle = (from_distance + to_distance) / 2;
    return followPiece(from, move, motion, from_distance, middle, previous, waypoints, depth + 1) &&
           followPiece(from, move, motion, middle, to_distance, previous, waypoints, depth + 1);
  }
  waypoints.push_back(next);
  previous = next;
  return true;
}

}  // namespace manip::rrt
