// Step 6 and the loop around it: execute the phases, look where the piece is, and re-plan from
// what is seen when it slipped (the thesis left this as future work).
#include <algorithm>
#include <limits>

#include <map>

#include "manip/grasper.hpp"
#include "relocation.hpp"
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

bool Grasper::executePhases(GraspResult& result) {
  Actuator* actuator = robot_.actuator();
  for (const Phase& phase : result.phases) {
    ExecutionResult done;
    try {
      done = actuator->execute(grasper_detail::timed(phase.path, options_.max_joint_speed,
                                                     options_.max_joint_acceleration));
    } catch (const Error& e) {  // an actuator that throws still leaves a result to report
      done = ExecutionResult::failed(e.what());
    }
    if (done.ok) continue;
    if (done.joint_state.size() == 0) {
      try {
        done.joint_state = actuator->jointState();
      } catch (const Error&) {  // nothing more is known
      }
    }
    result.ok = false;
    result.error = done.stopped ? ErrorKind::interrupted : ErrorKind::actuator_fault;
    result.failed_step = "execute";
    if (done.stopped && actuator->observer()) {  // what the stop left on the table
      try {
        result.objects = actuator->observer()->observeObjects();
      } catch (const Error&) {
      }
    }
    result.message = std::string(toString(phase.kind)) + ": " + done.message;
    result.fault_phase = toString(phase.kind);
    result.fault = std::move(done);
    return false;
  }
  return true;
}

namespace {

GraspResult noActuator(RequestType type) {
  GraspResult result;
  result.request = type;
  result.error = ErrorKind::invalid_request;
  result.failed_step = "execute";
  result.message =
      "the robot has no actuator to run on (the config names none, or it was loaded for planning "
      "only)";
  return result;
}

// `total`, the steps so far, failed as `part` did; its message after `prefix`.
GraspResult& failedAt(GraspResult& total, const GraspResult& part, const std::string& prefix) {
  total.ok = false;
  total.error = part.error;
  total.failed_step = part.failed_step;
  total.message = prefix + part.message;
  return total;
}

}  // namespace

GraspResult Grasper::run(const Scene& scene, const Request& request) {
  if (!robot_.actuator()) return noActuator(request.type);  // before planning for nothing
  return execute(scene, request, plan(scene, request));
}

GraspResult Grasper::execute(const Scene& scene, const Request& request, GraspResult planned) {
  if (!robot_.actuator()) return noActuator(request.type);
  const bool plan_only =
      request.type == RequestType::check_graspable || request.type == RequestType::check_movable;
  if (!planned.ok || plan_only) return planned;  // nothing to execute, as run() does
  planned.request = request.type;
  Scene current = scene;
  if (planned.relocations.empty()) return follow(current, request, std::move(planned));
  return followSteps(current, request, std::move(planned));
}

GraspResult Grasper::follow(Scene& current, const Request& request, GraspResult result) {
  double planning_time = result.planning_time;
  for (int attempt = 0;; ++attempt) {
    if (attempt > 0) {
      result = plan(current, request);
      planning_time += result.planning_time;
      result.planning_time = planning_time;
      result.replans = attempt;
      if (!result.ok) {
        // The piece slipped and what is left cannot be planned from: it is lost.
        result.message = request.object + " slipped during execution and the re-plan failed (" +
                         std::string(toString(result.error)) + ": " + result.message + ")";
        result.error = ErrorKind::lost_object;
        result.failed_step = "verify";
        return result;
      }
    }
    if (!executePhases(result)) return result;
    const bool final = verified(current, request, attempt, result);
    // What is on the table now, for a re-plan or the next move: as seen, or else as planned.
    current.arm = robot_.actuator()->jointState();
    for (auto& object : current.objects) {
      if (!robot_.actuator()->observer() && object.spec.name == request.object)
        object.spec.pose = grasper_detail::movedPose(robot_.arm(), object.spec.pose, result.phases);
      for (const auto& seen : result.objects)
        if (seen.name == object.spec.name) object.spec.pose = seen.pose;
    }
    if (final) return result;
  }
}

GraspResult Grasper::followSteps(Scene& current, const Request& request, GraspResult planned) {
  // The plan's phases in runs of one object each: the pushes aside, the move, the pushes back.
  // A piece set down on the way and taken again (its grasp after its deliver) starts a run.
  std::vector<std::pair<std::string, std::vector<Phase>>> steps;
  for (Phase& phase : planned.phases) {
    const bool taken_again =
        !steps.empty() && phase.kind == PhaseKind::grasp &&
        std::any_of(steps.back().second.begin(), steps.back().second.end(),
                    [](const Phase& p) { return p.kind == PhaseKind::deliver; });
    if (steps.empty() || steps.back().first != phase.object || taken_again)
      steps.push_back({phase.object, {}});
    steps.back().second.push_back(std::move(phase));
  }
  GraspResult total = planned;
  total.phases.clear();
  std::map<std::string, int> visits;
  for (auto& [object, phases] : steps) {
    Request step = request;
    step.type = RequestType::move_to;
    step.object = object;
    step.relocate = Relocate::never;
    if (object != request.object) {
      const std::string& moved = object;  // clang 14 cannot capture a structured binding
      const auto relocation = std::find_if(planned.relocations.begin(), planned.relocations.end(),
                                           [&](const Relocation& r) { return r.object == moved; });
      const PlanarPose& to = visits[object]++ == 0 ? relocation->to : relocation->from;
      step.target = Eigen::Vector2d(to.x, to.y);
      step.target_heading.reset();
      step.rest = RestType::settle;
    } else if (const auto staged =
                   std::find_if(planned.relocations.begin(), planned.relocations.end(),
                                [&](const Relocation& r) { return r.object == request.object; });
               staged != planned.relocations.end() && visits[object]++ == 0) {
      // Set down on the way, left in the bracket: the next run takes it from there.
      step.target = Eigen::Vector2d(staged->to.x, staged->to.y);
      step.target_heading.reset();
      step.rest = RestType::stay;
    }
    GraspResult part;
    part.ok = true;
    part.request = RequestType::move_to;
    part.phases = std::move(phases);
    // Planned before the steps ahead of it ran: when one of them slipped and was planned again,
    // or the arm is not where this step starts (a piece set down is held where the re-plan
    // left it), the step is planned again from the table as it is, if it no longer holds there.
    const bool arm_elsewhere =
        current.arm && !part.phases.empty() && !part.phases.front().path.empty() &&
        (*current.arm - part.phases.front().path.front()).cwiseAbs().maxCoeff() > 1e-6;
    if ((total.replans > 0 || arm_elsewhere) && !revalidate(current, step, part).empty()) {
      GraspResult again = plan(current, step);
      total.planning_time += again.planning_time;
      again.planning_time = 0.0;
      if (!again.ok)
        return failedAt(total, again, object + ": planned again after the step before it was: ");
      ++total.replans;
      part = std::move(again);
    }
    part = follow(current, step, std::move(part));
    total.phases.insert(total.phases.end(), part.phases.begin(), part.phases.end());
    total.replans += part.replans;
    total.planning_time += part.planning_time;
    total.objects = part.objects;
    total.fault_phase = part.fault_phase;
    total.fault = part.fault;
    if (!part.ok) return failedAt(total, part, object + ": ");
  }
  return total;
}

bool Grasper::verified(const Scene& scene, const Request& request, int attempt,
                       GraspResult& result) {
  result.message = doneMessage(request, result, "done");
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
