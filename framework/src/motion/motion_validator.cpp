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

MotionCheck MotionValidator::checkMotion(const JointVector& from, const JointVector& to,
                                         Path* executed) const {
  if (!constraint_) {
    const MotionCheck check = checkStraight(from, to);
    if (executed && check == MotionCheck::valid) executed->push_back(to);
    return check;
  }
  steered_.clear();
  if (!constraint_->steer(from, to, Motion::forward, steered_)) return MotionCheck::inadmissible;
  const MotionCheck check = checkPieces(from, steered_);
  if (executed && check == MotionCheck::valid)
    executed->insert(executed->end(), steered_.begin(), steered_.end());
  return check;
}

MotionCheck MotionValidator::checkPieces(const JointVector& from,
                                         std::span<const JointVector> waypoints) const {
  const JointVector* previous = &from;
  for (const JointVector& next : waypoints) {
    if (const MotionCheck check = checkStraight(*previous, next); check != MotionCheck::valid)
      return check;
    previous = &next;
  }
  return MotionCheck::valid;
}

MotionCheck MotionValidator::checkStraight(const JointVector& from, const JointVector& to) const {
  if (!withinLimits(to)) return MotionCheck::out_of_limits;  // a box: the whole segment is inside
  const double longest = (to - from).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(longest / resolution_)));
  const CollisionWorld::SegmentCheck check = world_.checkSegment(from, to, steps);
  collision_checks_ += check.checked;
  return check.collides ? MotionCheck::collision : MotionCheck::valid;
}

bool MotionValidator::appendMotion(const JointVector& from, const JointVector& to,
                                   Path& path) const {
  if (!constraint_) {
    path.push_back(to);
    return true;
  }
  return constraint_->steer(from, to, Motion::forward, path);
}

bool MotionValidator::expand(const Path& configurations, Path& executed) const {
  executed.clear();
  if (configurations.empty()) return true;
  executed.push_back(configurations.front());
  for (size_t k = 1; k < configurations.size(); ++k)
    if (!appendMotion(configurations[k - 1], configurations[k], executed)) return false;
  return true;
}

}  // namespace manip
