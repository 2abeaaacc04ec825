#include "manip/grasper.hpp"

// The Grasper's facade: error kinds by name, and planning a request in its own session.
#include "relocation.hpp"
#include "session.hpp"

namespace manip {

const char* toString(PhaseKind kind) {
  switch (kind) {
    case PhaseKind::grasp:
      return "grasp";
    case PhaseKind::deliver:
      return "deliver";
    case PhaseKind::disengage:
      return "disengage";
    case PhaseKind::rest:
      return "rest";
    case PhaseKind::approach:
      return "approach";
    case PhaseKind::sweep:
      return "sweep";
    case PhaseKind::move:
      return "move";
  }
  return "unknown";
}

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
    case ErrorKind::interrupted:
      return "interrupted";
    case ErrorKind::no_goal_state:
      return "no_goal_state";
    case ErrorKind::no_path:
      return "no_path";
  }
  return "?";
}

Grasper::Grasper(Robot& robot) : Grasper(robot, GrasperOptions::fromConfig(robot.config())) {}

Grasper::Grasper(Robot& robot, GrasperOptions options)
    : robot_(robot), options_(std::move(options)), reach_(armReach(robot.arm())) {}

GraspResult Grasper::plan(const Scene& whole_scene, const Request& request) {
  const Scene scene = objectsWithinReach(whole_scene, reach_, options_.padding, request.object);
  const bool moves =
      request.type == RequestType::move_to || request.type == RequestType::check_movable;
  GraspResult result =
      moves && request.relocate != Relocate::never
          ? grasper_detail::RelocationPlanner(robot_, options_, scene, request).plan()
          : grasper_detail::Session(robot_, options_, scene, request).run();
  if (result.ok) result.message = doneMessage(request, result, "planned");
  return result;
}

std::string doneMessage(const Request& request, const GraspResult& result, const char* done) {
  if (request.type != RequestType::move_to) return std::string(toString(request.type)) + " " + done;
  std::string message = "moved " + request.object + " to (" + std::to_string(request.target->x()) +
                        ", " + std::to_string(request.target->y()) + ")";
  for (const Relocation& r : result.relocations)
    if (r.object == request.object)
      message += ", set down at (" + std::to_string(r.to.x) + ", " + std::to_string(r.to.y) +
                 ") on the way and taken again from another side";
    else
      message += ", pushing " + r.object + " from (" + std::to_string(r.from.x) + ", " +
                 std::to_string(r.from.y) + ") to (" + std::to_string(r.to.x) + ", " +
                 std::to_string(r.to.y) + ")" + (r.restored ? " and back" : "") +
                 (r.nudged ? " (a nudge, to make room)" : "") + " on the way";
  return message;
}

}  // namespace manip
