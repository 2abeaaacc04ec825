#include "manip/motion_validator.hpp"

#include <cmath>

namespace manip {

MotionValidator::MotionValidator(const ArmModel& arm, const CollisionWorld& world,
                                 const MotionConstraint* constraint, double resolution)
    : world_(world), constraint_(constraint), resolution_(resolution) {
  if (!(resolution > 0.0)) throw Error("the collision-check resolution must be positive");
  lower_.resize(arm.dof());
  upper_.resize(arm.dof());
  for (int j = 0; j < arm.dof(); ++j) {
    lower_[j] = arm.joints()[j].lower;
    upper_[j] = arm.joints()[j].upper;
  }
}

bool MotionValidator::withinLimits(const JointVector& q) const {
  return (q.array() >= lower_.array()).all() && (q.array() <= upper_.array()).all();
}

bool MotionValidator::stateValid(const JointVector& q) const {
  if (!withinLimits(q)) return false;
  ++collision_checks_;
  return !world_.inCollision(q);
}

MotionCheck MotionValidator::checkMotion(const JointVector& from, const JointVector& to) const {
  if (!withinLimits(to)) return MotionCheck::out_of_limits;  // a box: the whole segment is inside
  const double longest = (to - from).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(longest / resolution_)));
  JointVector previous = from, current = from;
  for (int k = 1; k <= steps; ++k) {
    current = from + (to - from) * (static_cast<double>(k) / steps);
    if (constraint_ && !constraint_->admissible(previous, current))
      return MotionCheck::inadmissible;
    ++collision_checks_;
    if (world_.inCollision(current)) return MotionCheck::collision;
    previous = current;
  }
  return MotionCheck::valid;
}

}  // namespace manip
