#include "reference_planner.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <vector>

#include "carry_search.hpp"
#include "free_rrt.hpp"
#include "reference_kinematics.hpp"

namespace manip::reference {
namespace {

Phase phase(PhaseKind kind, const std::string& object, Path path) {
  Phase made;
  made.kind = kind;
  made.object = object;
  made.path = std::move(path);
  return made;
}

PlanarPose moved(const PlanarPose& pose, double direction, double distance) {
  return {pose.x + distance * std::cos(direction), pose.y + distance * std::sin(direction),
          pose.heading};
}

// What a hold needs besides where it is: its straight approach, the world in which the piece
// rides in the bracket from there, and the free path to the approach, once planned.
struct HoldPlan {
  Path approach;  // approach start .. hold
  std::unique_ptr<CollisionWorld> carry_world;
  std::optional<Path> grasp;
};

class MovePlanner {
 public:
  MovePlanner(const ArmModel& arm, const CollisionWorld& empty, const Scene& scene,
              const Request& request, const ReferenceOptions& options)
      : arm_(arm),
        ik_(arm),
        scene_(scene),
        request_(request),
        options_(options),
        rng_(options.seed),
        deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(options.time_limit))) {
    grasp_world_ = empty.clone();
    for (const SceneObject& object : scene.objects) {
      ObjectSpec padded = object.spec;
      padded.padding += options.padding;
      grasp_world_->addObject(padded);
    }
    free_.resolution = options.resolution;
    free_.max_iterations = options.free_iterations;
  }

  GraspResult run();

 private:
  std::optional<GraspResult> refusal();
  std::optional<Path> toolLine(const PlanarPose& from, const PlanarPose& to, int branch,
                               const CollisionWorld& world) const;
  void findHolds(const PlanarPose& piece);
  void findGoals();
  bool finish(const CarrySolution& solution, GraspResult& result);
  std::optional<Path> restPath(int goal, const CollisionWorld& released, const JointVector& from);
  GraspResult failure(ErrorKind kind, const std::string& message) const;

  const ArmModel& arm_;
  const Planar3Ik ik_;
  const Scene& scene_;
  const Request& request_;
  const ReferenceOptions& options_;
  std::mt19937 rng_;  // for the free motions
  const Clock::time_point deadline_;
  const Clock::time_point started_ = Clock::now();
  FreeMotionOptions free_;
  std::unique_ptr<CollisionWorld> grasp_world_;  // every object an obstacle, padded
  JointVector start_;
  Eigen::Vector2d target_;
  std::vector<CarryEnd> holds_, goals_;
  std::vector<HoldPlan> hold_plans_;
  std::vector<std::optional<Path>> goal_rests_;  // the way to rest from each goal, once planned
  std::vector<JointVector> goal_retreats_;       // where the retreat from each goal ends
  int unfinished_ = 0;                           // carried paths whose move could not be finished
};

// The tool moved straight from `from` to `to` at a fixed heading, IK points at most line_step
// apart on one branch; nullopt when a point is out of reach or the motion collides.
std::optional<Path> MovePlanner::toolLine(const PlanarPose& from, const PlanarPose& to, int branch,
                                          const CollisionWorld& world) const {
  const double length = std::hypot(to.x - from.x, to.y - from.y);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / options_.line_step)));
  Path path;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const auto q = ik_.solve(
        {from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t, from.heading}, branch);
    if (!q) return std::nullopt;
    if (path.empty() ? world.inCollision(*q)
                     : (*q - path.back()).cwiseAbs().maxCoeff() > options_.max_joint_jump ||
                           !segmentClear(world, path.back(), *q, options_.resolution))
      return std::nullopt;
    path.push_back(*q);
  }
  return path;
}

// Every heading_step around the piece, on both branches: the hold, its approach clear with the
// piece an obstacle, and the hold clear with the piece in the bracket.
void MovePlanner::findHolds(const PlanarPose& piece) {
  const int headings = static_cast<int>(std::lround(2 * M_PI / options_.heading_step));
  for (int k = 0; k < headings; ++k)
    for (const int branch : {1, -1}) {
      const PlanarPose hold{piece.x, piece.y, wrapAngle(k * options_.heading_step)};
      const auto q = ik_.solve(hold, branch);
      if (!q) continue;
      const PlanarPose back = moved(hold, hold.heading, -options_.approach_distance);
      auto approach = toolLine(back, hold, branch, *grasp_world_);
      if (!approach) continue;
      approach->back() = *q;  // the very configuration the carry starts from
      auto carry = grasp_world_->clone();
      carry->setObjectMode(request_.object, ObjectMode::attached, *q);
      if (carry->inCollision(*q)) continue;
      holds_.push_back({hold, *q, branch, carry.get(), true});
      hold_plans_.push_back({std::move(*approach), std::move(carry), std::nullopt});
    }
}

