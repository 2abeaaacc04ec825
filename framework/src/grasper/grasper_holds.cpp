// Holds: around the object (with a clear approach along the fingers) and at the target
// (with the piece carried in them), the grasp phase, and backing off a delivered piece.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "grasper_lines.hpp"
#include "grasper_session.hpp"

namespace manip::grasper_detail {

bool Session::graspCandidates(std::vector<GraspCandidate>& candidates,
                              std::optional<double> travel) {
  const PlanarPose object = object_->spec.pose;
  IkSolutions solutions, backed;
  int reachable = 0;
  std::optional<Contact> why;
  for (int k = 0; k < headingCount(); ++k) {
    const double heading = -std::numbers::pi + k * options_.heading_step;
    robot_.ik().solve({object.x, object.y, heading}, solutions);
    reachable += solutions.count;
    const Eigen::Vector2d back =
        Eigen::Vector2d(object.x, object.y) -
        options_.approach_distance * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    for (int s = 0; s < solutions.count; ++s) {
      const JointVector& grasp = solutions.q[s];
      if (const auto contact = robot_.world().explain(grasp)) {
        why = contact;
        continue;
      }
      // The backed-off configuration on the same branch; the straight approach between the
      // two is checked only for the hold the planner reaches (graspPhase).
      robot_.ik().solve({back.x(), back.y(), heading}, backed);
      int nearest = -1;
      for (int b = 0; b < backed.count; ++b)
        if ((backed.q[b] - grasp).cwiseAbs().maxCoeff() < 0.5 &&
            (nearest < 0 || (backed.q[b] - grasp).norm() < (backed.q[nearest] - grasp).norm()))
          nearest = b;
      if (nearest < 0 || robot_.world().inCollision(backed.q[nearest])) continue;
      candidates.push_back({grasp, backed.q[nearest], heading, solutions.branch[s]});
    }
  }
  if (reachable == 0)
    return fail(ErrorKind::pickup_unreachable, "grasp configurations",
                "object '" + object_->spec.name + "' at (" + std::to_string(object.x) + ", " +
                    std::to_string(object.y) + ") is out of the arm's reach at every heading");
  if (candidates.empty())
    return fail(ErrorKind::no_grasp_state, "grasp configurations",
                "no collision-free way to hold '" + object_->spec.name + "'" +
                    (why ? " (for example " + why->describe() + ")" : ""));
  // The planner tries a direct connection to the first goals: put the likeliest first.
  auto key = [&](const GraspCandidate& c) {
    const double misalignment = travel ? std::abs(wrapAngle(c.heading - *travel)) : 0.0;
    return std::make_pair(std::round(misalignment / options_.heading_step / 2),
                          (c.pregrasp - start_).norm());
  };
  std::stable_sort(
      candidates.begin(), candidates.end(),
      [&](const GraspCandidate& a, const GraspCandidate& b) { return key(a) < key(b); });
  return true;
}

bool Session::graspPhase(JointVector& grasped, std::optional<double> travel) {
  std::vector<GraspCandidate> candidates;
  if (!graspCandidates(candidates, travel)) return false;
  return graspPhase(candidates, grasped);
}

bool Session::graspPhase(std::vector<GraspCandidate> candidates, JointVector& grasped,
                         double share) {
  std::vector<JointVector> goals;
  for (const auto& c : candidates) goals.push_back(c.pregrasp);
  const MotionValidator check = validator();
  // A hold whose straight approach turns out blocked is dropped and the grasp planned again.
  for (int attempt = 0; attempt < 4 && !goals.empty(); ++attempt) {
    Path path;
    if (!planPhase("grasp", start_, goals, nullptr, ErrorKind::no_grasp_path, path, share))
      return false;
    for (const auto& c : candidates) {
      if ((c.pregrasp - path.back()).norm() > 1e-12) continue;
      Path approach = straightToolLine(arm_, robot_.ik(), check, c.grasp, toolPose2(c.pregrasp),
                                       options_.line_step);
      std::reverse(approach.begin(), approach.end());
      // The line's far end is the same pose as the planner's goal, possibly another of its
      // IK solutions; the two are joined when the motion between them is valid.
      if (!approach.empty() && (approach.front() - c.pregrasp).cwiseAbs().maxCoeff() > 1e-9 &&
          check.motionValid(c.pregrasp, approach.front()))
        approach.insert(approach.begin(), c.pregrasp);
      if (!approach.empty() && (approach.front() - c.pregrasp).cwiseAbs().maxCoeff() < 1e-9) {
        Path& phase = result_.phases.back().path;
        phase.insert(phase.end(), approach.begin() + 1, approach.end());
        grasped = c.grasp;
        return true;
      }
      break;
    }
    result_.planning_time += result_.phases.back().planning_time;
    result_.phases.pop_back();
    std::erase_if(goals, [&](const JointVector& g) { return (g - path.back()).norm() < 1e-12; });
  }
  return fail(ErrorKind::no_grasp_path, "grasp",
              "no reachable hold of '" + object_->spec.name +
                  "' has a clear straight approach along the fingers");
}

Eigen::Vector2d Session::toolPose2(const JointVector& q) const {
  const PlanarPose p = toolPose(arm_, q);
  return {p.x, p.y};
}

void Session::graspOnly() {
  JointVector grasped;
  graspPhase(grasped);
}

int Session::branchOf(const JointVector& q) const {
  const PlanarPose tool = toolPose(arm_, q);
  IkSolutions solutions;
  robot_.ik().solve(tool, solutions);
  int best = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (int s = 0; s < solutions.count; ++s)
    if (const double d = (solutions.q[s] - q).norm(); d < nearest) {
      nearest = d;
      best = solutions.branch[s];
    }
  return best;
}

bool Session::deliverGoals(double travel, std::vector<JointVector>& goals) {
  const Eigen::Vector2d to = *request_.target;
  const std::string& name = object_->spec.name;
  robot_.world().moveObject(name, {to.x(), to.y(), object_->spec.pose.heading});
  const bool found = holdsAtTarget(travel, goals);
  robot_.world().setObjectMode(name, ObjectMode::obstacle, JointVector::Zero(arm_.dof()));
  robot_.world().moveObject(name, object_->spec.pose);
  return found;
}

bool Session::holdsAtTarget(double travel, std::vector<JointVector>& goals) {
  const Eigen::Vector2d to = *request_.target;
  const std::string& name = object_->spec.name;
  IkSolutions solutions;
  int reachable = 0;
  std::optional<Contact> why;
  const int headings = request_.target_heading ? 1 : headingCount();
  for (int k = 0; k < headings; ++k) {
    const double heading = request_.target_heading ? *request_.target_heading
                                                   : -std::numbers::pi + k * options_.heading_step;
    robot_.ik().solve({to.x(), to.y(), heading}, solutions);
    reachable += solutions.count;
    for (int s = 0; s < solutions.count; ++s) {
      robot_.world().setObjectMode(name, ObjectMode::attached, solutions.q[s]);
      const auto contact = robot_.world().explain(solutions.q[s]);
      robot_.world().setObjectMode(name, ObjectMode::obstacle, solutions.q[s]);
      if (contact)
        why = contact;
      else if (request_.rest == RestType::stay || canBackOff(solutions.q[s]))
        goals.push_back(solutions.q[s]);
    }
  }
  if (reachable == 0)
    return fail(ErrorKind::dropoff_unreachable, "deliver configurations",
                "target (" + std::to_string(to.x()) + ", " + std::to_string(to.y()) +
                    ") is out of the arm's reach");
  if (goals.empty())
    return fail(ErrorKind::no_deliver_state, "deliver configurations",
                "no collision-free way to hold '" + name + "' at the target" +
                    (why ? " (for example " + why->describe() + ")" : "") +
                    (request_.rest == RestType::settle ? " and back off from it" : ""));
  std::stable_sort(goals.begin(), goals.end(), [&](const JointVector& a, const JointVector& b) {
    return std::abs(wrapAngle(toolPose(arm_, a).heading - travel)) <
           std::abs(wrapAngle(toolPose(arm_, b).heading - travel));
  });
  return true;
}

Eigen::Vector2d Session::backedOff(const JointVector& q) const {
  const PlanarPose tool = toolPose(arm_, q);
  return Eigen::Vector2d(tool.x, tool.y) -
         options_.approach_distance *
             Eigen::Vector2d(std::cos(tool.heading), std::sin(tool.heading));
}

bool Session::canBackOff(const JointVector& q) const {
  const Eigen::Vector2d back = backedOff(q);
  IkSolutions solutions;
  robot_.ik().solve({back.x(), back.y(), toolPose(arm_, q).heading}, solutions);
  for (int s = 0; s < solutions.count; ++s)
    if ((solutions.q[s] - q).cwiseAbs().maxCoeff() < 0.5) return true;
  return false;
}

Path Session::retreatFrom(const JointVector& q) const {
  return straightToolLine(arm_, robot_.ik(), validator(), q, backedOff(q), options_.line_step);
}

}  // namespace manip::grasper_detail
