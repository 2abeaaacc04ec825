#include "relocation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace manip::grasper_detail {
namespace {

// Half the width of the bracket's fingers, measured on the Hand/Eye hand (50 mm across), with
// a few millimetres to spare: a pushed piece's path keeps this far from other objects.
constexpr double kBracketHalfWidth = 0.03;

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t =
      ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Whether the bracket can hold a piece at `p` with its fingers along `heading`, and stand back
// from it along them, without touching anything in `world`.
bool freeHold(const CollisionWorld& world, const Eigen::Vector2d& p, double heading,
              IkSolutions& solutions, const IkSolver& ik, double back_off) {
  for (const double distance : {0.0, back_off}) {
    const Eigen::Vector2d at = p - distance * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    ik.solve({at.x(), at.y(), heading}, solutions);
    bool any = false;
    for (int s = 0; s < solutions.count && !any; ++s) any = !world.inCollision(solutions.q[s]);
    if (!any) return false;
  }
  return true;
}

}  // namespace

double footprintRadius(const ObjectSpec& spec) {
  if (spec.shape.kind == Shape::Kind::box) return spec.shape.box_size.head<2>().norm() / 2;
  return spec.shape.radius;
}

std::string pointText(const Eigen::Vector2d& p) {
  char text[48];
  std::snprintf(text, sizeof text, "(%.3f, %.3f)", p.x(), p.y());
  return text;
}

Eigen::Vector2d positionOf(const SceneObject& object) {
  return {object.spec.pose.x, object.spec.pose.y};
}

bool withinReach(const IkSolver& ik, const Eigen::Vector2d& p) {
  IkSolutions solutions;
  for (int k = 0; k < 8; ++k) {
    ik.solve({p.x(), p.y(), -std::numbers::pi + k * std::numbers::pi / 4}, solutions);
    if (!solutions.empty()) return true;
  }
  return false;
}

Scene tableAfter(const ArmModel& arm, const Scene& before, const std::string& object,
                 const std::vector<Phase>& phases) {
  Scene after = before;
  for (auto& o : after.objects)
    if (o.spec.name == object) o.spec.pose = movedPose(arm, o.spec.pose, phases);
  after.arm = phases.back().path.back();
  return after;
}

PlanarPose movedPose(const ArmModel& arm, const PlanarPose& before,
                     const std::vector<Phase>& phases) {
  const Phase* grasp = nullptr;
  const Phase* deliver = nullptr;
  for (const Phase& phase : phases) {
    if (phase.kind == PhaseKind::grasp) grasp = &phase;
    if (phase.kind == PhaseKind::deliver) deliver = &phase;
  }
  if (!grasp || !deliver) return before;
  const Eigen::Isometry2d held = toIsometry(arm.toolPose(grasp->path.back()));
  const Eigen::Isometry2d left = toIsometry(arm.toolPose(deliver->path.back()));
  return toPose(left * held.inverse() * toIsometry(before));
}

RelocationPlanner::RelocationPlanner(Robot& robot, const GrasperOptions& options,
                                     const Scene& scene, const Request& request)
    : robot_(robot),
      options_(options),
      scene_(scene),
      request_(request),
      deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(request.time_limit))) {}

double RelocationPlanner::remaining() const {
  return std::chrono::duration<double>(deadline_ - Clock::now()).count();
}

GraspResult RelocationPlanner::move(const Scene& scene, const std::string& object,
                                    const Eigen::Vector2d& to, double share, const SubMove& how) {
  Request sub = request_;
  sub.type = request_.type == RequestType::check_movable ? RequestType::check_movable
                                                         : RequestType::move_to;
  sub.object = object;
  sub.target = to;
  sub.relocate = Relocate::never;
  // A blocker's spot, or the place the piece is set down on the way: any heading will do.
  if (object != request_.object || to != *request_.target) sub.target_heading.reset();
  // A sub-move that is followed by another must leave the arm clear of the piece.
  if (object != request_.object || request_.relocate == Relocate::restore)
    sub.rest = RestType::settle;
  if (how.rest) sub.rest = *how.rest;
  if (how.heading) sub.target_heading = how.heading;
  sub.seed = request_.seed + 7919u * attempts_++;
  sub.time_limit = std::max(remaining() * share, 1e-9);
  if (how.capped) sub.time_limit = std::min(sub.time_limit, options_.relocation.max_attempt_time);
  Session session(robot_, options_, scene, sub);
  session.setWayIn(how.way_in);
  GraspResult result = session.run();
  planning_time_ += result.planning_time;
  if (how.blockers) *how.blockers = session.blockers();
  return result;
}

