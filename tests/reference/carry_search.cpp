#include "carry_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "free_rrt.hpp"
#include "manip/check/push_rule.hpp"

namespace manip::reference {
namespace {

// Push waypoints of the trees' own edges lie this far apart, just over the rule's 1 mm chord:
// each waypoint is then where the rule's anchor lands, so a push ends on an anchor and a turn
// that follows it is a turn in place for the rule, judged from the new heading.
constexpr double kPushSpacing = 1.01e-3;     // m
constexpr double kHeadingWeight = 0.01;      // m per rad, in the nearest-node metric
constexpr double kConnectRadius = 0.10;      // m, the longest push that joins the trees
constexpr int kConnectTries = 3;             // nearest nodes of the other tree tried
constexpr double kSameConfiguration = 1e-6;  // rad: an IK point that is a node's configuration

Eigen::Vector2d position(const PlanarPose& pose) { return {pose.x, pose.y}; }

// The poses after motion.start, in order: the first turn, the push, the last turn. `first` is
// how many the first turn takes.
std::vector<PlanarPose> motionPoses(const Motion& motion, double turn_step, size_t& first) {
  std::vector<PlanarPose> poses;
  auto turn = [&](const Eigen::Vector2d& at, double from, double angle) {
    if (std::abs(angle) < 1e-12) return from;
    const int steps = static_cast<int>(std::ceil(std::abs(angle) / turn_step));
    for (int i = 1; i <= steps; ++i) poses.push_back({at.x(), at.y(), from + angle * i / steps});
    return from + angle;
  };
  const Eigen::Vector2d start = position(motion.start);
  const double pushing = turn(start, motion.start.heading, motion.first_turn);
  first = poses.size();
  for (int j = 1; j <= motion.pushes; ++j) {
    const Eigen::Vector2d at =
        j == motion.pushes ? motion.end
                           : Eigen::Vector2d(start + (motion.end - start) * j /
                                                         static_cast<double>(motion.pushes));
    poses.push_back({at.x(), at.y(), pushing});
  }
  turn(motion.end, pushing, motion.last_turn);
  return poses;
}

}  // namespace

CarrySearch::CarrySearch(const ArmModel& arm, const Planar3Ik& ik, const ReferenceOptions& options,
                         const std::vector<CarryEnd>& holds, const std::vector<CarryEnd>& goals,
                         const Eigen::Vector2d& target, bool arrivals, unsigned seed)
    : arm_(arm),
      ik_(ik),
      options_(options),
      holds_(holds),
      goals_(goals),
      target_(target),
      arrivals_(arrivals),
      rng_(seed) {
  for (int i = 0; i < static_cast<int>(holds.size()); ++i)
    forward_.push_back({holds[i].pose, holds[i].q, holds[i].branch, -1, i, {}, holds[i].pose});
  for (int i = 0; i < static_cast<int>(goals.size()); ++i)
    backward_.push_back({goals[i].pose, goals[i].q, goals[i].branch, -1, i, {}, goals[i].pose});
}

// The joint waypoints of `motion` from `from`: IK points on `branch`, each close to the one
// before and its segment clear in `world`. With `partial`, a push stopped by an obstacle is
// kept as far as it got (at least one step), and `pushes` says how far.
std::optional<CarrySearch::Built> CarrySearch::build(const JointVector& from, const Motion& motion,
                                                     int branch, const CollisionWorld& world,
                                                     bool partial) const {
  size_t first = 0;
  const std::vector<PlanarPose> poses = motionPoses(motion, options_.turn_step, first);
  Built built;
  built.pushes = motion.pushes;
  for (size_t i = 0; i < poses.size(); ++i) {
    const auto q = ik_.solve(poses[i], branch);
    const JointVector& previous = built.path.empty() ? from : built.path.back();
    if (!q || (*q - previous).cwiseAbs().maxCoeff() > options_.max_joint_jump ||
        !segmentClear(world, previous, *q, options_.resolution)) {
      const bool in_push = i > first && i < first + static_cast<size_t>(motion.pushes);
      if (!partial || !in_push) return std::nullopt;
      built.pushes = static_cast<int>(i - first);
      return built;
    }
    built.path.push_back(*q);
  }
  return built;
}

// The carrying rule's anchor after `path` (which follows `from`), or nullopt when it breaks.
std::optional<PlanarPose> CarrySearch::judge(const PlanarPose& anchor, const JointVector& from,
                                             const Path& path) const {
  CarryJudge judge(arm_, options_.carry_check_angle, anchor);
  const JointVector* previous = &from;
  for (const JointVector& q : path) {
    if (!judge.segment(*previous, q)) return std::nullopt;
    previous = &q;
  }
  return judge.anchor();
}

PlanarPose CarrySearch::sample(const Eigen::Vector2d& bias) {
  std::uniform_real_distribution<double> unit_interval(0.0, 1.0), turn(-M_PI, M_PI);
  if (unit_interval(rng_) < options_.goal_bias) return {bias.x(), bias.y(), turn(rng_)};
  std::uniform_real_distribution<double> across(-ik_.reach(), ik_.reach());
  const double x = ik_.shoulder().x() + across(rng_), y = ik_.shoulder().y() + across(rng_);
  return {x, y, turn(rng_)};
}

// A backward node is worth growing while its goal is alive and some hold on its branch is.
bool CarrySearch::alive(const Node& node, bool backward) const {
  if (!backward) return holds_[node.origin].alive;
  return goals_[node.origin].alive && branch_alive_[node.branch > 0 ? 0 : 1];
}

// The live node of `tree` nearest `to` in position, then heading.
int CarrySearch::nearest(const std::vector<Node>& tree, const PlanarPose& to) const {
  const bool backward = &tree == &backward_;
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(tree.size()); ++i) {
    if (!alive(tree[i], backward)) continue;
    const PlanarPose& p = tree[i].pose;
    const double d = std::hypot(p.x - to.x, p.y - to.y) +
                     kHeadingWeight * std::abs(wrapAngle(p.heading - to.heading));
    if (d < best_distance) best_distance = d, best = i;
  }
  return best;
}

