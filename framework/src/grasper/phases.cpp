// One phase at a time: the planner within the request's time, and the straight tool lines that
// start (approach) and end (retreat) a carrying move.
#include <algorithm>

#include "session.hpp"
#include "tool_lines.hpp"

namespace manip::grasper_detail {

double Session::remaining() const {
  return std::chrono::duration<double>(deadline_ - Clock::now()).count();
}

MotionValidator Session::validator(const MotionConstraint* constraint) const {
  return MotionValidator(arm_, *world_, constraint, options_.planning.check_resolution);
}

std::optional<Phase> Session::planPhase(const std::string& name, const JointVector& start,
                                        const std::vector<JointVector>& goals,
                                        const MotionConstraint* constraint, ErrorKind kind,
                                        size_t index, double share) {
  const std::string limit = "the request's time limit of " + std::to_string(request_.time_limit);
  if (remaining() <= 0.0) {
    fail(ErrorKind::timeout, name, limit + " s ran out before the " + name + " phase");
    return std::nullopt;
  }
  PlanningProblem problem;
  problem.start = start;
  problem.goals = goals;
  problem.world = world_.get();
  problem.constraint = constraint;
  problem.parameters = options_.planning;
  problem.parameters.seed = request_.seed + static_cast<unsigned>(index) + 1000u * round_;
  // The request's time is the budget: a phase may use all that is left (or its share).
  problem.parameters.time_limit = remaining() * share;
  const PlanningResult planned = robot_.planner().plan(problem);
  const double spent = planned.statistics.planning_time + planned.statistics.smoothing_time;
  result_.planning_time += spent;  // every planner call counts, used or not
  if (planned.solved())
    return Phase{name, object_ ? object_->spec.name : "", planned.path, spent, planned.statistics};
  if (planned.status == PlanStatus::time_limit && remaining() <= 0.0) {
    fail(ErrorKind::timeout, name, limit + " s ran out while planning the " + name + " path");
    return std::nullopt;
  }
  std::string why = planned.message;
  if (const auto contact = world_->explain(start)) {
    noteContact(*contact);
    if (planned.status == PlanStatus::start_invalid) why += " (" + contact->describe() + ")";
  }
  fail(kind, name, "no " + name + " path: " + why);
  return std::nullopt;
}

std::optional<Phase> Session::graspPhase(const std::vector<GraspCandidate>& candidates,
                                         size_t index, double share) {
  std::vector<JointVector> goals;
  for (const auto& c : candidates) goals.push_back(c.pregrasp);
  const MotionValidator check = validator();
  // A hold whose straight approach turns out blocked is dropped and the grasp planned again.
  for (int attempt = 0; attempt < 4 && !goals.empty(); ++attempt) {
    std::optional<Phase> phase =
        planPhase("grasp", start_, goals, nullptr, ErrorKind::no_grasp_path, index, share);
    if (!phase) return std::nullopt;
    const JointVector reached = phase->path.back();
    const auto held = std::find_if(candidates.begin(), candidates.end(), [&](const auto& c) {
      return (c.pregrasp - reached).norm() <= 1e-12;
    });
    if (held != candidates.end()) {
      const PlanarPose pre = arm_.toolPose(held->pregrasp);
      Path approach =
          straightToolLine(arm_, ik_, check, held->hold.q, {pre.x, pre.y}, options_.line_step);
      std::reverse(approach.begin(), approach.end());
      // The line's far end is the same pose as the planner's goal, possibly another of its
      // IK solutions; the two are joined when the motion between them is valid.
      const JointVector& pregrasp = held->pregrasp;
      if (!approach.empty() && (approach.front() - pregrasp).cwiseAbs().maxCoeff() > 1e-9 &&
          check.motionValid(pregrasp, approach.front()))
        approach.insert(approach.begin(), pregrasp);
      if (!approach.empty() && (approach.front() - pregrasp).cwiseAbs().maxCoeff() < 1e-9) {
        phase->path.insert(phase->path.end(), approach.begin() + 1, approach.end());
        return phase;
      }
    }
    std::erase_if(goals, [&](const JointVector& g) { return (g - reached).norm() < 1e-12; });
  }
  fail(ErrorKind::no_grasp_path, "grasp",
       "no reachable hold of '" + object_->spec.name +
           "' has a clear straight approach along the fingers");
  return std::nullopt;
}

Path Session::retreatFrom(const JointVector& q) const {
  return straightToolLine(arm_, ik_, validator(), q, backedOff(arm_.toolPose(q)),
                          options_.line_step);
}

std::optional<Phase> Session::disengagePhase(const Path& retreat, size_t index) {
  std::optional<Phase> phase = planPhase("disengage", retreat.back(), {restState()}, nullptr,
                                         ErrorKind::no_rest_path, index);
  if (phase) phase->path.insert(phase->path.begin(), retreat.begin(), retreat.end() - 1);
  return phase;
}

}  // namespace manip::grasper_detail
