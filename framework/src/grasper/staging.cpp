// Setting the moved piece down on the way and taking it again from another side (relocation.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "relocation.hpp"

namespace manip::grasper_detail {

std::vector<Eigen::Vector2d> RelocationPlanner::stagingSpots(const Scene& table) const {
  const RelocationOptions& o = options_.relocation;
  const SceneObject* moved = table.find(request_.object);
  const Eigen::Vector2d to = *request_.target;
  const double r = footprintRadius(moved->spec);
  // The headings of the holds that carry the piece at the target without touching anything:
  // the last push into the target runs roughly along one of them.
  std::unique_ptr<CollisionWorld> world = planningWorld(robot_.world(), table, options_.padding);
  world->moveObject(moved->spec.name, {to.x(), to.y(), moved->spec.pose.heading});
  std::vector<double> free_headings;
  IkSolutions solutions;
  for (const double heading : sampledHeadings(options_.heading_step)) {
    robot_.ik().solve({to.x(), to.y(), heading}, solutions);
    bool free = false;
    for (int s = 0; s < solutions.count && !free; ++s) {
      world->setObjectMode(moved->spec.name, ObjectMode::attached, solutions.q[s]);
      free = !world->inCollision(solutions.q[s]);
      world->setObjectMode(moved->spec.name, ObjectMode::obstacle, solutions.q[s]);
    }
    if (free) free_headings.push_back(heading);
  }
  if (free_headings.empty()) return {};
  std::vector<std::pair<std::pair<double, double>, Eigen::Vector2d>> ranked;
  for (const double distance : o.staging_distances)
    for (int k = 0; k < o.staging_directions; ++k) {
      const double angle = -std::numbers::pi + 2 * std::numbers::pi * k / o.staging_directions;
      const Eigen::Vector2d p = to + distance * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      // On the table with the whole piece, not only its centre.
      const bool on_table = table.onTable(p) && table.onTable(p + Eigen::Vector2d(r, 0)) &&
                            table.onTable(p - Eigen::Vector2d(r, 0)) &&
                            table.onTable(p + Eigen::Vector2d(0, r)) &&
                            table.onTable(p - Eigen::Vector2d(0, r));
      if (!on_table || (p - positionOf(*moved)).norm() < r) continue;
      // Clear of every other object by `clearance`; room: the distance to the nearest.
      double room = std::numeric_limits<double>::infinity();
      bool clear = true;
      for (const auto& other : table.objects) {
        if (&other == moved) continue;
        const double d = (positionOf(other) - p).norm();
        room = std::min(room, d);
        clear = clear && d >= r + footprintRadius(other.spec) + o.clearance;
      }
      if (!clear) continue;
      if (!withinReach(robot_.ik(), p)) continue;
      // From the spot towards the target: how far that is off the nearest free hold's heading,
      // in steps of 15 deg, then the most open spot.
      const double towards = std::atan2(to.y() - p.y(), to.x() - p.x());
      double off = std::numbers::pi;
      for (const double heading : free_headings)
        off = std::min(off, std::abs(wrapAngle(towards - heading)));
      ranked.push_back({{std::floor(off / (std::numbers::pi / 12)), -room}, p});
    }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::Vector2d> spots;
  for (const auto& entry : ranked) {
    if (static_cast<int>(spots.size()) >= o.max_staging_spots) break;
    spots.push_back(entry.second);
  }
  return spots;
}

std::optional<GraspResult> RelocationPlanner::tryStaging(const Scene& table,
                                                         const Eigen::Vector2d& spot) {
  const RelocationOptions& o = options_.relocation;
  // Set down and left in the bracket: the arm takes it again from where it stands, since the
  // way from the spot to the rest pose and back may be the narrow part.
  SubMove set_down;
  set_down.rest = RestType::stay;
  GraspResult down = move(table, request_.object, spot, o.attempt_share, set_down);
  if (!down.ok) {
    set_downs_.back() += std::string(" (no way there: ") + toString(down.error) + ")";
    return std::nullopt;
  }
  const Scene staged = tableAfter(robot_.arm(), table, request_.object, down.phases);
  const SceneObject* moved = table.find(request_.object);
  // The way the arm came, for a way home from the target that only retracing finds.
  SubMove take_again;
  take_again.rest = request_.rest;  // the last sub-move: the request's own rest
  for (const Phase& phase : down.phases)
    take_again.way_in.insert(take_again.way_in.end(),
                             phase.path.begin() + (take_again.way_in.empty() ? 0 : 1),
                             phase.path.end());
  GraspResult on = move(staged, request_.object, *request_.target, o.attempt_share, take_again);
  if (!on.ok) {
    set_downs_.back() += std::string(" (then ") + toString(on.error) + ")";
    return std::nullopt;
  }
  GraspResult combined = on;
  combined.phases = down.phases;
  combined.phases.insert(combined.phases.end(), on.phases.begin(), on.phases.end());
  combined.relocations = {Relocation{request_.object, moved->spec.pose,
                                     staged.find(request_.object)->spec.pose, false}};
  combined.planning_time = planning_time_;
  return combined;
}

std::optional<GraspResult> RelocationPlanner::setDownAtOne(
    const Scene& table, const std::vector<Eigen::Vector2d>& spots, const std::string& after) {
  for (const Eigen::Vector2d& spot : spots) {
    if (remaining() <= 0.0) break;
    set_downs_.push_back(pointText(spot) + after);
    if (auto staged = tryStaging(table, spot)) return staged;
  }
  return std::nullopt;
}

}  // namespace manip::grasper_detail
