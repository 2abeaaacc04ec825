#include "manip/grasper.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "grasper_lines.hpp"
#include "manip/motion_validator.hpp"
#include "trajectory_timing.hpp"

namespace manip {
using grasper_detail::straightToolLine;
using grasper_detail::timed;
using grasper_detail::toolPose;
namespace {

using Clock = std::chrono::steady_clock;

// A way to hold the object: the configuration around it and the one backed off along the
// fingers (the straight approach between them is checked once the planner reaches one).
struct GraspCandidate {
  JointVector grasp, pregrasp;
  double heading = 0.0;
  int branch = 0;  // the IK branch: a carried piece cannot change it
};

// One request being planned: the steps of the thesis as methods, each filling the result or
// failing with its error kind.
class Session {
 public:
  Session(Robot& robot, const GrasperOptions& options, const Scene& scene, const Request& request)
      : robot_(robot),
        arm_(robot.arm()),
        options_(options),
        scene_(scene),
        request_(request),
        deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(request.time_limit))) {
    result_.request = request.type;
    start_ = scene.arm ? *scene.arm : JointVector::Zero(arm_.dof());
  }

  GraspResult run() {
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
      }
    }
    for (const Phase& phase : result_.phases) result_.planning_time += phase.planning_time;
    result_.ok = result_.error == ErrorKind::none;
    return result_;
  }

 private:
  bool fail(ErrorKind kind, const std::string& step, const std::string& message) {
    result_.error = kind;
    result_.failed_step = step;
    result_.message = message;
    return false;
  }

  bool validate() {
    const std::string step = "validate request";
    if (start_.size() != arm_.dof())
      return fail(ErrorKind::invalid_request, step,
                  "arm: the scene gives " + std::to_string(start_.size()) +
                      " joint angles, the robot has " + std::to_string(arm_.dof()));
    for (int j = 0; j < arm_.dof(); ++j)
      if (start_[j] < arm_.joints()[j].lower || start_[j] > arm_.joints()[j].upper)
        return fail(ErrorKind::invalid_request, step,
                    "arm: joint '" + arm_.joints()[j].name + "' = " + std::to_string(start_[j]) +
                        " is outside its limits");
    if (!(request_.time_limit > 0.0))
      return fail(ErrorKind::invalid_request, step, "time_limit must be positive");
    const bool needs_object =
        request_.type != RequestType::rest && request_.type != RequestType::sweep;
    const bool needs_target =
        request_.type == RequestType::move_to || request_.type == RequestType::check_movable;
    if (needs_object) {
      if (request_.object.empty())
        return fail(ErrorKind::invalid_request, step,
                    std::string(toString(request_.type)) + " needs 'object'");
      object_ = scene_.find(request_.object);
      if (!object_) {
        std::string known;
        for (const auto& o : scene_.objects) known += (known.empty() ? "" : ", ") + o.spec.name;
        return fail(ErrorKind::invalid_request, step,
                    "object: no object named '" + request_.object +
                        "' in the scene (objects: " + (known.empty() ? "none" : known) + ")");
      }
      if (!object_->movable)
        return fail(ErrorKind::invalid_request, step,
                    "object: '" + request_.object + "' is a fixed obstacle (movable: false)");
    }
    if (needs_target) {
      if (!request_.target)
        return fail(ErrorKind::invalid_request, step,
                    std::string(toString(request_.type)) + " needs 'target'");
      if (!scene_.onTable(*request_.target))
        return fail(ErrorKind::invalid_request, step,
                    "target: (" + std::to_string(request_.target->x()) + ", " +
                        std::to_string(request_.target->y()) + ") is off the table");
    }
    if (request_.rest_state && request_.rest_state->size() != arm_.dof())
      return fail(ErrorKind::invalid_request, step,
                  "rest_state: needs " + std::to_string(arm_.dof()) + " joint angles");
    if (request_.type == RequestType::sweep) {
      const auto& shoulder = arm_.joints()[0];
      const double end = request_.sweep_start + request_.sweep_angle;
      if (request_.sweep_angle == 0.0)
        return fail(ErrorKind::invalid_request, step, "sweep_angle: must not be 0");
      if (request_.sweep_start < shoulder.lower || request_.sweep_start > shoulder.upper ||
          end < shoulder.lower || end > shoulder.upper)
        return fail(ErrorKind::invalid_request, step,
                    "sweep_start/sweep_angle: the shoulder would leave its limits [" +
                        std::to_string(shoulder.lower) + ", " + std::to_string(shoulder.upper) +
                        "]");
    }
    return true;
  }

  bool startFree() {
    if (const auto contact = robot_.world().explain(start_))
      return fail(ErrorKind::start_in_collision, "check start",
                  "the arm starts in collision: " + contact->describe());
    return true;
  }

  double remaining() const {
    return std::chrono::duration<double>(deadline_ - Clock::now()).count();
  }

  // Runs the planner for one phase; false (with `kind`) when it finds no path.
  bool planPhase(const std::string& name, const JointVector& start,
                 const std::vector<JointVector>& goals, const MotionConstraint* constraint,
                 ErrorKind kind, Path& path, double share = 1.0) {
    if (remaining() <= 0.0)
      return fail(ErrorKind::timeout, name,
                  "the request's time limit of " + std::to_string(request_.time_limit) +
                      " s ran out before the " + name + " phase");
    PlanningProblem problem;
    problem.start = start;
    problem.goals = goals;
    problem.world = &robot_.world();
    problem.constraint = constraint;
    problem.parameters = options_.planning;
    problem.parameters.seed =
        request_.seed + static_cast<unsigned>(result_.phases.size()) + 1000u * round_;
    // The request's time is the budget: a phase may use all that is left (or its share).
    problem.parameters.time_limit = remaining() * share;
    const PlanningResult planned = robot_.planner().plan(problem);
    result_.phases.push_back({name, planned.path,
                              planned.statistics.planning_time + planned.statistics.smoothing_time,
                              planned.statistics});
    if (planned.solved()) {
      path = planned.path;
      return true;
    }
    result_.phases.pop_back();
    result_.planning_time += planned.statistics.planning_time;
    if (planned.status == PlanStatus::time_limit && remaining() <= 0.0)
      return fail(ErrorKind::timeout, name,
                  "the request's time limit of " + std::to_string(request_.time_limit) +
                      " s ran out while planning the " + name + " path");
    std::string why = planned.message;
    if (planned.status == PlanStatus::start_invalid)
      if (const auto contact = robot_.world().explain(start))
        why += " (" + contact->describe() + ")";
    return fail(kind, name, "no " + name + " path: " + why);
  }

  MotionValidator validator(const MotionConstraint* constraint = nullptr) const {
    return MotionValidator(arm_, robot_.world(), constraint, options_.planning.check_resolution);
  }

  int headingCount() const {
    return std::max(1, static_cast<int>(std::round(2 * std::numbers::pi / options_.heading_step)));
  }

  // Step 1: configurations with the object inside the bracket, every heading_step, each with
  // a clear straight approach along the fingers.
  // With `travel`, holds whose fingers point the way the piece will go come first: the
  // delivery then starts as a straight push instead of turning the bracket about the piece.
  bool graspCandidates(std::vector<GraspCandidate>& candidates, std::optional<double> travel) {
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

  // Steps 1 and 2: the grasp phase, the planner's path followed by the straight approach.
  bool graspPhase(JointVector& grasped, std::optional<double> travel = std::nullopt) {
    std::vector<GraspCandidate> candidates;
    if (!graspCandidates(candidates, travel)) return false;
    return graspPhase(candidates, grasped);
  }

  bool graspPhase(std::vector<GraspCandidate> candidates, JointVector& grasped,
                  double share = 1.0) {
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

  Eigen::Vector2d toolPose2(const JointVector& q) const {
    const PlanarPose p = toolPose(arm_, q);
    return {p.x, p.y};
  }

  void graspOnly() {
    JointVector grasped;
    graspPhase(grasped);
  }

  // Steps 3 to 5. A carried piece keeps the arm on the IK branch it was grasped on, and a
  // delivery that is impossible on one branch may be a straight push on the other: holds are
  // tried branch by branch, the request's remaining time shared between them.
  void moveTo() {
    const Eigen::Vector2d from(object_->spec.pose.x, object_->spec.pose.y), to = *request_.target;
    const double travel = std::atan2(to.y() - from.y(), to.x() - from.x());
    std::vector<GraspCandidate> candidates;
    if (!graspCandidates(candidates, travel)) return;
    std::vector<JointVector> goals;
    if (!deliverGoals(travel, goals)) return;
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
        if (tryBranch(branches[b], candidates, goals, share)) return;
        if (result_.error == ErrorKind::timeout || result_.failed_step == "disengage") return;
      }
      ++round_;
    }
    if (result_.error == ErrorKind::none)
      fail(ErrorKind::no_deliver_state, "deliver configurations",
           "no way to hold '" + object_->spec.name +
               "' at the target on the IK branch of any collision-free grasp");
  }

  // Grasp and delivery with the arm on one IK branch; on failure the phases are undone and the
  // piece is put back, the error kept.
  bool tryBranch(int branch, const std::vector<GraspCandidate>& candidates,
                 const std::vector<JointVector>& goals, double share) {
    std::vector<GraspCandidate> held;
    for (const auto& c : candidates)
      if (c.branch == branch) held.push_back(c);
    std::vector<JointVector> reachable;
    for (const auto& g : goals)
      if (branchOf(g) == branch) reachable.push_back(g);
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

  int branchOf(const JointVector& q) const {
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

  // Step 3: holds at the target, fingers pointing the way the piece travels first. The piece is
  // checked there as it will be: moved to the target, inside the bracket.
  bool deliverGoals(double travel, std::vector<JointVector>& goals) {
    const Eigen::Vector2d to = *request_.target;
    const std::string& name = object_->spec.name;
    robot_.world().moveObject(name, {to.x(), to.y(), object_->spec.pose.heading});
    const bool found = holdsAtTarget(travel, goals);
    robot_.world().setObjectMode(name, ObjectMode::obstacle, JointVector::Zero(arm_.dof()));
    robot_.world().moveObject(name, object_->spec.pose);
    return found;
  }

  bool holdsAtTarget(double travel, std::vector<JointVector>& goals) {
    const Eigen::Vector2d to = *request_.target;
    const std::string& name = object_->spec.name;
    IkSolutions solutions;
    int reachable = 0;
    std::optional<Contact> why;
    const int headings = request_.target_heading ? 1 : headingCount();
    for (int k = 0; k < headings; ++k) {
      const double heading = request_.target_heading
                                 ? *request_.target_heading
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

  // Steps 4 and 5 from `grasped`, within `share` of the remaining time.
  bool deliver(const JointVector& grasped, std::vector<JointVector> goals, double share) {
    const std::string& name = object_->spec.name;
    robot_.world().setObjectMode(name, ObjectMode::attached, grasped);
    // A goal whose straight retreat turns out blocked is dropped and the delivery planned again.
    for (int attempt = 0; attempt < 3; ++attempt) {
      Path path;
      if (!planPhase("deliver", grasped, goals, robot_.constraint(), ErrorKind::no_deliver_path,
                     path, share))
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

  Eigen::Vector2d backedOff(const JointVector& q) const {
    const PlanarPose tool = toolPose(arm_, q);
    return Eigen::Vector2d(tool.x, tool.y) -
           options_.approach_distance *
               Eigen::Vector2d(std::cos(tool.heading), std::sin(tool.heading));
  }

  // A cheap filter for deliver goals: IK reaches the backed-off pose near `q`.
  bool canBackOff(const JointVector& q) const {
    const Eigen::Vector2d back = backedOff(q);
    IkSolutions solutions;
    robot_.ik().solve({back.x(), back.y(), toolPose(arm_, q).heading}, solutions);
    for (int s = 0; s < solutions.count; ++s)
      if ((solutions.q[s] - q).cwiseAbs().maxCoeff() < 0.5) return true;
    return false;
  }

  Path retreatFrom(const JointVector& q) const {
    return straightToolLine(arm_, robot_.ik(), validator(), q, backedOff(q), options_.line_step);
  }

  // Step 5: after backing off along the fingers (leaving the piece), to the rest state.
  bool disengage(const Path& retreat) {
    Path path;
    if (!planPhase("disengage", retreat.back(), {restState()}, nullptr, ErrorKind::no_rest_path,
                   path))
      return false;
    Path& phase = result_.phases.back().path;
    phase.insert(phase.begin(), retreat.begin(), retreat.end() - 1);
    return true;
  }

  JointVector restState() const {
    return request_.rest_state ? *request_.rest_state : JointVector::Zero(arm_.dof());
  }

  void rest() {
    Path path;
    if ((start_ - restState()).norm() < 1e-12) return;  // already there: nothing to do
    planPhase("rest", start_, {restState()}, nullptr, ErrorKind::no_rest_path, path);
  }

  // The seed's sweep: to the start pose (elbow straight, wrist turned 45 deg towards the
  // sweep), swing the shoulder, then back to rest. Movable objects are what the sweep pushes
  // away, so only fixed ones count during the swing and afterwards.
  void sweep() {
    JointVector begin = JointVector::Zero(arm_.dof());
    begin[0] = request_.sweep_start;
    if (arm_.dof() >= 3)
      begin[arm_.dof() - 1] = std::copysign(std::numbers::pi / 4, request_.sweep_angle);
    JointVector end = begin;
    end[0] += request_.sweep_angle;
    if (const auto contact = robot_.world().explain(begin)) {
      fail(ErrorKind::no_grasp_state, "sweep start",
           "the sweep's start pose is in collision: " + contact->describe());
      return;
    }
    Path path;
    if (!planPhase("approach", start_, {begin}, nullptr, ErrorKind::no_grasp_path, path)) return;
    for (const auto& object : scene_.objects)
      if (object.movable)
        robot_.world().setObjectMode(object.spec.name, ObjectMode::ignored, begin);
    if (validator().checkMotion(begin, end) != MotionCheck::valid) {
      const auto contact = robot_.world().explain(end);
      fail(ErrorKind::no_deliver_path, "sweep",
           "the swing of the shoulder is blocked" +
               (contact ? ": " + contact->describe()
                        : std::string(" by a fixed obstacle or the arm itself")));
      return;
    }
    result_.phases.push_back({"sweep", {begin, end}, 0.0, {}});
    planPhase("disengage", end, {restState()}, nullptr, ErrorKind::no_rest_path, path);
  }

  Robot& robot_;
  const ArmModel& arm_;
  const GrasperOptions& options_;
  const Scene& scene_;
  const Request& request_;
  const SceneObject* object_ = nullptr;
  Clock::time_point deadline_;
  JointVector start_;
  GraspResult result_;
  unsigned round_ = 0;  // attempts at the whole move so far: each plans with other seeds
};

}  // namespace

const char* toString(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::none:
      return "none";
    case ErrorKind::invalid_request:
      return "invalid_request";
    case ErrorKind::no_grasp_state:
      return "no_grasp_state";
    case ErrorKind::no_grasp_path:
      return "no_grasp_path";
    case ErrorKind::no_deliver_state:
      return "no_deliver_state";
    case ErrorKind::no_deliver_path:
      return "no_deliver_path";
    case ErrorKind::no_rest_path:
      return "no_rest_path";
    case ErrorKind::lost_object:
      return "lost_object";
    case ErrorKind::pickup_unreachable:
      return "pickup_unreachable";
    case ErrorKind::dropoff_unreachable:
      return "dropoff_unreachable";
    case ErrorKind::start_in_collision:
      return "start_in_collision";
    case ErrorKind::timeout:
      return "timeout";
    case ErrorKind::actuator_fault:
      return "actuator_fault";
  }
  return "?";
}

Grasper::Grasper(Robot& robot, GrasperOptions options) : robot_(robot), options_(options) {}

Grasper::~Grasper() {
  for (const auto& name : loaded_) robot_.world().removeObject(name);
}

void Grasper::loadWorld(const Scene& scene) {
  CollisionWorld& world = robot_.world();
  for (const auto& name : loaded_) world.removeObject(name);
  loaded_.clear();
  for (const auto& object : scene.objects) {
    ObjectSpec padded = object.spec;
    padded.padding += options_.padding;
    world.addObject(padded);
    loaded_.push_back(object.spec.name);
  }
}

GraspResult Grasper::plan(const Scene& scene, const Request& request) {
  loadWorld(scene);
  GraspResult result = Session(robot_, options_, scene, request).run();
  if (result.ok && result.request == RequestType::move_to)
    result.message = "moved " + request.object + " to (" + std::to_string(request.target->x()) +
                     ", " + std::to_string(request.target->y()) + ")";
  else if (result.ok)
    result.message = std::string(toString(request.type)) + " planned";
  return result;
}

bool Grasper::execute(const GraspResult& plan, std::string& fault) {
  Actuator* actuator = robot_.actuator();
  for (const Phase& phase : plan.phases) {
    const ExecutionResult done = actuator->execute(
        timed(phase.path, options_.max_joint_speed, options_.max_joint_acceleration));
    if (!done.ok) {
      fault = phase.name + ": " + done.message;
      return false;
    }
  }
  return true;
}

GraspResult Grasper::run(const Scene& scene, const Request& request) {
  Actuator* actuator = robot_.actuator();
  if (!actuator) {
    GraspResult result;
    result.request = request.type;
    result.error = ErrorKind::invalid_request;
    result.failed_step = "execute";
    result.message = "the robot config names no actuator to run on";
    return result;
  }
  const bool plan_only =
      request.type == RequestType::check_graspable || request.type == RequestType::check_movable;
  // The scene is the truth: a simulator is set to it (a real robot ignores this).
  if (actuator->observesObjects() && !plan_only) {
    std::vector<ObjectSpec> objects;
    for (const auto& object : scene.objects) objects.push_back(object.spec);
    actuator->resetScene(scene.arm ? *scene.arm : JointVector::Zero(robot_.arm().dof()), objects);
  }
  Scene current = scene;
  double planning_time = 0.0;
  for (int attempt = 0;; ++attempt) {
    GraspResult result = plan(current, request);
    planning_time += result.planning_time;
    result.planning_time = planning_time;
    result.replans = attempt;
    if (!result.ok && attempt > 0) {
      // The piece slipped and what is left cannot be planned from: it is lost.
      result.message = request.object + " slipped during execution and the re-plan failed (" +
                       std::string(toString(result.error)) + ": " + result.message + ")";
      result.error = ErrorKind::lost_object;
      result.failed_step = "verify";
    }
    if (!result.ok || plan_only) return result;
    std::string fault;
    if (!execute(result, fault)) {
      result.ok = false;
      result.error = ErrorKind::actuator_fault;
      result.failed_step = "execute";
      result.message = fault;
      return result;
    }
    if (result.request == RequestType::move_to)
      result.message = "moved " + request.object + " to (" + std::to_string(request.target->x()) +
                       ", " + std::to_string(request.target->y()) + ")";
    else
      result.message = std::string(toString(request.type)) + " done";
    if (!actuator->observesObjects()) return result;
    result.objects = actuator->observeObjects();
    if (request.type != RequestType::move_to) return result;
    // Step 6: did the piece arrive? If not, look again and plan from what is there.
    const auto seen = std::find_if(result.objects.begin(), result.objects.end(),
                                   [&](const ObjectState& o) { return o.name == request.object; });
    const double error =
        seen == result.objects.end()
            ? std::numeric_limits<double>::infinity()
            : (Eigen::Vector2d(seen->pose.x, seen->pose.y) - *request.target).norm();
    if (error <= options_.placement_tolerance) return result;
    if (attempt >= options_.max_replans || seen == result.objects.end() ||
        !scene.onTable({seen->pose.x, seen->pose.y})) {
      result.ok = false;
      result.error = ErrorKind::lost_object;
      result.failed_step = "verify";
      result.message = seen == result.objects.end() || !scene.onTable({seen->pose.x, seen->pose.y})
                           ? request.object + " is no longer on the table"
                           : request.object + " ended " + std::to_string(error * 1000) +
                                 " mm from the target after " + std::to_string(attempt + 1) +
                                 " attempts";
      return result;
    }
    current.arm = actuator->jointState();
    for (auto& object : current.objects)
      for (const auto& seen : result.objects)
        if (seen.name == object.spec.name) object.spec.pose = seen.pose;
  }
}

}  // namespace manip