// Keep the heading when the push is within max_push_angle of it (half the time), else take the
// sample's heading brought within max_push_angle of the push.
double CarrySearch::pushHeading(double current, double direction, const PlanarPose& sample) {
  const double limit = options_.max_push_angle;
  const bool in_cone = std::abs(wrapAngle(current - direction)) <= limit;
  if (in_cone && std::uniform_real_distribution<double>(0, 1)(rng_) < 0.5) return current;
  return wrapAngle(direction + std::clamp(wrapAngle(sample.heading - direction), -limit, limit));
}

// Up to kConnectTries live nodes of `tree` on the branch of `to`, within kConnectRadius of it,
// nearest first.
std::vector<int> CarrySearch::closest(const std::vector<Node>& tree, const Node& to) const {
  const bool backward = &tree == &backward_;
  std::vector<std::pair<double, int>> near;
  for (int i = 0; i < static_cast<int>(tree.size()); ++i) {
    const double d = (position(tree[i].pose) - position(to.pose)).norm();
    if (tree[i].branch == to.branch && d <= kConnectRadius && alive(tree[i], backward))
      near.push_back({d, i});
  }
  const size_t keep = std::min<size_t>(near.size(), kConnectTries);
  std::partial_sort(near.begin(), near.begin() + keep, near.end());
  std::vector<int> indices;
  for (size_t k = 0; k < keep; ++k) indices.push_back(near[k].second);
  return indices;
}

// The turn in place at `at` nearest `wanted` (signed, radians) that stays on headings the arm
// reaches on `branch`, scanned every kArcStep each way from at.heading; 0 when it cannot turn.
double CarrySearch::turnWithin(const PlanarPose& at, int branch, double wanted) const {
  constexpr double kArcStep = 5.0 * M_PI / 180.0;
  double reach[2] = {0.0, 0.0};  // how far it turns down (negative) and up
  for (const int side : {0, 1})
    for (int k = 1; k * kArcStep <= M_PI; ++k) {
      const double turn = (side ? 1 : -1) * k * kArcStep;
      if (!ik_.solve({at.x, at.y, at.heading + turn}, branch)) break;
      reach[side] = turn;
    }
  wanted = wrapAngle(wanted);
  if (wanted >= reach[0] && wanted <= reach[1]) return wanted;
  // Outside the arc: the end of it nearest the wanted heading, round the circle either way.
  return std::abs(wrapAngle(wanted - reach[0])) < std::abs(wrapAngle(wanted - reach[1])) ? reach[0]
                                                                                         : reach[1];
}

