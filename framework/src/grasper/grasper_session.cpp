// Request checks, planning one phase within the request's time, rest and the sweep.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "grasper_lines.hpp"
#include "grasper_session.hpp"

namespace manip::grasper_detail {

Session::Session(Robot& robot, const GrasperOptions& options, const Scene& scene,
                 const Request& request)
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
    }
  }
  for (const Phase& phase : result_.phases) result_.planning_time += phase.planning_time;
  result_.ok = result_.error == ErrorKind::none;
  return result_;
}

bool Session::fail(ErrorKind kind, const std::string& step, const std::string& message) {
  result_.error = kind;
  result_.failed_step = step;
  result_.message = message;
  return false;
}

bool Session::validate() {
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
                      std::to_string(shoulder.lower) + ", " + std::to_string(shoulder.upper) + "]");
  }
  return true;
}

bool Session::startFree() {
  if (const auto contact = robot_.world().explain(start_))
    return fail(ErrorKind::start_in_collision, "check start",
                "the arm starts in collision: " + contact->describe());
  return true;
}

double Session::remaining() const {
  return std::chrono::duration<double>(deadline_ - Clock::now()).count();
}

bool Session::planPhase(const std::string& name, const JointVector& start,
                        const std::vector<JointVector>& goals, const MotionConstraint* constraint,
                        ErrorKind kind, Path& path, double share) {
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
    if (const auto contact = robot_.world().explain(start)) why += " (" + contact->describe() + ")";
  return fail(kind, name, "no " + name + " path: " + why);
}

MotionValidator Session::validator(const MotionConstraint* constraint) const {
  return MotionValidator(arm_, robot_.world(), constraint, options_.planning.check_resolution);
}

int Session::headingCount() const {
  return std::max(1, static_cast<int>(std::round(2 * std::numbers::pi / options_.heading_step)));
}

JointVector Session::restState() const {
  return request_.rest_state ? *request_.rest_state : JointVector::Zero(arm_.dof());
}

void Session::rest() {
  Path path;
  if ((start_ - restState()).norm() < 1e-12) return;  // already there: nothing to do
  planPhase("rest", start_, {restState()}, nullptr, ErrorKind::no_rest_path, path);
}

void Session::sweep() {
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
    if (object.movable) robot_.world().setObjectMode(object.spec.name, ObjectMode::ignored, begin);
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

}  // namespace manip::grasper_detail