// The same at the target (or only the requested heading): clear with the piece in the bracket
// and with a clear retreat once it is released there. The piece rides as at the first hold,
// which for a round piece is as at any hold; each whole move is checked at its own.
void MovePlanner::findGoals() {
  const int headings = static_cast<int>(std::lround(2 * M_PI / options_.heading_step));
  for (int k = 0; k < headings; ++k) {
    for (const int branch : {1, -1}) {
      const PlanarPose goal{target_.x(), target_.y(),
                            request_.target_heading ? *request_.target_heading
                                                    : wrapAngle(k * options_.heading_step)};
      const auto q = ik_.solve(goal, branch);
      const CollisionWorld& carry = *hold_plans_.front().carry_world;
      if (!q || carry.inCollision(*q)) continue;
      const auto released = carry.clone();
      released->setObjectMode(request_.object, ObjectMode::obstacle, *q);
      const PlanarPose out = moved(goal, goal.heading, -options_.approach_distance);
      const auto retreat = toolLine(goal, out, branch, *released);
      if (!retreat) continue;
      goals_.push_back({goal, *q, branch, &carry, true});
      goal_rests_.push_back(std::nullopt);
      goal_retreats_.push_back(retreat->back());
    }
    if (request_.target_heading) break;
  }
}

// The way to rest from `from`, the retreat's end at goal `goal` (-1: elsewhere), with the piece
// released. Each goal's is planned once and re-checked in the world of each move.
std::optional<Path> MovePlanner::restPath(int goal, const CollisionWorld& released,
                                          const JointVector& from) {
  const JointVector rest = request_.rest_state.value_or(JointVector::Zero(arm_.dof()));
  if (goal >= 0 && goal_rests_[goal] && goal_rests_[goal]->front() == from) {
    const Path& cached = *goal_rests_[goal];
    bool clear = true;
    for (size_t i = 0; clear && i + 1 < cached.size(); ++i)
      clear = segmentClear(released, cached[i], cached[i + 1], options_.resolution);
    if (clear) return cached;
  }
  Explored explored;
  auto path = planFreeMotion(arm_, released, from, rest, free_, rng_, deadline_, &explored);
  if (goal < 0) return path;
  goal_rests_[goal] = path;
  if (!path)  // so are the goals whose retreat ends where this one's search went
    for (size_t g = 0; g < goals_.size(); ++g)
      if (static_cast<int>(g) == goal ||
          (goals_[g].alive && !goal_rests_[g] &&
           joinsAny(released, goal_retreats_[g], explored.start_side, 3, options_.resolution)))
        goals_[g].alive = false;
  return path;
}

// The rest of the move around a carried path: release and retreat, the grasp path to its hold
// (once per hold: a hold without one is given up) and the way to rest. False when one of them
// is not found; the search then goes on.
bool MovePlanner::finish(const CarrySolution& solution, GraspResult& result) {
  const JointVector& placed = solution.path.back();
  const int branch = holds_[solution.hold].branch;
  const auto released = hold_plans_[solution.hold].carry_world->clone();
  released->setObjectMode(request_.object, ObjectMode::obstacle, placed);
  const PlanarPose end = toolOf(arm_, placed);
  auto retreat =
      toolLine(end, moved(end, end.heading, -options_.approach_distance), branch, *released);
  if (!retreat || (retreat->front() - placed).cwiseAbs().maxCoeff() > 1e-9) return false;
  retreat->front() = placed;  // exactly where the carry ended
  HoldPlan& hold = hold_plans_[solution.hold];
  if (!hold.grasp) {
    Explored explored;
    auto free = planFreeMotion(arm_, *grasp_world_, start_, hold.approach.front(), free_, rng_,
                               deadline_, &explored);
    if (!free) {  // so are the holds whose approach starts where this one's search went
      for (size_t h = 0; h < holds_.size(); ++h)
        if (static_cast<int>(h) == solution.hold ||
            (holds_[h].alive && !hold_plans_[h].grasp &&
             joinsAny(*grasp_world_, hold_plans_[h].approach.front(), explored.goal_side, 3,
                      options_.resolution)))
          holds_[h].alive = false;
      return false;
    }
    free->insert(free->end(), hold.approach.begin() + 1, hold.approach.end());
    hold.grasp = std::move(*free);
  }
  std::optional<Path> rest;
  if (request_.rest == RestType::settle) {
    rest = restPath(solution.goal, *released, retreat->back());
    if (!rest) return false;
  }
  const std::string& object = request_.object;
  result.phases = {phase(PhaseKind::grasp, object, *hold.grasp),
                   phase(PhaseKind::deliver, object, solution.path),
                   phase(PhaseKind::disengage, object, *retreat)};
  if (rest) result.phases.push_back(phase(PhaseKind::rest, "", *rest));
  result.ok = true;
  result.message = "moved " + object + " to (" + std::to_string(target_.x()) + ", " +
                   std::to_string(target_.y()) + ")";
  result.planning_time = std::chrono::duration<double>(Clock::now() - started_).count();
  return true;
}

