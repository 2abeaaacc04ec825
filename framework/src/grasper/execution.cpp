// Step 6 and the loop around it: execute the phases, look where the piece is, and re-plan from
// what is seen when it slipped (the thesis left this as future work).
#include <algorithm>
#include <limits>

#include "manip/grasper.hpp"
#include "trajectory_timing.hpp"

namespace manip {

void resetSimulation(Robot& robot, const Scene& scene) {
  Actuator* actuator = robot.actuator();
  Simulation* simulation = actuator ? actuator->simulation() : nullptr;
  if (!simulation) return;
  std::vector<ObjectSpec> objects;
  for (const auto& object : scene.objects) objects.push_back(object.spec);
  simulation->reset(scene.arm ? *scene.arm : JointVector::Zero(robot.arm().dof()), objects);
}

bool Grasper::execute(const GraspResult& plan, std::string& fault) {
  Actuator* actuator = robot_.actuator();
  for (const Phase& phase : plan.phases) {
    const ExecutionResult done = actuator->execute(grasper_detail::timed(
        phase.path, options_.max_joint_speed, options_.max_joint_acceleration));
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
    if (verified(scene, request, attempt, result)) return result;
    current.arm = actuator->jointState();
    for (auto& object : current.objects)
      for (const auto& seen : result.objects)
        if (seen.name == object.spec.name) object.spec.pose = seen.pose;
  }
}

bool Grasper::verified(const Scene& scene, const Request& request, int attempt,
                       GraspResult& result) {
  if (result.request == RequestType::move_to)
    result.message = "moved " + request.object + " to (" + std::to_string(request.target->x()) +
                     ", " + std::to_string(request.target->y()) + ")";
  else
    result.message = std::string(toString(request.type)) + " done";
  ObjectObserver* observer = robot_.actuator()->observer();
  if (!observer) return true;
  result.objects = observer->observeObjects();
  if (request.type != RequestType::move_to) return true;
  const auto seen = std::find_if(result.objects.begin(), result.objects.end(),
                                 [&](const ObjectState& o) { return o.name == request.object; });
  const bool on_table = seen != result.objects.end() && scene.onTable({seen->pose.x, seen->pose.y});
  const double error = seen == result.objects.end()
                           ? std::numeric_limits<double>::infinity()
                           : (Eigen::Vector2d(seen->pose.x, seen->pose.y) - *request.target).norm();
  if (error <= options_.placement_tolerance) return true;
  if (attempt < options_.max_replans && on_table) return false;  // look again, plan again
  result.ok = false;
  result.error = ErrorKind::lost_object;
  result.failed_step = "verify";
  result.message = !on_table ? request.object + " is no longer on the table"
                             : request.object + " ended " + std::to_string(error * 1000) +
                                   " mm from the target after " + std::to_string(attempt + 1) +
                                   " attempts";
  return true;
}

}  // namespace manip
