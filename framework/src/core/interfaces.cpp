// What belongs to the role interfaces themselves: their destructors (one home for each vtable
// and its type info, so objects and exceptions cross plugin boundaries safely), their enums by
// name, and IK's search for a nearby heading that every IK solver inherits.
#include "manip/collision_world.hpp"
#include "manip/ik_solver.hpp"
#include "manip/planner.hpp"
#include "manip/plugin_loader.hpp"

namespace manip {

Plugin::~Plugin() = default;

CollisionWorld::SegmentCheck CollisionWorld::checkSegment(const JointVector& from,
                                                          const JointVector& to, int steps) const {
  SegmentCheck result;
  result.collides = coarseToFine(steps, [&](int k) {
    ++result.checked;
    return inCollision(from + (to - from) * (static_cast<double>(k) / steps));
  });
  return result;
}
PluginError::~PluginError() = default;

const char* toString(IkFailure failure) {
  switch (failure) {
    case IkFailure::none:
      return "none";
    case IkFailure::too_far:
      return "target out of reach (too far)";
    case IkFailure::too_close:
      return "target out of reach (too close to the base)";
    case IkFailure::joint_limits:
      return "every solution violates the joint limits";
    case IkFailure::invalid_target:
      return "target is not a finite pose";
    case IkFailure::unsupported_goal:
      return "the IK solver does not take this kind of goal";
    case IkFailure::not_converged:
      return "no solution found within the solver's budget";
  }
  return "?";
}

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::solved:
      return "solved";
    case PlanStatus::start_invalid:
      return "start_invalid";
    case PlanStatus::goals_invalid:
      return "goals_invalid";
    case PlanStatus::iteration_limit:
      return "iteration_limit";
    case PlanStatus::time_limit:
      return "time_limit";
    case PlanStatus::cancelled:
      return "cancelled";
  }
  return "?";
}

void sortNearest(IkSolutions& solutions, const JointVector& seed) {
  std::array<double, IkSolutions::kCapacity> jump{};
  for (int s = 0; s < solutions.count; ++s)
    jump[s] =
        seed.size() == solutions.q[s].size() ? (solutions.q[s] - seed).cwiseAbs().maxCoeff() : 0.0;
  // Insertion sort: at most 16 entries, and it keeps equally near ones in their order.
  for (int i = 1; i < solutions.count; ++i)
    for (int k = i; k > 0 && jump[k] < jump[k - 1]; --k) {
      std::swap(jump[k], jump[k - 1]);
      std::swap(solutions.q[k], solutions.q[k - 1]);
      std::swap(solutions.branch[k], solutions.branch[k - 1]);
    }
}

void IkSolver::solvePose(const PoseGoal& goal, const JointVector& seed, IkSolutions& out) const {
  (void)goal, (void)seed;
  out.count = 0;
  out.failure = IkFailure::unsupported_goal;
}

double IkSolver::solveRelaxedHeading(const PlanarPose& tool, double step, double max_offset,
                                     IkSolutions& out) const {
  solve(tool, out);
  if (!out.empty() || step <= 0.0) return tool.heading;
  const IkFailure exact_failure = out.failure;
  for (double offset = step; offset <= max_offset + 1e-12; offset += step) {
    for (double sign : {1.0, -1.0}) {
      PlanarPose candidate = tool;
      candidate.heading = wrapAngle(tool.heading + sign * offset);
      solve(candidate, out);
      if (!out.empty()) return candidate.heading;
    }
  }
  out.count = 0;
  out.failure = exact_failure;
  return tool.heading;
}

bool IkSolver::nearestSolution(const PlanarPose& tool, double max_jump, JointVector& q) const {
  IkSolutions solutions;
  solve(tool, solutions);
  int best = -1;
  double best_jump = max_jump;
  for (int s = 0; s < solutions.count; ++s) {
    const double jump = (solutions.q[s] - q).cwiseAbs().maxCoeff();
    if (jump <= best_jump) {
      best_jump = jump;
      best = s;
    }
  }
  if (best < 0) return false;
  q = solutions.q[best];
  return true;
}

}  // namespace manip