GraspResult MovePlanner::failure(ErrorKind kind, const std::string& message) const {
  GraspResult result;
  result.error = kind;
  result.message = message;
  result.planning_time = std::chrono::duration<double>(Clock::now() - started_).count();
  return result;
}

// Why the request cannot be planned at all, if it cannot.
std::optional<GraspResult> MovePlanner::refusal() {
  const SceneObject* object = scene_.find(request_.object);
  if (request_.type != RequestType::move_to || !object || !object->movable || !request_.target)
    return failure(ErrorKind::invalid_request, "needs a move_to of a movable object to a target");
  start_ = scene_.arm.value_or(JointVector::Zero(arm_.dof()));
  if (start_.size() != arm_.dof() ||
      (request_.rest_state && request_.rest_state->size() != arm_.dof()))
    return failure(ErrorKind::invalid_request, "a joint vector does not match the arm");
  const JointVector rest = request_.rest_state.value_or(JointVector::Zero(arm_.dof()));
  for (int j = 0; j < arm_.dof(); ++j) {
    const JointInfo& joint = arm_.joints()[j];
    if (start_[j] < joint.lower || start_[j] > joint.upper)
      return failure(ErrorKind::start_in_collision, "the start is outside the joint limits");
    if (rest[j] < joint.lower || rest[j] > joint.upper)
      return failure(ErrorKind::invalid_request, "the rest state is outside the joint limits");
  }
  if (grasp_world_->inCollision(start_))
    return failure(ErrorKind::start_in_collision, "the start collides (padding included)");
  return std::nullopt;
}

GraspResult MovePlanner::run() {
  if (auto refused = refusal()) return *refused;
  target_ = *request_.target;
  findHolds(scene_.find(request_.object)->spec.pose);
  if (holds_.empty()) return failure(ErrorKind::no_grasp_state, "no hold with a clear approach");
  findGoals();
  GraspResult result;
  const bool arrivals = !request_.target_heading;
  // The piece may be where it is to go already.
  for (int i = 0; arrivals && i < static_cast<int>(holds_.size()); ++i)
    if ((Eigen::Vector2d(holds_[i].pose.x, holds_[i].pose.y) - target_).norm() <=
            options_.goal_tolerance &&
        finish({i, -1, {holds_[i].q}}, result))
      return result;
  // Fresh trees now and then, each round allowed twice the nodes of the one before: a tree that
  // wandered into a pocket costs a round, not the whole time. Rounds end by node counts, so a
  // seed gives the same moves on any machine that finishes in time.
  int nodes = 0;
  bool exhausted = false;
  for (int round = 0; !exhausted && Clock::now() < deadline_ && nodes < options_.max_carry_nodes;
       ++round) {
    const int round_nodes = std::min(options_.first_round_nodes << std::min(round, 16),
                                     options_.max_carry_nodes - nodes);
    CarrySearch search(arm_, ik_, options_, holds_, goals_, target_, arrivals,
                       options_.seed + 7919u * round);
    while (Clock::now() < deadline_ && search.size() < round_nodes && !search.exhausted())
      if (const auto solution = search.step()) {
        if (finish(*solution, result)) return result;
        ++unfinished_;
      }
    nodes += search.size();
    exhausted = search.exhausted();
  }
  const auto dead = [](const std::vector<CarryEnd>& ends) {
    return std::count_if(ends.begin(), ends.end(), [](const CarryEnd& e) { return !e.alive; });
  };
  std::ostringstream why;
  if (exhausted) why << "no elbow branch has both a hold it reaches and a way to rest; ";
  why << "no move found: " << holds_.size() << " holds (" << dead(holds_)
      << " without a grasp path), " << goals_.size() << " places at the target (" << dead(goals_)
      << " without a way to rest), " << nodes << " tree nodes, " << unfinished_
      << " carried paths that could not be finished";
  return failure(ErrorKind::no_deliver_path, why.str());
}

}  // namespace

GraspResult planMoveTo(const ArmModel& arm, const CollisionWorld& empty_world, const Scene& scene,
                       const Request& request, const ReferenceOptions& options) {
  try {
    MovePlanner planner(arm, empty_world, scene, request, options);
    return planner.run();
  } catch (const Error& error) {  // an arm the IK cannot model, an object the world refuses
    GraspResult result;
    result.error = ErrorKind::invalid_request;
    result.message = error.what();
    return result;
  }
}

}  // namespace manip::reference