// The forward tree: from the nearest node, turn (within the headings it reaches) and push
// towards a sample (often the target), as near its direction as the fingers allow.
std::optional<int> CarrySearch::extendForward() {
  const PlanarPose towards = sample(target_);
  const int near = nearest(forward_, towards);
  if (near < 0) {
    exhausted_ = true;
    return std::nullopt;
  }
  const Node& from = forward_[near];
  const Eigen::Vector2d gap = position(towards) - position(from.pose);
  const int pushes =
      static_cast<int>(std::lround(std::min(gap.norm(), options_.max_push) / kPushSpacing));
  if (pushes < 1) return std::nullopt;
  const double wanted = std::atan2(gap.y(), gap.x());
  const double turn = turnWithin(
      from.pose, from.branch, pushHeading(from.pose.heading, wanted, towards) - from.pose.heading);
  const double heading = wrapAngle(from.pose.heading + turn), limit = options_.max_push_angle;
  const double direction = heading + std::clamp(wrapAngle(wanted - heading), -limit, limit);
  Motion motion{from.pose, turn, position(from.pose) + pushes * kPushSpacing * unit(direction),
                pushes, 0.0};
  const auto built = build(from.q, motion, from.branch, *holds_[from.origin].world, true);
  if (!built) return std::nullopt;
  if (built->pushes < pushes)
    motion.end = position(from.pose) + built->pushes * kPushSpacing * unit(direction);
  motion.pushes = built->pushes;
  const auto anchor = judge(from.anchor, from.q, built->path);
  if (!anchor) return std::nullopt;
  forward_.push_back({{motion.end.x(), motion.end.y(), heading},
                      built->path.back(),
                      from.branch,
                      near,
                      from.origin,
                      motion,
                      *anchor});
  return static_cast<int>(forward_.size()) - 1;
}

// The backward tree: a motion that ends at the nearest node, pushed there from the side of a
// sample (often the piece's place) and turning in place at the node to its heading.
std::optional<int> CarrySearch::extendBackward() {
  if (goals_.empty()) return std::nullopt;
  const PlanarPose from_side = sample(position(holds_.front().pose));
  const int near = nearest(backward_, from_side);
  if (near < 0) return std::nullopt;
  const Node& to = backward_[near];
  const Eigen::Vector2d gap = position(to.pose) - position(from_side);
  const int pushes =
      static_cast<int>(std::lround(std::min(gap.norm(), options_.max_push) / kPushSpacing));
  if (pushes < 1) return std::nullopt;
  const double wanted = std::atan2(gap.y(), gap.x());  // the way the push goes, forward in time
  const double turn = turnWithin(to.pose, to.branch,
                                 pushHeading(to.pose.heading, wanted, from_side) - to.pose.heading);
  const double heading = wrapAngle(to.pose.heading + turn), limit = options_.max_push_angle;
  const double direction = heading + std::clamp(wrapAngle(wanted - heading), -limit, limit);
  const Eigen::Vector2d start = position(to.pose) - pushes * kPushSpacing * unit(direction);
  const Motion motion{{start.x(), start.y(), heading}, 0.0, position(to.pose), pushes, -turn};
  const CollisionWorld& world = *goals_[to.origin].world;
  const auto q = ik_.solve(motion.start, to.branch);
  if (!q || world.inCollision(*q)) return std::nullopt;
  auto built = build(*q, motion, to.branch, world, false);
  if (!built || (built->path.back() - to.q).cwiseAbs().maxCoeff() > kSameConfiguration)
    return std::nullopt;
  built->path.back() = to.q;
  // Judged as if the rule's anchor were at the start: a forward edge or a join ends on one.
  if (!judge(motion.start, *q, built->path)) return std::nullopt;
  backward_.push_back({motion.start, *q, to.branch, near, to.origin, motion, motion.start});
  return static_cast<int>(backward_.size()) - 1;
}

// The carried path from the hold to forward node `forward`, every edge rebuilt from its motion.
std::optional<Path> CarrySearch::chain(int forward) const {
  std::vector<int> nodes;
  for (int i = forward; i >= 0; i = forward_[i].parent) nodes.push_back(i);
  std::reverse(nodes.begin(), nodes.end());
  const Node& root = forward_[nodes.front()];
  Path path{root.q};
  for (size_t k = 1; k < nodes.size(); ++k) {
    const auto built =
        build(path.back(), forward_[nodes[k]].edge, root.branch, *holds_[root.origin].world, false);
    if (!built) return std::nullopt;
    path.insert(path.end(), built->path.begin(), built->path.end());
  }
  return path;
}

