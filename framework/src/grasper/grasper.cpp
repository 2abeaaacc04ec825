#include "manip/grasper.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "grasper_session.hpp"
#include "manip/motion_validator.hpp"
#include "trajectory_timing.hpp"

namespace manip {
using grasper_detail::timed;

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
  GraspResult result = grasper_detail::Session(robot_, options_, scene, request).run();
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