GraspResult RelocationPlanner::plan() {
  // Without a target there is nothing to clear the way to: the plain move says what is wrong.
  if (!request_.target) return Session(robot_, options_, scene_, request_).run();
  const Eigen::Vector2d target = *request_.target;
  std::vector<std::string> seen;
  SubMove direct_move;
  direct_move.capped = false;
  direct_move.blockers = &seen;
  GraspResult direct =
      move(scene_, request_.object, target, options_.relocation.direct_share, direct_move);
  const bool may_help = direct.error != ErrorKind::invalid_request &&
                        direct.error != ErrorKind::start_in_collision &&
                        direct.error != ErrorKind::pickup_unreachable &&
                        direct.error != ErrorKind::dropoff_unreachable;
  if (direct.ok || !may_help) {
    direct.planning_time = planning_time_;
    return direct;
  }
  std::string without_spot;
  const std::vector<const SceneObject*> blockers = candidates(seen);
  for (const SceneObject* blocker : blockers) {
    const std::vector<Eigen::Vector2d> spots = spotsFor(*blocker);
    if (spots.empty()) without_spot += (without_spot.empty() ? "" : ", ") + blocker->spec.name;
    for (const Eigen::Vector2d& spot : spots) {
      if (remaining() <= 0.0) break;
      tried_.push_back(blocker->spec.name + " to " + pointText(spot));
      bool graspable = true;
      if (auto planned = tryRelocation(*blocker, spot, graspable)) return *planned;
      if (!graspable) break;  // no other spot makes the blocker itself easier to take
    }
  }
  const std::vector<Eigen::Vector2d> staging = stagingSpots(scene_);
  if (auto planned = setDownAtOne(scene_, staging, "")) return *planned;
  if (auto planned = tryNudges()) return *planned;
  direct.planning_time = planning_time_;
  std::string tried;
  for (const auto& t : tried_) tried += (tried.empty() ? "" : ", ") + t;
  if (blockers.empty())
    direct.message += "; no movable object near the move to push aside";
  else if (!tried.empty())
    direct.message += "; pushing objects aside did not help (tried " + tried + ")";
  if (!without_spot.empty()) direct.message += "; no free spot to push " + without_spot + " to";
  std::string set_down;
  for (const auto& t : set_downs_) set_down += (set_down.empty() ? "" : ", ") + t;
  if (!set_down.empty())
    direct.message += "; setting " + request_.object +
                      " down on the way to take it again did not help (tried " + set_down + ")";
  else if (options_.relocation.max_staging_spots > 0 && staging.empty())
    direct.message += "; no free place near the target to set " + request_.object + " down";
  std::string nudged;
  for (const auto& t : nudged_) nudged += (nudged.empty() ? "" : ", ") + t;
  if (!nudged.empty())
    direct.message += "; nudging objects outwards did not help (tried " + nudged + ")";
  return direct;
}

std::vector<const SceneObject*> RelocationPlanner::candidates(
    const std::vector<std::string>& seen) const {
  const SceneObject* moved = scene_.find(request_.object);
  const Eigen::Vector2d from = positionOf(*moved), to = *request_.target;
  std::vector<const SceneObject*> found;
  auto eligible = [&](const SceneObject* o) {
    return o && o->movable && o != moved && std::find(found.begin(), found.end(), o) == found.end();
  };
  for (const auto& name : seen)
    if (const SceneObject* o = scene_.find(name); eligible(o)) found.push_back(o);
  // Then the others, nearest the line of the move first, within reach of being in the way.
  std::vector<std::pair<double, const SceneObject*>> near;
  for (const auto& o : scene_.objects) {
    const double d = distanceToSegment(positionOf(o), from, to);
    if (eligible(&o) && d < 0.15) near.emplace_back(d, &o);
  }
  std::stable_sort(near.begin(), near.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [d, o] : near) found.push_back(o);
  const std::vector<int> freed = holdsFreed(found);
  std::vector<size_t> order(found.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return freed[a] > freed[b]; });
  std::vector<const SceneObject*> ranked;
  for (const size_t k : order) ranked.push_back(found[k]);
  found = ranked;
  if (static_cast<int>(found.size()) > options_.relocation.max_blockers)
    found.resize(static_cast<size_t>(std::max(0, options_.relocation.max_blockers)));
  return found;
}

std::vector<int> RelocationPlanner::holdsFreed(
    const std::vector<const SceneObject*>& objects) const {
  std::unique_ptr<CollisionWorld> world = planningWorld(robot_.world(), scene_, options_.padding);
  const SceneObject* moved = scene_.find(request_.object);
  const std::vector<double> headings = sampledHeadings(options_.heading_step);
  IkSolutions solutions;
  auto freeHolds = [&](const Eigen::Vector2d& p, bool carried) {
    int free = 0;
    if (carried) world->moveObject(moved->spec.name, {p.x(), p.y(), moved->spec.pose.heading});
    for (const double heading : headings) {
      robot_.ik().solve({p.x(), p.y(), heading}, solutions);
      for (int s = 0; s < solutions.count; ++s) {
        if (carried) world->setObjectMode(moved->spec.name, ObjectMode::attached, solutions.q[s]);
        free += !world->inCollision(solutions.q[s]);
        if (carried) world->setObjectMode(moved->spec.name, ObjectMode::obstacle, solutions.q[s]);
      }
    }
    if (carried) world->moveObject(moved->spec.name, moved->spec.pose);
    return free;
  };
  auto count = [&] {
    return freeHolds(*request_.target, true) + freeHolds(positionOf(*moved), false);
  };
  const int now = count();
  std::vector<int> freed;
  const JointVector zero = JointVector::Zero(robot_.arm().dof());
  for (const SceneObject* object : objects) {
    world->setObjectMode(object->spec.name, ObjectMode::ignored, zero);
    freed.push_back(count() - now);
    world->setObjectMode(object->spec.name, ObjectMode::obstacle, zero);
  }
  return freed;
}