// Appends the motions from backward node `backward` down to its goal, rebuilt in `world`.
bool CarrySearch::appendBackward(int backward, const CollisionWorld& world, Path& path) const {
  for (int i = backward; backward_[i].parent >= 0; i = backward_[i].parent) {
    const Node& node = backward_[i];
    const Node& next = backward_[node.parent];
    auto built = build(path.back(), node.edge, node.branch, world, false);
    if (!built || (built->path.back() - next.q).cwiseAbs().maxCoeff() > kSameConfiguration)
      return false;
    built->path.back() = next.q;
    path.insert(path.end(), built->path.begin(), built->path.end());
  }
  return true;
}

// The whole carried path judged again, by this planner's judge and by the re-checker's.
std::optional<CarrySolution> CarrySearch::verified(int hold, int goal, Path path) const {
  const PlanarPose start = holds_[hold].pose;
  if (!judge(start, path.front(), Path(path.begin() + 1, path.end())) ||
      !check::checkPushRule(path, check::toolPoseOf(arm_), check::PushRule{}).ok())
    return std::nullopt;
  return CarrySolution{hold, goal, std::move(path)};
}

// Joins forward node `forward` to backward node `backward`: turn, push straight to it, turn to
// its heading; the push's heading is tried nearest each end's.
std::optional<CarrySolution> CarrySearch::connect(int forward, int backward) const {
  const Node& from = forward_[forward];
  const Node& to = backward_[backward];
  const Eigen::Vector2d gap = position(to.pose) - position(from.pose);
  const double direction = std::atan2(gap.y(), gap.x()), limit = options_.max_push_angle;
  const int pushes = std::max(1, static_cast<int>(std::floor(gap.norm() / kPushSpacing)));
  const CollisionWorld& world = *holds_[from.origin].world;
  double tried = std::numeric_limits<double>::quiet_NaN();
  for (const double end_heading : {from.pose.heading, to.pose.heading}) {
    const double heading =
        direction + std::clamp(wrapAngle(end_heading - direction), -limit, limit);
    if (std::abs(wrapAngle(heading - tried)) < 1e-9) continue;
    tried = heading;
    const Motion motion{from.pose, wrapAngle(heading - from.pose.heading), position(to.pose),
                        pushes, wrapAngle(to.pose.heading - heading)};
    auto built = build(from.q, motion, from.branch, world, false);
    if (!built || (built->path.back() - to.q).cwiseAbs().maxCoeff() > kSameConfiguration ||
        !judge(from.anchor, from.q, built->path))
      continue;
    built->path.back() = to.q;
    auto path = chain(forward);
    if (!path) return std::nullopt;
    path->insert(path->end(), built->path.begin(), built->path.end());
    if (!appendBackward(backward, world, *path)) return std::nullopt;
    return verified(from.origin, to.origin, std::move(*path));
  }
  return std::nullopt;
}

std::optional<CarrySolution> CarrySearch::step() {
  bool possible[2];
  for (const int side : {0, 1}) {
    auto on_side = [side](const CarryEnd& end) { return (end.branch > 0) == (side == 0); };
    auto alive_on_side = [&](const CarryEnd& end) { return end.alive && on_side(end); };
    branch_alive_[side] = std::any_of(holds_.begin(), holds_.end(), alive_on_side);
    const bool goal_alive = std::any_of(goals_.begin(), goals_.end(), alive_on_side);
    arrivals_on_[side] =
        arrivals_ && (goal_alive || std::none_of(goals_.begin(), goals_.end(), on_side));
    possible[side] = branch_alive_[side] && (goal_alive || arrivals_on_[side]);
  }
  // A carry stays on its branch: with no branch left that has both ends, nothing will come.
  if (!possible[0] && !possible[1]) {
    exhausted_ = true;
    return std::nullopt;
  }
  if (const auto added = extendForward()) {
    const Node& node = forward_[*added];
    if (arrivals_on_[node.branch > 0 ? 0 : 1] &&
        (position(node.pose) - target_).norm() <= options_.goal_tolerance)
      if (auto path = chain(*added))
        if (auto solution = verified(node.origin, -1, std::move(*path))) return solution;
    for (const int backward : closest(backward_, node))
      if (auto solution = connect(*added, backward)) return solution;
  }
  if (const auto added = extendBackward())
    for (const int forward : closest(forward_, backward_[*added]))
      if (auto solution = connect(forward, *added)) return solution;
  return std::nullopt;
}

}  // namespace manip::reference
