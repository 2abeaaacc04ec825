// Holds: around the object (with a clear approach along the fingers) and at the target (with
// the piece carried in them), both from one sampling of IK around a point.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "session.hpp"

namespace manip::grasper_detail {

HoldSample Session::sampleHolds(
    const Eigen::Vector2d& point, const std::vector<double>& headings,
    const std::function<std::optional<Contact>(const JointVector&)>& contactOf) {
  HoldSample sample;
  IkSolutions solutions;
  for (const double heading : headings) {
    ik_.solve({point.x(), point.y(), heading}, solutions);
    sample.reachable += solutions.count;
    for (int s = 0; s < solutions.count; ++s) {
      if (auto contact = contactOf(solutions.q[s])) {
        noteContact(*contact);
        sample.why = std::move(contact);
      } else
        sample.holds.push_back({solutions.q[s], heading, solutions.branch[s]});
    }
  }
  return sample;
}

void Session::noteContact(const Contact& contact) {
  for (const std::string* body : {&contact.first, &contact.second}) {
    if (!body->starts_with("object:")) continue;
    const std::string name = body->substr(7);
    if (std::find(blockers_.begin(), blockers_.end(), name) == blockers_.end())
      blockers_.push_back(name);
  }
}

std::vector<double> sampledHeadings(double step) {
  const int count = std::max(1, static_cast<int>(std::round(2 * std::numbers::pi / step)));
  std::vector<double> headings;
  for (int k = 0; k < count; ++k) headings.push_back(-std::numbers::pi + k * step);
  return headings;
}

std::vector<double> Session::allHeadings() const { return sampledHeadings(options_.heading_step); }

bool Session::graspCandidates(std::vector<GraspCandidate>& candidates,
                              std::optional<double> travel) {
  const PlanarPose object = object_->spec.pose;
  const HoldSample sample = sampleHolds({object.x, object.y}, allHeadings(),
                                        [&](const JointVector& q) { return world_->explain(q); });
  for (const Hold& hold : sample.holds) {
    const auto pregrasp = backedOffOnBranch(hold.q, {object.x, object.y, hold.heading});
    if (pregrasp && !world_->inCollision(*pregrasp)) candidates.push_back({hold, *pregrasp});
  }
  if (sample.reachable == 0)
    return fail(ErrorKind::pickup_unreachable, "grasp configurations",
                "object '" + object_->spec.name + "' at (" + std::to_string(object.x) + ", " +
                    std::to_string(object.y) + ") is out of the arm's reach at every heading");
  if (candidates.empty())
    return fail(ErrorKind::no_grasp_state, "grasp configurations",
                "no collision-free way to hold '" + object_->spec.name + "'" +
                    (sample.why ? " (for example " + sample.why->describe() + ")" : ""));
  // The planner tries a direct connection to the first goals: put the likeliest first.
  auto key = [&](const GraspCandidate& c) {
    const double misalignment = travel ? std::abs(wrapAngle(c.hold.heading - *travel)) : 0.0;
    return std::make_pair(std::round(misalignment / options_.heading_step / 2),
                          (c.pregrasp - start_).norm());
  };
  std::stable_sort(
      candidates.begin(), candidates.end(),
      [&](const GraspCandidate& a, const GraspCandidate& b) { return key(a) < key(b); });
  return true;
}

bool Session::deliverGoals(double travel, std::vector<Hold>& goals) {
  const Eigen::Vector2d to = *request_.target;
  const std::string& name = object_->spec.name;
  world_->moveObject(name, {to.x(), to.y(), object_->spec.pose.heading});
  const std::vector<double> headings =
      request_.target_heading ? std::vector<double>{*request_.target_heading} : allHeadings();
  const HoldSample sample = sampleHolds(to, headings, [&](const JointVector& q) {
    world_->setObjectMode(name, ObjectMode::attached, q);
    auto contact = world_->explain(q);
    world_->setObjectMode(name, ObjectMode::obstacle, q);
    return contact;
  });
  world_->setObjectMode(name, ObjectMode::obstacle, JointVector::Zero(arm_.dof()));
  world_->moveObject(name, object_->spec.pose);
  for (const Hold& hold : sample.holds)
    if (request_.rest == RestType::stay || backedOffOnBranch(hold.q, arm_.toolPose(hold.q)))
      goals.push_back(hold);
  if (sample.reachable == 0)
    return fail(ErrorKind::dropoff_unreachable, "deliver configurations",
                "target (" + std::to_string(to.x()) + ", " + std::to_string(to.y()) +
                    ") is out of the arm's reach");
  if (goals.empty())
    return fail(ErrorKind::no_deliver_state, "deliver configurations",
                "no collision-free way to hold '" + name + "' at the target" +
                    (sample.why ? " (for example " + sample.why->describe() + ")" : "") +
                    (request_.rest == RestType::settle ? " and back off from it" : ""));
  auto misalignment = [&](const Hold& hold) { return std::abs(wrapAngle(hold.heading - travel)); };
  std::stable_sort(goals.begin(), goals.end(),
                   [&](const Hold& a, const Hold& b) { return misalignment(a) < misalignment(b); });
  return true;
}

Eigen::Vector2d Session::backedOff(const PlanarPose& tool) const {
  return Eigen::Vector2d(tool.x, tool.y) -
         options_.approach_distance *
             Eigen::Vector2d(std::cos(tool.heading), std::sin(tool.heading));
}

std::optional<JointVector> Session::backedOffOnBranch(const JointVector& q,
                                                      const PlanarPose& tool) const {
  const Eigen::Vector2d back = backedOff(tool);
  IkSolutions solutions;
  ik_.solve({back.x(), back.y(), tool.heading}, solutions);
  std::optional<JointVector> nearest;
  for (int s = 0; s < solutions.count; ++s)
    if ((solutions.q[s] - q).cwiseAbs().maxCoeff() < 0.5 &&
        (!nearest || (solutions.q[s] - q).norm() < (*nearest - q).norm()))
      nearest = solutions.q[s];
  return nearest;
}

}  // namespace manip::grasper_detail
