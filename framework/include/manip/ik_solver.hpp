// Role `ik_solver`: a tool pose -> every joint solution inside the limits it finds. Planar
// solvers answer poses in the table plane (solve); spatial ones poses in 3-D (solvePose).
#pragma once

#include <array>
#include <string>

#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

enum class IkFailure {
  none,
  too_far,
  too_close,
  joint_limits,
  invalid_target,
  unsupported_goal,  // a planar pose for a spatial solver, or a 3-D pose a planar one cannot take
  not_converged      // a numeric solver found no solution within its budget
};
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

// Reorders `solutions` so the one nearest `seed` (smallest largest joint change) comes first,
// and so on outwards; branches move with their solutions.
MANIP_API void sortNearest(IkSolutions& solutions, const JointVector& seed);

// A goal for the tool frame in the base frame: a position, and an orientation unless
// `position_only` (the tool may then point any way).
struct PoseGoal {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  bool position_only = false;
};

class MANIP_API IkSolver : public Plugin {
 public:
  static constexpr const char* kRole = "ik_solver";

  // Every solution for a tool pose in the table plane. A spatial solver answers
  // unsupported_goal.
  virtual void solve(const PlanarPose& tool, IkSolutions& out) const = 0;

  // Solutions for a tool pose in 3-D, the one nearest `seed` (largest joint change) first, so
  // a caller that takes the first stays on the seed's branch where it can. A planar solver
  // takes goals at its tool's height turned only about +z; the default answers
  // unsupported_goal.
  virtual void solvePose(const PoseGoal& goal, const JointVector& seed, IkSolutions& out) const;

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
