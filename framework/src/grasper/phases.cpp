// One phase at a time: the planner within the request's time, and the straight tool lines that
// start (approach) and end (retreat) a carrying move.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "session.hpp"
#include "tool_lines.hpp"

namespace manip::grasper_detail {
namespace {

// Iterations of the first, quick try at a way home from a delivery (the budget is for the
// planner's iteration count; the native planner makes about 300 000 a second here).
constexpr int kQuickIterations = 20000;
// How far off the fingers a short delivery may point to be pushed straight: well inside the
// push rule's 40 deg.
constexpr double kStraightPushCone = 20.0 * std::numbers::pi / 180.0;

}  // namespace

double Session::remaining() const {
  return std::chrono::duration<double>(deadline_ - Clock::now()).count();
}

void Session::clearError() {
  result_.error = ErrorKind::none;
  result_.failed_step.clear();
  result_.message.clear();
}

MotionValidator Session::validator(const MotionConstraint* constraint) const {
  return MotionValidator(arm_, *world_, constraint, options_.planning.check_resolution);
}

std::optional<Phase> Session::planPhase(PhaseKind phase, const JointVector& start,
                                        const std::vector<JointVector>& goals,
                                        const MotionConstraint* constraint, ErrorKind kind,
                                        size_t index, double share, int max_iterations) {
  const std::string name = toString(phase);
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
  if (max_iterations > 0)
    problem.parameters.max_iterations = std::min(max_iterations, problem.parameters.max_iterations);
  problem.parameters.seed = request_.seed + static_cast<unsigned>(index) + 1000u * round_;
  // The request's time is the budget: a phase may use all that is left (or its share).
  problem.parameters.time_limit = remaining() * share;
  const PlanningResult planned = robot_.planner().plan(problem);
  const double spent = planned.statistics.planning_time + planned.statistics.smoothing_time;
  result_.planning_time += spent;  // every planner call counts, used or not
  if (planned.solved())
    return Phase{phase, object_ ? object_->spec.name : "", planned.path, spent, planned.statistics};
  if (planned.status == PlanStatus::time_limit) timed_out_ = true;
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

bool Session::pushesStraight(const PlanarPose& held) const {
  const Eigen::Vector2d from(held.x, held.y), to = *request_.target;
  const double length = (to - from).norm();
  if (length < 1e-9 || length > options_.approach_distance) return false;
  if (request_.target_heading &&
      std::abs(wrapAngle(*request_.target_heading - held.heading)) > 1e-9)
    return false;
  const double chord = std::atan2(to.y() - from.y(), to.x() - from.x());
  return std::abs(wrapAngle(chord - held.heading)) <= kStraightPushCone;
}

std::optional<Phase> Session::straightPush(const JointVector& grasped) const {
  if (!pushesStraight(arm_.toolPose(grasped))) return std::nullopt;
  const Eigen::Vector2d to = *request_.target;
  Path line =
      straightToolLine(arm_, ik_, validator(robot_.constraint()), grasped, to, options_.line_step);
  if (line.empty()) return std::nullopt;
  return Phase{PhaseKind::deliver, object_->spec.name, std::move(line), 0.0, {}};
}

std::optional<Phase> Session::graspPhase(const std::vector<GraspCandidate>& candidates,
                                         size_t index, double share) {
  std::vector<JointVector> goals;
  for (const auto& c : candidates) goals.push_back(c.pregrasp);
  const MotionValidator check = validator();
  // A hold whose straight approach turns out blocked is dropped and the grasp planned again.
  for (int attempt = 0; attempt < 4 && !goals.empty(); ++attempt) {
    std::optional<Phase> phase =
        planPhase(PhaseKind::grasp, start_, goals, nullptr, ErrorKind::no_grasp_path, index, share);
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
  fail(ErrorKind::no_grasp_path, toString(PhaseKind::grasp),
       "no reachable hold of '" + object_->spec.name +
           "' has a clear straight approach along the fingers");
  return std::nullopt;
}

Path Session::retreatFrom(const JointVector& q) const {
  return straightToolLine(arm_, ik_, validator(), q, backedOff(arm_.toolPose(q)),
                          options_.line_step);
}

std::optional<Phase> Session::disengagePhase(const Path& retreat, const Path& carried,
                                             const Path& approached, size_t index) {
  // Home from the retreat's end, first with a small budget: the usual way out is open and found
  // within a few hundred iterations, and where it is not (the carry wound the arm round the
  // base, say) a search of the whole budget rarely finds the one narrow way back.
  std::optional<Phase> phase =
      planPhase(PhaseKind::disengage, retreat.back(), {restState()}, nullptr,
                ErrorKind::no_rest_path, index, 1.0, kQuickIterations);
  if (!phase && result_.error != ErrorKind::timeout)
    phase = retracePhase(retreat, carried, approached, index);
  if (!phase && result_.error != ErrorKind::timeout)
    phase = planPhase(PhaseKind::disengage, retreat.back(), {restState()}, nullptr,
                      ErrorKind::no_rest_path, index);
  if (!phase) return std::nullopt;
  phase->path.insert(phase->path.begin(), retreat.begin(), retreat.end() - 1);
  clearError();
  return phase;
}

std::optional<Phase> Session::retracePhase(const Path& retreat, const Path& carried,
                                           const Path& approached, size_t index) {
  // The arm came in along `carried` with the piece in the bracket; with the piece left at the
  // target only the last stretch of that way, around the piece, is blocked. Back along it from
  // the latest configuration that the retreat's end reaches by a straight valid motion, then
  // planned home from where the carry began; failing that, back along the grasp path too (and
  // the way the arm reached the request's start, when known), planned home from the start of
  // each. A piece set down and taken again from another side came in folded among the others:
  // the way home from there is narrow, and the way it came is known.
  const MotionValidator check = validator();
  size_t open = 1;  // carried[0 .. open - 1] is a valid way back to carried[0]
  while (open < carried.size() && check.motionValid(carried[open], carried[open - 1])) ++open;
  size_t k = open;
  while (k-- > 0 && !check.motionValid(retreat.back(), carried[k])) {
  }
  if (k >= open) return std::nullopt;  // wrapped: no carry configuration in straight reach
  Path back{retreat.back()};
  for (size_t j = k + 1; j-- > 1;) back.push_back(carried[j]);
  // Each earlier leg ends where the one after it begins.
  const std::vector<const Path*> legs{&carried, &approached, &way_in_};
  for (size_t leg = 0; leg < legs.size(); ++leg) {
    const Path& l = *legs[leg];
    if (leg > 0) {
      const Path& after = *legs[leg - 1];
      if (l.size() < 2 || (l.back() - after.front()).cwiseAbs().maxCoeff() > 1e-9) break;
      for (size_t j = l.size() - 1; j > 0; --j)
        if (!check.motionValid(l[j], l[j - 1])) return std::nullopt;
      back.push_back(after.front());
      for (size_t j = l.size() - 1; j-- > 1;) back.push_back(l[j]);
    }
    // With a known way in still to go back along, a quick try only: a search that stops on the
    // clock would otherwise spend the time the known way needs.
    const int iterations = leg + 1 < legs.size() && way_in_.size() > 1 ? kQuickIterations : 0;
    std::optional<Phase> home =
        (l.front() - restState()).cwiseAbs().maxCoeff() < 1e-12
            ? Phase{PhaseKind::disengage, object_ ? object_->spec.name : "", {restState()}, 0.0, {}}
            : planPhase(PhaseKind::disengage, l.front(), {restState()}, nullptr,
                        ErrorKind::no_rest_path, index, 1.0, iterations);
    if (home) {
      back.insert(back.end(), home->path.begin(), home->path.end());
      home->path = std::move(back);
      return home;
    }
    if (result_.error == ErrorKind::timeout) return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace manip::grasper_detail
