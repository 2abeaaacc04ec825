// Role `motion_constraint`: whether a small step keeps a carried object, and a repaired step
// when it does not (the seed's c-bracket predicate and CreateNewQ).
#pragma once

#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

class MANIP_API MotionConstraint : public Plugin {
 public:
  static constexpr const char* kRole = "motion_constraint";

  // Is moving from `from` to `to` (a short step) admissible?
  virtual bool admissible(const JointVector& from, const JointVector& to) const = 0;
  // A replacement for an inadmissible step from `from` towards `goal`. Returns false when no
  // repair exists (for example no IK solution on the same branch); `repaired` is then unused.
  virtual bool repair(const JointVector& from, const JointVector& goal,
                      JointVector& repaired) const = 0;
};

}  // namespace manip
