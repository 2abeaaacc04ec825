// Whether a request makes sense for this robot and scene, before anything is planned.
#include "session.hpp"

namespace manip::grasper_detail {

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
  const bool any_arm = request_.type == RequestType::rest ||
                       request_.type == RequestType::move_joints ||
                       request_.type == RequestType::move_pose;
  if (!any_arm && !validatePlanar(step)) return false;
  if (request_.type == RequestType::move_joints || request_.type == RequestType::move_pose)
    return validateGoal(step);
  if (request_.type != RequestType::rest && request_.type != RequestType::sweep &&
      !validateObject(step))
    return false;
  if ((request_.type == RequestType::move_to || request_.type == RequestType::check_movable) &&
      !validateTarget(step))
    return false;
  if (request_.rest_state && request_.rest_state->size() != arm_.dof())
    return fail(ErrorKind::invalid_request, step,
                "rest_state: needs " + std::to_string(arm_.dof()) + " joint angles");
  if (request_.rest_state)
    for (int j = 0; j < arm_.dof(); ++j) {
      const JointInfo& joint = arm_.joints()[j];
      const double value = (*request_.rest_state)[j];
      if (value < joint.lower || value > joint.upper)
        return fail(ErrorKind::invalid_request, step,
                    "rest_state: joint '" + joint.name + "' = " + std::to_string(value) +
                        " is outside its limits [" + std::to_string(joint.lower) + ", " +
                        std::to_string(joint.upper) + "]");
    }
  return request_.type != RequestType::sweep || validateSweep(step);
}

bool Session::validateObject(const std::string& step) {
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
  if (object_->spec.elevation != 0.0)  // the bracket pushes at the table's surface
    return fail(ErrorKind::invalid_request, step,
                "object: '" + request_.object + "' is raised " +
                    std::to_string(object_->spec.elevation) +
                    " m off the table; pushing needs it standing on the table");
  return true;
}

bool Session::validateTarget(const std::string& step) {
  if (!request_.target)
    return fail(ErrorKind::invalid_request, step,
                std::string(toString(request_.type)) + " needs 'target'");
  if (!scene_.onTable(*request_.target))
    return fail(ErrorKind::invalid_request, step,
                "target: (" + std::to_string(request_.target->x()) + ", " +
                    std::to_string(request_.target->y()) + ") is off the table");
  return true;
}

bool Session::validateSweep(const std::string& step) {
  const auto& shoulder = arm_.joints()[0];
  const double end = request_.sweep_start + request_.sweep_angle;
  if (request_.sweep_angle == 0.0)
    return fail(ErrorKind::invalid_request, step, "sweep_angle: must not be 0");
  if (request_.sweep_start < shoulder.lower || request_.sweep_start > shoulder.upper ||
      end < shoulder.lower || end > shoulder.upper)
    return fail(ErrorKind::invalid_request, step,
                "sweep_start/sweep_angle: the shoulder would leave its limits [" +
                    std::to_string(shoulder.lower) + ", " + std::to_string(shoulder.upper) + "]");
  return true;
}

bool Session::startFree() {
  if (const auto contact = world_->explain(start_))
    return fail(ErrorKind::start_in_collision, "check start",
                "the arm starts in collision: " + contact->describe());
  return true;
}

}  // namespace manip::grasper_detail
