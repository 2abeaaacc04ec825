// Moving blockers aside, and back, for a move that cannot be made directly: the thesis's future
// work ("move these obstacles aside, grasp or place the target object, then if need be move the
// obstacles back in place"). The move is first tried directly; when that fails, the objects
// seen in the way (then the others near the move's line) are tried one at a time, each pushed
// to the nearest free spot that keeps clear of the move, and the move planned again in the
// scene as it would then be. With `restore` the blocker is pushed back afterwards. Every
// sub-move is an ordinary move of the Grasper: its carrying obeys the push rule and it is
// checked against where every object is at that moment. When no blocker helps, the moved piece
// itself may be set down near the target and taken again from another side: a regrasp (T.
// Lozano-Perez et al., "Handey: a robot system that recognizes, plans, and manipulates", ICRA
// 1987), which lets the arm change its IK branch, as it cannot with the piece in the bracket.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "manip/grasper.hpp"
#include "session.hpp"

namespace manip::grasper_detail {

class RelocationPlanner {
 public:
  RelocationPlanner(Robot& robot, const GrasperOptions& options, const Scene& scene,
                    const Request& request);
  GraspResult plan();

 private:
  struct SubMove {
    bool capped = true;             // at most max_attempt_time
    std::optional<RestType> rest;   // replaces the sub-move's own (a piece set down to be taken
                                    // again stays in the bracket: the arm goes on from there)
    Path way_in;                    // how the arm reached the scene's arm pose (Session::setWayIn)
    std::optional<double> heading;  // the bracket's at the target (else any)
    std::vector<std::string>* blockers = nullptr;  // out: the objects seen in the way
  };
  // One plain move in `scene` (no relocation), within `share` of the time left.
  GraspResult move(const Scene& scene, const std::string& object, const Eigen::Vector2d& to,
                   double share, const SubMove& how);
  // Blockers to try: movable objects that free the most holds (at the piece and, with the piece
  // carried, at the target) when out of the way, then those seen in the way, then those near
  // the move's line.
  std::vector<const SceneObject*> candidates(const std::vector<std::string>& seen) const;
  // For each object, how many holds are free with it out of the way and not with it there.
  std::vector<int> holdsFreed(const std::vector<const SceneObject*>& objects) const;
  // Free, reachable places for `blocker`, nearest first, clear of the move's line and target.
  std::vector<Eigen::Vector2d> spotsFor(const SceneObject& blocker) const;
  // Headings along which `blocker` can be pushed straight (a free hold and its back-off).
  std::vector<double> pushDirections(const SceneObject& blocker) const;
  bool spotFree(const SceneObject& blocker, const Eigen::Vector2d& p) const;
  // The whole sequence with `blocker` pushed to `spot`, or nullopt; `graspable` false when the
  // blocker could not even be taken.
  std::optional<GraspResult> tryRelocation(const SceneObject& blocker, const Eigen::Vector2d& spot,
                                           bool& graspable);
  // Free, reachable places near the target on `table` to set the moved piece down on the way,
  // those from which a free hold at the target points first.
  std::vector<Eigen::Vector2d> stagingSpots(const Scene& table) const;
  // The move on `table` with the piece set down at `spot` and taken again from another side,
  // or nullopt.
  std::optional<GraspResult> tryStaging(const Scene& table, const Eigen::Vector2d& spot);
  // The first of `spots` the move on `table` works with a set-down at, each listed for the
  // message (with `after`), or nullopt; stops when the time is spent.
  std::optional<GraspResult> setDownAtOne(const Scene& table,
                                          const std::vector<Eigen::Vector2d>& spots,
                                          const std::string& after);
  // The move with one object nearest the arm's base nudged outwards first (nudges.cpp), or
  // nullopt.
  std::optional<GraspResult> tryNudges();
  // The move on `table`, directly or else with a set-down (each named with `after` in the
  // message when nothing works), or nullopt and how the direct move failed.
  std::optional<GraspResult> directOrStaged(const Scene& table, const std::string& after,
                                            std::string& failure);
  double remaining() const;

  Robot& robot_;
  const GrasperOptions& options_;
  const Scene& scene_;
  const Request& request_;
  Clock::time_point deadline_;
  unsigned attempts_ = 0;  // sub-moves planned so far: each with its own seed
  double planning_time_ = 0.0;
  std::vector<std::string> tried_;      // for the message when nothing works: blockers' spots
  std::vector<std::string> set_downs_;  // and places the piece was set down at
  std::vector<std::string> nudged_;     // and objects nudged
};

// "(x, y)" in metres, for messages.
std::string pointText(const Eigen::Vector2d& p);
// The radius of a circle around the object's footprint.
double footprintRadius(const ObjectSpec& spec);
Eigen::Vector2d positionOf(const SceneObject& object);

// Whether the tool reaches `p` at one of 8 headings at least.
bool withinReach(const IkSolver& ik, const Eigen::Vector2d& p);
// The table after `phases` moved `object` (planned, not seen): it where they left it, the arm
// where the last phase ends.
Scene tableAfter(const ArmModel& arm, const Scene& before, const std::string& object,
                 const std::vector<Phase>& phases);

// Where `object` ends after the phases of its move: carried from its hold at the grasp phase's
// end to the deliver phase's end.
PlanarPose movedPose(const ArmModel& arm, const PlanarPose& before,
                     const std::vector<Phase>& phases);

}  // namespace manip::grasper_detail
