// Validity of configurations and of motions between them: joint limits, collisions at a fixed
// resolution and, with a motion constraint, the motion the constraint steers. Planners share
// it, so that the native planner and OMPL are held to exactly the same checks.
//
// Without a constraint the motion between two configurations is the straight joint-space
// line. With one it is the constraint's steered motion (for the c-bracket: pushes along the
// fingers and tight turns, mapped to joints by IK), whose straight pieces the constraint has
// made admissible; each is checked within limits and collision-free at the resolution. A
// planner's path is then a list of configurations; expand() turns it into the executed one.
#pragma once

#include <span>
#include <vector>

#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "manip/motion_constraint.hpp"
#include "manip/types.hpp"

namespace manip {

// Why a motion is not valid.
enum class MotionCheck { valid, out_of_limits, collision, inadmissible };

class MANIP_API MotionValidator {
 public:
  // `resolution` is the largest change of any joint between two checked configurations.
  MotionValidator(const ArmModel& arm, const CollisionWorld& world,
                  const MotionConstraint* constraint, double resolution);

  bool withinLimits(const JointVector& q) const;
  // Within limits and collision-free.
  bool stateValid(const JointVector& q) const;
  // The motion from `from` to `to` (executed in that order) valid everywhere; `from` itself is
  // not checked again. With `executed`, its waypoints after `from` are appended there.
  MotionCheck checkMotion(const JointVector& from, const JointVector& to,
                          Path* executed = nullptr) const;
  // Straight pieces from `from` through each of `waypoints` in turn, within limits and
  // collision-free (their admissibility is the caller's, who steered them).
  MotionCheck checkPieces(const JointVector& from, std::span<const JointVector> waypoints) const;
  bool motionValid(const JointVector& from, const JointVector& to) const {
    return checkMotion(from, to) == MotionCheck::valid;
  }
  // The executed motion from `from` to `to`: appends its waypoints after `from` (the last is
  // `to`) to `path`. False when the constraint cannot steer between them.
  bool appendMotion(const JointVector& from, const JointVector& to, Path& path) const;
  // A whole path of planner configurations, expanded into executed waypoints.
  bool expand(const Path& configurations, Path& executed) const;

  long collisionChecks() const { return collision_checks_; }
  const MotionConstraint* constraint() const { return constraint_; }
  double resolution() const { return resolution_; }

 private:
  MotionCheck checkStraight(const JointVector& from, const JointVector& to) const;

  const CollisionWorld& world_;
  const MotionConstraint* constraint_;
  double resolution_;
  JointVector lower_, upper_;
  mutable long collision_checks_ = 0;
  mutable Path steered_;  // scratch for the constraint's waypoints
};

}  // namespace manip
