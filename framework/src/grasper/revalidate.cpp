// A plan checked again on a table that differs a little from the one it was made on: a caller
// that planned ahead (a game deciding whether a square can be filled) and then saw the table
// move by a few millimetres need not plan the same move again when the plan still holds.
#include <cmath>

#include "manip/grasper.hpp"
#include "session.hpp"

namespace manip {

std::string Grasper::revalidate(const Scene& scene, const Request& request,
                                const GraspResult& planned) const {
  if (!planned.ok) return "the plan failed: " + planned.message;
  if (planned.phases.empty()) return "the plan has no phases";
  const JointVector start = scene.arm ? *scene.arm : JointVector::Zero(robot_.arm().dof());
  const Path& first = planned.phases.front().path;
  if (first.empty() || first.front().size() != start.size() ||
      (first.front() - start).cwiseAbs().maxCoeff() > 1e-9)
    return "the plan starts from another arm configuration than the table's";

  std::unique_ptr<CollisionWorld> world = grasper_detail::planningWorld(
      robot_.world(), objectsWithinReach(scene, reach_, options_.padding, request.object),
      options_.padding);
  // Collisions only: whether a carrying motion obeys the push rule does not depend on where
  // the other pieces stand, and the planner made every piece of it admissible.
  const MotionValidator check(robot_.arm(), *world, nullptr, options_.planning.check_resolution);
  for (const Phase& phase : planned.phases) {
    if (phase.kind == PhaseKind::sweep) return "a sweep is not checked again";
    if (!phase.object.empty() && !scene.find(phase.object))
      return "the table has no object '" + phase.object + "'";
    const std::string where =
        toString(phase.kind) + (phase.object.empty() ? std::string() : " " + phase.object);
    if (phase.path.empty()) return where + " has no waypoints";
    const bool carrying = phase.kind == PhaseKind::deliver;
    if (carrying) world->setObjectMode(phase.object, ObjectMode::attached, phase.path.front());
    if (!check.stateValid(phase.path.front())) {
      const auto contact = world->explain(phase.path.front());
      return where + " starts in collision" + (contact ? " (" + contact->describe() + ")" : "");
    }
    for (size_t k = 1; k < phase.path.size(); ++k)
      if (check.checkPieces(phase.path[k - 1], std::span(phase.path).subspan(k, 1)) !=
          MotionCheck::valid) {
        const auto contact = world->explain(phase.path[k]);
        return where + ": the motion to waypoint " + std::to_string(k) + " is blocked" +
               (contact ? " (" + contact->describe() + ")" : "");
      }
    // Released where it was carried to: the next phases see it there.
    if (carrying) world->setObjectMode(phase.object, ObjectMode::obstacle, phase.path.back());
  }
  if (request.target) {
    if (!scene.find(request.object)) return "the table has no object '" + request.object + "'";
    const PlanarPose moved = world->objectPose(request.object, planned.phases.back().path.back());
    const double off = std::hypot(moved.x - request.target->x(), moved.y - request.target->y());
    // The plan's own margin, half the placement tolerance.
    if (off > options_.placement_tolerance / 2)
      return "the plan leaves '" + request.object + "' " + std::to_string(off * 1000) +
             " mm from the target";
  }
  return "";
}

}  // namespace manip