std::vector<double> RelocationPlanner::pushDirections(const SceneObject& blocker) const {
  // The pushes that are easiest to make are straight ones along the fingers of a hold the
  // blocker already has: the directions of its collision-free holds, at most one per sector.
  std::unique_ptr<CollisionWorld> world = planningWorld(robot_.world(), scene_, options_.padding);
  const int sectors = std::max(1, options_.relocation.spot_directions);
  std::vector<double> directions;
  std::vector<bool> sector_taken(static_cast<size_t>(sectors), false);
  IkSolutions solutions;
  for (const double heading : sampledHeadings(options_.heading_step)) {
    const auto sector = static_cast<size_t>(std::clamp(
        static_cast<int>((heading + std::numbers::pi) / (2 * std::numbers::pi) * sectors), 0,
        sectors - 1));
    if (sector_taken[sector] || !freeHold(*world, positionOf(blocker), heading, solutions,
                                          robot_.ik(), options_.approach_distance))
      continue;
    directions.push_back(heading);
    sector_taken[sector] = true;
  }
  return directions;
}

bool RelocationPlanner::spotFree(const SceneObject& blocker, const Eigen::Vector2d& p) const {
  const SceneObject* moved = scene_.find(request_.object);
  const Eigen::Vector2d home = positionOf(blocker);
  const double r = footprintRadius(blocker.spec);
  if (!scene_.onTable(p)) return false;
  // Clear of the move's line (the piece and the bracket around it pass there) and of every
  // other object where it stands; the pushed piece slides along the line from its place, which
  // keeps clear of every other object by the half-width of the bracket.
  if (distanceToSegment(p, positionOf(*moved), *request_.target) <
      r + footprintRadius(moved->spec) + 2 * options_.relocation.clearance)
    return false;
  for (const auto& other : scene_.objects) {
    if (&other == &blocker) continue;
    const double r_other = footprintRadius(other.spec);
    if ((positionOf(other) - p).norm() < r + r_other + options_.relocation.clearance ||
        distanceToSegment(positionOf(other), home, p) < r_other + kBracketHalfWidth)
      return false;
  }
  return withinReach(robot_.ik(), p);
}

std::vector<Eigen::Vector2d> RelocationPlanner::spotsFor(const SceneObject& blocker) const {
  const Eigen::Vector2d home = positionOf(blocker);
  // Room around a spot: the distance to the nearest other object. Open spots come first.
  auto room = [&](const Eigen::Vector2d& p) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& other : scene_.objects)
      if (&other != &blocker) nearest = std::min(nearest, (positionOf(other) - p).norm());
    return nearest;
  };
  const std::vector<double> directions = pushDirections(blocker);
  std::vector<Eigen::Vector2d> spots;
  for (const double distance : options_.relocation.spot_distances) {
    std::vector<std::pair<double, Eigen::Vector2d>> ring;
    for (const double heading : directions) {
      const Eigen::Vector2d p =
          home + distance * Eigen::Vector2d(std::cos(heading), std::sin(heading));
      if (spotFree(blocker, p)) ring.emplace_back(-room(p), p);
    }
    std::stable_sort(ring.begin(), ring.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : ring) {
      spots.push_back(entry.second);
      if (static_cast<int>(spots.size()) >= options_.relocation.max_spots) return spots;
    }
  }
  return spots;
}

std::optional<GraspResult> RelocationPlanner::tryRelocation(const SceneObject& blocker,
                                                            const Eigen::Vector2d& spot,
                                                            bool& graspable) {
  const RelocationOptions& o = options_.relocation;
  const std::string& name = blocker.spec.name;
  GraspResult aside = move(scene_, name, spot, o.attempt_share, {});
  if (!aside.ok) {
    graspable = !aside.failed_step.starts_with(toString(PhaseKind::grasp));
    return std::nullopt;
  }
  const Scene cleared = tableAfter(robot_.arm(), scene_, name, aside.phases);
  GraspResult main = move(cleared, request_.object, *request_.target, o.attempt_share, {});
  if (!main.ok) return std::nullopt;
  GraspResult combined = main;
  combined.phases = aside.phases;
  combined.phases.insert(combined.phases.end(), main.phases.begin(), main.phases.end());
  Relocation relocation{name, blocker.spec.pose, cleared.find(name)->spec.pose, false};
  if (request_.relocate == Relocate::restore) {
    const Scene done = tableAfter(robot_.arm(), cleared, request_.object, main.phases);
    GraspResult back = move(done, name, positionOf(blocker), o.attempt_share, {});
    if (!back.ok) return std::nullopt;
    combined.phases.insert(combined.phases.end(), back.phases.begin(), back.phases.end());
    relocation.restored = true;
  }
  combined.relocations = {relocation};
  combined.planning_time = planning_time_;
  return combined;
}

}  // namespace manip::grasper_detail
