#include "free_rrt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace manip::reference {
namespace {

struct Tree {
  struct Node {
    JointVector q;
    int parent;
  };
  std::vector<Node> nodes;

  int nearest(const JointVector& q) const {
    int best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
      const double d = (nodes[i].q - q).squaredNorm();
      if (d < best_distance) best_distance = d, best = i;
    }
    return best;
  }
  // The configurations from the root to node `i`.
  Path branchTo(int i) const {
    Path path;
    for (; i >= 0; i = nodes[i].parent) path.push_back(nodes[i].q);
    std::reverse(path.begin(), path.end());
    return path;
  }
};

enum class Growth { trapped, advanced, reached };

class Connect {
 public:
  Connect(const CollisionWorld& world, const FreeMotionOptions& options)
      : world_(world), options_(options) {}

  // One step of `tree` towards `target`: at most options.step long, kept if clear.
  Growth extend(Tree& tree, const JointVector& target) const {
    const int near = tree.nearest(target);
    const JointVector from = tree.nodes[near].q;
    const double distance = (target - from).norm();
    const bool reaches = distance <= options_.step;
    const JointVector to =
        reaches ? target : JointVector(from + (target - from) * (options_.step / distance));
    if (!segmentClear(world_, from, to, options_.resolution)) return Growth::trapped;
    tree.nodes.push_back({to, near});
    return reaches ? Growth::reached : Growth::advanced;
  }

  // Steps `tree` towards `target` until it gets there or is stopped.
  Growth connect(Tree& tree, const JointVector& target) const {
    Growth growth;
    do growth = extend(tree, target);
    while (growth == Growth::advanced);
    return growth;
  }

 private:
  const CollisionWorld& world_;
  const FreeMotionOptions& options_;
};

JointVector sample(const ArmModel& arm, std::mt19937& rng) {
  JointVector q(arm.dof());
  for (int j = 0; j < arm.dof(); ++j)
    q[j] =
        std::uniform_real_distribution<double>(arm.joints()[j].lower, arm.joints()[j].upper)(rng);
  return q;
}

}  // namespace

bool segmentClear(const CollisionWorld& world, const JointVector& a, const JointVector& b,
                  double resolution) {
  const int steps =
      std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / resolution)));
  return !world.checkSegment(a, b, steps).collides;
}

std::optional<Path> planFreeMotion(const ArmModel& arm, const CollisionWorld& world,
                                   const JointVector& start, const JointVector& goal,
                                   const FreeMotionOptions& options, std::mt19937& rng,
                                   Clock::time_point deadline, Explored* explored) {
  if (world.inCollision(start) || world.inCollision(goal)) return std::nullopt;
  if (segmentClear(world, start, goal, options.resolution)) return Path{start, goal};
  Tree from_start{{{start, -1}}}, from_goal{{{goal, -1}}};
  Tree* a = &from_start;
  Tree* b = &from_goal;
  const Connect grow(world, options);
  for (int i = 0; i < options.max_iterations && Clock::now() < deadline; ++i) {
    // Tree a takes a step towards a random configuration; tree b then runs to where it got.
    if (grow.extend(*a, sample(arm, rng)) != Growth::trapped &&
        grow.connect(*b, a->nodes.back().q) == Growth::reached) {
      Path path = from_start.branchTo(static_cast<int>(from_start.nodes.size()) - 1);
      Path rest = from_goal.branchTo(static_cast<int>(from_goal.nodes.size()) - 1);
      // Both trees end at the same configuration: keep it once.
      path.insert(path.end(), rest.rbegin() + 1, rest.rend());
      return path;
    }
    std::swap(a, b);
  }
  if (explored) {
    explored->start_side.clear();
    explored->goal_side.clear();
    for (const auto& node : from_start.nodes) explored->start_side.push_back(node.q);
    for (const auto& node : from_goal.nodes) explored->goal_side.push_back(node.q);
  }
  return std::nullopt;
}

bool joinsAny(const CollisionWorld& world, const JointVector& q, const Path& reached, int tries,
              double resolution) {
  std::vector<std::pair<double, int>> near;
  for (int i = 0; i < static_cast<int>(reached.size()); ++i)
    near.push_back({(reached[i] - q).squaredNorm(), i});
  const size_t keep = std::min<size_t>(near.size(), static_cast<size_t>(tries));
  std::partial_sort(near.begin(), near.begin() + keep, near.end());
  for (size_t k = 0; k < keep; ++k)
    if (segmentClear(world, reached[near[k].second], q, resolution)) return true;
  return false;
}

}  // namespace manip::reference
