// The phases each request type is made of, in order: grasp; move (grasp, deliver, disengage,
// tried branch by branch); rest; sweep.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "session.hpp"

namespace manip::grasper_detail {
namespace {

// How far through a move a failure got: holding the piece, carrying it, leaving it.
int stage(const std::string& failed_step) {
  if (failed_step.empty()) return -1;
  if (failed_step == toString(PhaseKind::disengage)) return 2;
  return failed_step.starts_with(toString(PhaseKind::deliver)) ? 1 : 0;
}

}  // namespace

Session::Session(Robot& robot, const GrasperOptions& options, const Scene& scene,
                 const Request& request)
    : robot_(robot),
      arm_(robot.arm()),
      ik_(robot.ik()),
      options_(options),
      scene_(scene),
      request_(request),
      world_(planningWorld(robot.world(), scene, options.padding)),
      deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(request.time_limit))) {
  result_.request = request.type;
  start_ = scene.arm ? *scene.arm : JointVector::Zero(arm_.dof());
}

std::unique_ptr<CollisionWorld> planningWorld(const CollisionWorld& base, const Scene& scene,
                                              double padding) {
  // Every object inflated a little, so a plan does not graze.
  std::unique_ptr<CollisionWorld> world = base.clone();
  for (const auto& object : scene.objects) {
    ObjectSpec padded = object.spec;
    padded.padding += padding;
    world->addObject(padded);
  }
  return world;
}

GraspResult Session::run() {
  if (validate() && startFree()) {
    switch (request_.type) {
      case RequestType::move_to:
      case RequestType::check_movable:
        moveTo();
        break;
      case RequestType::grasp:
      case RequestType::check_graspable:
        graspOnly();
        break;
      case RequestType::rest:
        rest();
        break;
      case RequestType::sweep:
        sweep();
        break;
      case RequestType::move_joints:
        moveJoints();
        break;
      case RequestType::move_pose:
        movePose();
        break;
    }
  }
  result_.ok = result_.error == ErrorKind::none;
  return result_;
}

void Session::graspOnly() {
  std::vector<GraspCandidate> candidates;
  if (!graspCandidates(candidates, std::nullopt)) return;
  if (auto phase = graspPhase(candidates, 0)) result_.phases.push_back(std::move(*phase));
}

void Session::moveTo() {
  const Eigen::Vector2d from(object_->spec.pose.x, object_->spec.pose.y), to = *request_.target;
  const double travel = std::atan2(to.y() - from.y(), to.x() - from.x());
  std::vector<GraspCandidate> candidates;
  if (!graspCandidates(candidates, travel)) return;
  std::vector<Hold> goals;
  if (!deliverGoals(travel, goals)) return;
  std::vector<int> branches;
  for (const auto& c : candidates)
    if (std::find(branches.begin(), branches.end(), c.hold.branch) == branches.end())
      branches.push_back(c.hold.branch);
  // A first round gives each branch a tenth of the time, so a branch where the piece cannot
  // be pushed through does not hold up one where it can; a second round shares what is left
  // among the branches that ran out of their time. A branch whose planner gave a definite
  // answer (a spent search, an iteration limit) is not planned again: it would answer the same.
  std::vector<char> again(branches.size(), 1);
  GraspResult deepest;  // the failure that got furthest through the move, to report
  for (const double first_share : {0.1, 0.0}) {
    for (size_t b = 0; b < branches.size(); ++b) {
      if (!again[b]) continue;
      const double share =
          first_share > 0.0
              ? first_share
              : 1.0 / static_cast<double>(std::count(again.begin() + b, again.end(), 1));
      timed_out_ = false;
      if (auto phases = tryBranch(branches[b], candidates, goals, share)) {
        result_.phases = std::move(*phases);
        return;
      }
      if (result_.error == ErrorKind::timeout) return;
      again[b] = timed_out_;
      if (stage(result_.failed_step) >= stage(deepest.failed_step)) deepest = result_;
    }
    ++round_;
  }
  if (deepest.error != ErrorKind::none) fail(deepest.error, deepest.failed_step, deepest.message);
  if (result_.error == ErrorKind::none)
    fail(ErrorKind::no_deliver_state, "deliver configurations",
         "no way to hold '" + object_->spec.name +
             "' at the target on the IK branch of any collision-free grasp");
}

std::optional<std::vector<Phase>> Session::tryBranch(int branch,
                                                     const std::vector<GraspCandidate>& candidates,
                                                     const std::vector<Hold>& goals, double share) {
  std::vector<GraspCandidate> held;
  for (const auto& c : candidates)
    if (c.hold.branch == branch) held.push_back(c);
  std::vector<JointVector> reachable;
  for (const auto& goal : goals)
    if (goal.branch == branch) reachable.push_back(goal.q);
  if (reachable.empty()) return std::nullopt;
  result_.error = ErrorKind::none;
  std::vector<Phase> phases;
  // A short delivery is taken, where it can be, by a hold it is a straight push from.
  std::vector<GraspCandidate> straight;
  for (const auto& c : held)
    if (pushesStraight(arm_.toolPose(c.hold.q))) straight.push_back(c);
  std::optional<Phase> grasp;
  if (!straight.empty() && straight.size() < held.size()) {
    grasp = graspPhase(straight, 0, share);
    if (!grasp && result_.error == ErrorKind::timeout) return std::nullopt;
    if (!grasp) {  // the other holds may still do: this failure is not the branch's
      clearError();
      timed_out_ = false;
    }
  }
  if (!grasp) grasp = graspPhase(held, 0, share);
  if (grasp) {
    const JointVector grasped = grasp->path.back();  // the approach ends in the hold
    phases.push_back(std::move(*grasp));
    if (deliver(grasped, reachable, share, phases)) return phases;
  }
  // The piece is put back where it was, for the next branch.
  world_->setObjectMode(object_->spec.name, ObjectMode::obstacle, JointVector::Zero(arm_.dof()));
  world_->moveObject(object_->spec.name, object_->spec.pose);
  return std::nullopt;
}

