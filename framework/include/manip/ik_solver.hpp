// Role `ik_solver`: tool pose in the table plane -> every joint solution inside the limits.
#pragma once

#include <array>
#include <string>

#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

enum class IkFailure { none, too_far, too_close, joint_limits, invalid_target };
const char* toString(IkFailure failure);

// A fixed-capacity answer, so that solving in a planner's loop allocates nothing.
struct IkSolutions {
  static constexpr int kCapacity = 16;
  int count = 0;
  std::array<JointVector, kCapacity> q;
  // Which geometric branch each solution is on (for a 3R arm: +1 elbow-up, -1 elbow-down,
  // 0 fully stretched), so callers can stay on one branch.
  std::array<int, kCapacity> branch{};
  IkFailure failure = IkFailure::none;  // set when count == 0

  bool empty() const { return count == 0; }
};

class MANIP_API IkSolver : public Plugin {
 public:
  static constexpr const char* kRole = "ik_solver";

  virtual void solve(const PlanarPose& tool, IkSolutions& out) const = 0;

  // The heading nearest to tool.heading (searching outwards in `step` increments, up to
  // `max_offset` either way) for which solutions exist; the solutions are left in `out`.
  // Returns the heading used, or leaves out.count == 0 with the reason of the exact heading.
  double solveRelaxedHeading(const PlanarPose& tool, double step, double max_offset,
                             IkSolutions& out) const;

  // The solution for `tool` nearest to `q` (largest joint change), if that change is at most
  // `max_jump`: `q` becomes it. Following a tool path in small steps this way keeps the arm on
  // one branch and stops where the path would make it jump.
  bool nearestSolution(const PlanarPose& tool, double max_jump, JointVector& q) const;
};

}  // namespace manip
