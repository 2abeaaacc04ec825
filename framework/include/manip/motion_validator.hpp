// Validity of configurations and of straight joint-space motions between them: joint limits,
// collisions at a fixed resolution, and the motion constraint on every sub-step. Planners share
// it, so that the native planner and OMPL are held to exactly the same checks.
#pragma once

#include <vector>

#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "manip/motion_constraint.hpp"
#include "manip/types.hpp"

namespace manip {

// Why a motion is not valid, so a planner can tell a step to repair from a step to drop.
enum class MotionCheck { valid, out_of_limits, collision, inadmissible };

class MANIP_API MotionValidator {
 public:
  // `resolution` is the largest change of any joint between two checked configurations.
  MotionValidator(const ArmModel& arm, const CollisionWorld& world,
                  const MotionConstraint* constraint, double resolution);

  bool withinLimits(const JointVector& q) const;
  // Within limits and collision-free.
  bool stateValid(const JointVector& q) const;
  // Every sub-step of the motion from `from` to `to` (executed in that order) within limits,
  // collision-free and, with a constraint, admissible. `from` itself is not checked again.
  MotionCheck checkMotion(const JointVector& from, const JointVector& to) const;
  bool motionValid(const JointVector& from, const JointVector& to) const {
    return checkMotion(from, to) == MotionCheck::valid;
  }

  long collisionChecks() const { return collision_checks_; }
  const MotionConstraint* constraint() const { return constraint_; }
  double resolution() const { return resolution_; }

 private:
  const CollisionWorld& world_;
  const MotionConstraint* constraint_;
  double resolution_;
  JointVector lower_, upper_;
  mutable long collision_checks_ = 0;
};

}  // namespace manip
