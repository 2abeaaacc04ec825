// Nudging an object a few millimetres outwards, away from the arm's base, to widen the room the
// arm folds through (relocation.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "relocation.hpp"

namespace manip::grasper_detail {

std::optional<GraspResult> RelocationPlanner::tryNudges() {
  const RelocationOptions& o = options_.relocation;
  // The objects nearest the base narrow the room the elbow and the wrist fold in, where a
  // carry between the base and them passes; a few millimetres there decide whether it does
  // (on the tic-tac-toe board, the way to the far corner past the row nearest the arm).
  std::vector<std::pair<double, const SceneObject*>> nearest;
  for (const auto& object : scene_.objects)
    if (object.movable && object.spec.name != request_.object && positionOf(object).norm() > 0)
      nearest.emplace_back(positionOf(object).norm(), &object);
  std::stable_sort(nearest.begin(), nearest.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (static_cast<int>(nearest.size()) > o.max_nudges)
    nearest.resize(static_cast<size_t>(std::max(0, o.max_nudges)));
  for (const auto& [distance, object] : nearest) {
    if (remaining() <= 0.0) break;
    const std::string& name = object->spec.name;
    const Eigen::Vector2d from = positionOf(*object);
    const Eigen::Vector2d outwards = from / distance;
    // A straight push along the fingers of a free hold, the one nearest outwards, within
    // 45 deg of it: held at that heading at the end too, so that the push is one short line.
    SubMove straight;
    double best = std::cos(std::numbers::pi / 4);
    for (const double heading : pushDirections(*object)) {
      const double along = Eigen::Vector2d(std::cos(heading), std::sin(heading)).dot(outwards);
      if (along >= best) {
        best = along;
        straight.heading = heading;
      }
    }
    if (!straight.heading) continue;
    nudged_.push_back(name);
    const Eigen::Vector2d to =
        from + o.nudge_distance *
                   Eigen::Vector2d(std::cos(*straight.heading), std::sin(*straight.heading));
    const GraspResult nudge = move(scene_, name, to, o.attempt_share, straight);
    if (!nudge.ok) {
      nudged_.back() += std::string(" (no way to nudge it: ") + toString(nudge.error) + ")";
      continue;
    }
    const Scene nudged = tableAfter(robot_.arm(), scene_, name, nudge.phases);
    std::string failure;
    std::optional<GraspResult> then = directOrStaged(nudged, " after nudging " + name, failure);
    if (!then) {
      nudged_.back() += " (then " + failure + ")";
      continue;
    }
    GraspResult combined = *then;
    combined.phases = nudge.phases;
    combined.phases.insert(combined.phases.end(), then->phases.begin(), then->phases.end());
    combined.relocations.insert(
        combined.relocations.begin(),
        Relocation{name, object->spec.pose, nudged.find(name)->spec.pose, false, true});
    combined.planning_time = planning_time_;
    return combined;
  }
  return std::nullopt;
}

std::optional<GraspResult> RelocationPlanner::directOrStaged(const Scene& table,
                                                             const std::string& after,
                                                             std::string& failure) {
  // Nothing is pushed back after it: the move ends as the request asks.
  SubMove last;
  last.rest = request_.rest;
  GraspResult direct =
      move(table, request_.object, *request_.target, options_.relocation.attempt_share, last);
  if (direct.ok) return direct;
  failure = toString(direct.error);
  return setDownAtOne(table, stagingSpots(table), after);
}

}  // namespace manip::grasper_detail