bool Session::deliver(const JointVector& grasped, std::vector<JointVector> goals, double share,
                      std::vector<Phase>& phases) {
  const std::string& name = object_->spec.name;
  world_->setObjectMode(name, ObjectMode::attached, grasped);
  // A delivery the arm cannot leave (the straight retreat along the fingers blocked, or no way
  // home from its end) is dropped and the delivery planned again to the other goals; with a
  // blocked retreat, every goal whose retreat is blocked goes too.
  for (int attempt = 0; attempt < 3; ++attempt) {
    std::optional<Phase> carry = attempt == 0 ? straightPush(grasped) : std::nullopt;
    if (!carry)
      carry = planPhase(PhaseKind::deliver, grasped, goals, robot_.constraint(),
                        ErrorKind::no_deliver_path, phases.size(), share);
    if (!carry) return false;
    const JointVector delivered = carry->path.back();
    world_->setObjectMode(name, ObjectMode::obstacle, delivered);
    if (request_.rest == RestType::stay) {
      phases.push_back(std::move(*carry));
      return true;
    }
    const Path retreat = retreatFrom(delivered);
    if (!retreat.empty()) {
      const Path& approached = phases.empty() ? Path{} : phases.back().path;
      if (std::optional<Phase> away =
              disengagePhase(retreat, carry->path, approached, phases.size() + 1)) {
        phases.push_back(std::move(*carry));
        phases.push_back(std::move(*away));
        return true;
      }
      if (result_.error == ErrorKind::timeout) return false;
    } else {
      fail(ErrorKind::no_rest_path, toString(PhaseKind::disengage),
           "the fingers cannot back off the piece along their axis at any reachable delivery");
    }
    std::erase_if(goals, [&](const JointVector& g) { return (g - delivered).norm() < 1e-12; });
    if (retreat.empty()) dropBlockedRetreats(grasped, goals);
    world_->moveObject(name, object_->spec.pose);
    world_->setObjectMode(name, ObjectMode::attached, grasped);
    if (goals.empty()) return false;
  }
  return false;
}

void Session::dropBlockedRetreats(const JointVector& grasped, std::vector<JointVector>& goals) {
  // Checked only once a retreat was found blocked, so that a move whose first delivery backs
  // off freely pays nothing for it.
  const std::string& name = object_->spec.name;
  std::erase_if(goals, [&](const JointVector& goal) {
    world_->moveObject(name, object_->spec.pose);
    world_->setObjectMode(name, ObjectMode::attached, grasped);
    world_->setObjectMode(name, ObjectMode::obstacle, goal);  // left where `goal` holds it
    return retreatFrom(goal).empty();
  });
}

JointVector Session::restState() const {
  return request_.rest_state ? *request_.rest_state : JointVector::Zero(arm_.dof());
}

void Session::rest() {
  if ((start_ - restState()).norm() < 1e-12) return;  // already there: nothing to do
  if (auto phase =
          planPhase(PhaseKind::rest, start_, {restState()}, nullptr, ErrorKind::no_rest_path, 0))
    result_.phases.push_back(std::move(*phase));
}

void Session::sweep() {
  JointVector begin = JointVector::Zero(arm_.dof());
  begin[0] = request_.sweep_start;
  if (arm_.dof() >= 3)
    begin[arm_.dof() - 1] = std::copysign(std::numbers::pi / 4, request_.sweep_angle);
  JointVector end = begin;
  end[0] += request_.sweep_angle;
  if (const auto contact = world_->explain(begin)) {
    fail(ErrorKind::no_grasp_state, "sweep start",
         "the sweep's start pose is in collision: " + contact->describe());
    return;
  }
  // A failed sweep keeps the phases planned before it, to show how far it got.
  auto approach =
      planPhase(PhaseKind::approach, start_, {begin}, nullptr, ErrorKind::no_grasp_path, 0);
  if (!approach) return;
  result_.phases.push_back(std::move(*approach));
  for (const auto& object : scene_.objects)
    if (object.movable) world_->setObjectMode(object.spec.name, ObjectMode::ignored, begin);
  if (validator().checkMotion(begin, end) != MotionCheck::valid) {
    const auto contact = world_->explain(end);
    fail(ErrorKind::no_deliver_path, toString(PhaseKind::sweep),
         "the swing of the shoulder is blocked" +
             (contact ? ": " + contact->describe()
                      : std::string(" by a fixed obstacle or the arm itself")));
    return;
  }
  result_.phases.push_back({PhaseKind::sweep, "", {begin, end}, 0.0, {}});
  if (auto back =
          planPhase(PhaseKind::disengage, end, {restState()}, nullptr, ErrorKind::no_rest_path, 2))
    result_.phases.push_back(std::move(*back));
}

}  // namespace manip::grasper_detail
