// The move itself (steps 3 to 5): grasp and delivery tried branch by branch within the
// request's time, then the disengage.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "grasper_lines.hpp"
#include "grasper_session.hpp"

namespace manip::grasper_detail {

void Session::moveTo() {
  const Eigen::Vector2d from(object_->spec.pose.x, object_->spec.pose.y), to = *request_.target;
  const double travel = std::atan2(to.y() - from.y(), to.x() - from.x());
  std::vector<GraspCandidate> candidates;
  if (!graspCandidates(candidates, travel)) return;
  std::vector<JointVector> goals;
  if (!deliverGoals(travel, goals)) return;
  std::vector<int> goal_branches;  // IK branch of each hold at the target, found once
  for (const auto& g : goals) goal_branches.push_back(branchOf(g));
  std::vector<int> branches;
  for (const auto& c : candidates)
    if (std::find(branches.begin(), branches.end(), c.branch) == branches.end())
      branches.push_back(c.branch);
  // A first round gives each branch a tenth of the time, so a branch where the piece cannot
  // be pushed through does not hold up one where it can; a second round shares what is left.
  for (const double first_share : {0.1, 0.0}) {
    for (size_t b = 0; b < branches.size(); ++b) {
      const double share =
          first_share > 0.0 ? first_share : 1.0 / static_cast<double>(branches.size() - b);
      if (tryBranch(branches[b], candidates, goals, goal_branches, share)) return;
      if (result_.error == ErrorKind::timeout || result_.failed_step == "disengage") return;
    }
    ++round_;
  }
  if (result_.error == ErrorKind::none)
    fail(ErrorKind::no_deliver_state, "deliver configurations",
         "no way to hold '" + object_->spec.name +
             "' at the target on the IK branch of any collision-free grasp");
}

bool Session::tryBranch(int branch, const std::vector<GraspCandidate>& candidates,
                        const std::vector<JointVector>& goals,
                        const std::vector<int>& goal_branches, double share) {
  std::vector<GraspCandidate> held;
  for (const auto& c : candidates)
    if (c.branch == branch) held.push_back(c);
  std::vector<JointVector> reachable;
  for (size_t g = 0; g < goals.size(); ++g)
    if (goal_branches[g] == branch) reachable.push_back(goals[g]);
  if (reachable.empty()) return false;
  const size_t phases = result_.phases.size();
  JointVector grasped;
  result_.error = ErrorKind::none;
  if (graspPhase(held, grasped, share) && deliver(grasped, reachable, share)) return true;
  while (result_.phases.size() > phases) {
    result_.planning_time += result_.phases.back().planning_time;
    result_.phases.pop_back();
  }
  robot_.world().setObjectMode(object_->spec.name, ObjectMode::obstacle,
                               JointVector::Zero(arm_.dof()));
  robot_.world().moveObject(object_->spec.name, object_->spec.pose);
  return false;
}

bool Session::deliver(const JointVector& grasped, std::vector<JointVector> goals, double share) {
  const std::string& name = object_->spec.name;
  robot_.world().setObjectMode(name, ObjectMode::attached, grasped);
  // A goal whose straight retreat turns out blocked is dropped and the delivery planned again.
  for (int attempt = 0; attempt < 3; ++attempt) {
    Path path;
    if (!planPhase("deliver", grasped, goals, robot_.constraint(), ErrorKind::no_deliver_path, path,
                   share))
      return false;
    const JointVector delivered = path.back();
    robot_.world().setObjectMode(name, ObjectMode::obstacle, delivered);
    if (request_.rest == RestType::stay) return true;
    Path retreat = retreatFrom(delivered);
    if (!retreat.empty()) return disengage(retreat);
    result_.planning_time += result_.phases.back().planning_time;
    result_.phases.pop_back();
    std::erase_if(goals, [&](const JointVector& g) { return (g - delivered).norm() < 1e-12; });
    robot_.world().moveObject(name, object_->spec.pose);
    robot_.world().setObjectMode(name, ObjectMode::attached, grasped);
    if (goals.empty()) break;
  }
  return fail(ErrorKind::no_rest_path, "disengage",
              "the fingers cannot back off the piece along their axis at any reachable delivery");
}

bool Session::disengage(const Path& retreat) {
  Path path;
  if (!planPhase("disengage", retreat.back(), {restState()}, nullptr, ErrorKind::no_rest_path,
                 path))
    return false;
  Path& phase = result_.phases.back().path;
  phase.insert(phase.begin(), retreat.begin(), retreat.end() - 1);
  return true;
}

}  // namespace manip::grasper_detail
