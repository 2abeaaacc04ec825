// Role `motion_constraint`: whether a small step keeps a carried object, and a repaired step
// when it does not (the seed's c-bracket predicate and CreateNewQ).
#pragma once

#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

// Which way a step will be executed. A tree grown from the goal adds steps that the robot
// will later run backwards, from the new node to the node it grew from.
enum class Motion { forward, backward };

class MANIP_API MotionConstraint : public Plugin {
 public:
  static constexpr const char* kRole = "motion_constraint";

  // Is executing the short step from `from` to `to` admissible?
  virtual bool admissible(const JointVector& from, const JointVector& to) const = 0;
  // A replacement for an inadmissible step that grows from `from` towards `goal` (CreateNewQ).
  // For Motion::forward the robot will run from -> repaired, for backward repaired -> from;
  // the repair must be admissible that way. Returns false when there is none (no IK solution
  // near `from`, say); `repaired` is then unspecified.
  virtual bool repair(const JointVector& from, const JointVector& goal, Motion motion,
                      JointVector& repaired) const = 0;
};

}  // namespace manip
