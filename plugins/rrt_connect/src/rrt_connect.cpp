// Role `planner`: RRT-Connect (J. Kuffner and S. LaValle, "RRT-Connect: An Efficient Approach
// to Single-Query Path Planning", ICRA 2000), as the seed thesis uses it for the Grasper:
//  - one tree grows from the start, one from the goal set (every valid goal is a root of the
//    goal tree, so any of them will do; the seed used a temporary shared root instead);
//  - with a motion constraint (carrying), the search is over the tool's plane pose instead
//    (plane_lattice.hpp: Hybrid A* from both ends, growing by pushes and arcs, joined by the
//    constraint's steered motion), unless `constrained_search: rrt`: then every edge is the
//    constraint's steered motion instead of a straight line, a tree growing by `step_size`
//    along the motion the constraint steers towards the sample, the goal tree along motions
//    the robot will run backwards (the seed's CreateNewQ, turning the bracket when a step would
//    pull, is part of that steering). In joint space the carrying motions form thin tubes (one
//    IK branch, the wrist's +-150 deg, pushes only forwards) that a tree grown towards uniform
//    joint samples rarely follows: with squares 6 and 8 taken it spent 30 s on the delivery to
//    square 2, for every seed, where the plane search shows in 0.11 s that there is none;
//  - random shortcut smoothing, 2N attempts for an N-point path, each shortcut one motion of
//    the same validator, then redundant waypoints go; the constrained path is expanded into
//    the constraint's waypoints at the end;
//  - the time limit is the budget: after `restart_after` fruitless iterations the trees start
//    again from new samples, until a path is found or the time (or max_iterations) is spent.
// The unconstrained search loop allocates nothing once the trees have grown to their size:
// trees are flat arrays kept between queries, joint vectors have fixed capacity.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <string>

#include "manip/arm_model.hpp"
#include "manip/motion_validator.hpp"
#include "manip/planner.hpp"
#include "plane_lattice.hpp"
#include "smoothing.hpp"
#include "tree.hpp"

namespace manip::rrt {
namespace {

using Clock = std::chrono::steady_clock;

enum class Growth { trapped, advanced, reached };

// Both trees reserve `initial_capacity` nodes at the start of every query: per node the joints
// (at most kMaxJoints doubles), the parent and the start of its edge, twice. The cap keeps that
// to about 145 MB; the trees grow past their reservation when a search needs more.
constexpr int kMaxInitialCapacity = 1'000'000;
// Restarts bound the trees: between two, a search keeps every node it grew.
constexpr int kMaxRestartAfter = 1'000'000;

class RrtConnect : public Planner {
 public:
  explicit RrtConnect(PluginContext& context) : arm_(context.arm), ik_(context.ik) {
    if (!arm_) throw Error("rrt_connect needs an arm_model");
    PluginParams& params = context.params;
    carrying_ = readCarryingSearch(params);
    initial_capacity_ = params.integer("initial_capacity", 4096);
    direct_attempts_ = params.integer("direct_attempts", 3);
    restart_after_ = params.integer("restart_after", 5000);
    goal_bias_ = params.number("goal_bias", 0.2);
    if (!(goal_bias_ >= 0.0 && goal_bias_ <= 1.0))
      params.fail("goal_bias", "'goal_bias' must be between 0 and 1");
    params.requireRange("restart_after", restart_after_, 1, kMaxRestartAfter, " iterations",
                        "between restarts the trees keep every node they grow");
    params.requireRange("direct_attempts", direct_attempts_, 0, 1000, " goals");
    const size_t node_bytes = 2 * (kMaxJoints * sizeof(double) + sizeof(int) + sizeof(size_t));
    params.requireRange("initial_capacity", initial_capacity_, 16, kMaxInitialCapacity, " nodes",
                        "both trees reserve it at once, " + std::to_string(node_bytes) +
                            " bytes a node: " + std::to_string(kMaxInitialCapacity) + " is about " +
                            std::to_string((node_bytes * kMaxInitialCapacity + (1 << 19)) >> 20) +
                            " MB");
  }

  PlanningResult plan(const PlanningProblem& problem) override {
    const auto started = Clock::now();
    PlanningResult result;
    const PlanningParameters& parameters = problem.parameters;
    if (!problem.world) throw Error("rrt_connect: the planning problem has no collision world");
    if (!(parameters.step_size > 0.0)) throw Error("rrt_connect: step_size must be positive");
    if (problem.start.size() != arm_->dof())
      throw Error("rrt_connect: the start has the wrong number of joints");
    validator_.emplace(*arm_, *problem.world, problem.constraint, parameters.check_resolution);
    constraint_ = problem.constraint;
    step_ = parameters.step_size;
    statistics_ = PlanningStatistics{};
    rng_.seed(parameters.seed);

    // Trees keep what they grew to in earlier queries; they only allocate beyond that.
    start_tree_.reset(arm_->dof(), static_cast<size_t>(initial_capacity_));
    goal_tree_.reset(arm_->dof(), static_cast<size_t>(initial_capacity_));
    result.status = search(problem, started, result.message);
    statistics_.start_tree_size = start_tree_.size();
    statistics_.goal_tree_size = goal_tree_.size();
    statistics_.planning_time = std::chrono::duration<double>(Clock::now() - started).count();
    if (result.status == PlanStatus::solved) {
      const auto smoothing_started = Clock::now();
      if (parameters.smooth) smoother_.smooth(*validator_, rng_, path_, edges_);
      result.path.assign(path_.begin(), path_.begin() + 1);
      for (const Path& edge : edges_)
        result.path.insert(result.path.end(), edge.begin(), edge.end());
      statistics_.smoothing_time =
          std::chrono::duration<double>(Clock::now() - smoothing_started).count();
    }
    statistics_.collision_checks = validator_->collisionChecks();
    result.statistics = statistics_;
    validator_.reset();  // it refers to the problem's world
    return result;
  }

 private:
  PlanStatus search(const PlanningProblem& problem, Clock::time_point started,
                    std::string& message) {
    const PlanningParameters& parameters = problem.parameters;
    if (!validator_->stateValid(problem.start)) {
      message = "the start configuration is outside the limits or in collision";
      return PlanStatus::start_invalid;
    }
    start_tree_.add(problem.start, -1);
    for (const JointVector& goal : problem.goals)
      if (goal.size() == arm_->dof() && validator_->stateValid(goal)) goal_tree_.add(goal, -1);
    if (goal_tree_.size() == 0) {
      message = "none of the " + std::to_string(problem.goals.size()) +
                " goals is inside the limits and collision-free";
      return PlanStatus::goals_invalid;
    }

    // The straight way first: connect the start towards the first goals, in the order given
    // (callers put the likeliest first), repairing steps as in any connect.
    for (int g = 0; g < std::min(direct_attempts_, goal_tree_.size()); ++g) {
      goal_tree_.get(g, random_);
      int met = -1;
      if (connect(start_tree_, random_, met) == Growth::reached) {
        extractPath(met, g);
        return PlanStatus::solved;
      }
    }

    const int roots = goal_tree_.size();
    if (constraint_ && constraint_->carrying() && carrying_.lattice && ik_) {
      // The lattice's states are the trees' nodes from the roots on.
      start_tree_.truncate(1);
      goal_tree_.truncate(roots);
      if (const std::optional<PlanStatus> status = searchLattice(problem, started, message))
        return *status;
      start_tree_.truncate(1);
      goal_tree_.truncate(roots);
    }

    Tree* a = &start_tree_;
    Tree* b = &goal_tree_;
    for (int iteration = 1; iteration <= parameters.max_iterations; ++iteration) {
      statistics_.iterations = iteration;
      if (iteration % restart_after_ == 0) restart(roots);
      if ((iteration & 31) == 0) {
        if (problem.cancel && problem.cancel->load()) {
          message = "cancelled";
          return PlanStatus::cancelled;
        }
        if (std::chrono::duration<double>(Clock::now() - started).count() > parameters.time_limit) {
          message =
              "no path within the time limit of " + std::to_string(parameters.time_limit) + " s";
          return PlanStatus::time_limit;
        }
      }
      sample(*a, roots, random_);
      int added = -1;
      if (extend(*a, a->nearest(random_), random_, added) != Growth::trapped) {
        a->get(added, reached_);
        int met = -1;
        if (connect(*b, reached_, met) == Growth::reached) {
          if (a == &start_tree_)
            extractPath(added, met);
          else
            extractPath(met, added);
          return PlanStatus::solved;
        }
      }
      std::swap(a, b);
    }
    message = "no path within " + std::to_string(parameters.max_iterations) +
              " iterations: " + describeGap(roots);
    return PlanStatus::iteration_limit;
  }

  // Why two trees that never met did not: their sizes, and where they came closest (which goal
  // the nearest goal-tree node grew from, and how far apart in the largest joint). A search
  // cut off by its cap answers with this rather than with the time limit.
  std::string describeGap(int goals) const {
    double closest = std::numeric_limits<double>::infinity();
    int goal_node = 0;
    JointVector q, near;
    for (int g = 0; g < goal_tree_.size(); ++g) {
      goal_tree_.get(g, q);
      start_tree_.get(start_tree_.nearest(q), near);
      const double gap = (q - near).cwiseAbs().maxCoeff();
      if (gap < closest) closest = gap, goal_node = g;
    }
    int goal = goal_node;
    while (goal_tree_.parent(goal) >= 0) goal = goal_tree_.parent(goal);
    char text[320];
    std::snprintf(text, sizeof text,
                  "the start's tree (%d nodes) and the tree grown from the %d goals (%d nodes) "
                  "never met; they came closest, %.3f rad apart in the largest joint, on the "
                  "branch of goal %d of %d, %s",
                  start_tree_.size(), goals, goal_tree_.size(), closest, goal + 1, goals,
                  goal_node == goal ? "at the goal itself (nothing grown from it came nearer)"
                                    : "away from the goal (a gap between two free regions)");
    return text;
  }

  // The constrained search over the tool's plane pose (plane_lattice.hpp). nullopt: the lattice
  // was spent and the rest of the time goes to RRT-Connect (`lattice_fallback`).
  std::optional<PlanStatus> searchLattice(const PlanningProblem& problem, Clock::time_point started,
                                          std::string& message) {
    const PlaneMoves moves(*arm_, *ik_, *constraint_, *constraint_->carrying(), carrying_.moves);
    PlaneLattice lattice(moves, *validator_, *constraint_, carrying_.lattice_parameters);
    const auto deadline =
        started + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(problem.parameters.time_limit));
    const int goals = goal_tree_.size();
    const LatticeResult found = lattice.search(start_tree_, goal_tree_, deadline, problem.cancel);
    statistics_.iterations = found.expansions;
    switch (found.outcome) {
      case LatticeOutcome::reached:
        extractPath(found.in_start, found.in_goal);
        return PlanStatus::solved;
      case LatticeOutcome::cancelled:
        message = "cancelled";
        return PlanStatus::cancelled;
      case LatticeOutcome::time_limit:
        message = "no path within the time limit of " +
                  std::to_string(problem.parameters.time_limit) + " s (" +
                  describeFailure(found, goals, carrying_.lattice_parameters) + ")";
        return PlanStatus::time_limit;
      case LatticeOutcome::exhausted:
      case LatticeOutcome::state_limit:
        break;
    }
    if (carrying_.fallback) return std::nullopt;
    message = describeFailure(found, goals, carrying_.lattice_parameters);
    return PlanStatus::iteration_limit;
  }

  // Both trees back to their roots; the random stream goes on, so the next search differs.
  void restart(int goal_roots) {
    start_tree_.truncate(1);
    goal_tree_.truncate(goal_roots);
    ++statistics_.restarts;
  }

  Motion motionOf(const Tree& tree) const {
    return &tree == &start_tree_ ? Motion::forward : Motion::backward;
  }

  // A uniform sample; with a constraint, with probability goal_bias the other tree's root
  // instead (a random goal for the start tree, the start for the goal tree): steered motions
  // rarely meet at an arbitrary node, but a push towards the goal often arrives in a hold.
  void sample(const Tree& growing, int goal_roots, JointVector& q) {
    if (constraint_ && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < goal_bias_) {
      if (&growing == &start_tree_)
        goal_tree_.get(std::uniform_int_distribution<int>(0, goal_roots - 1)(rng_), q);
      else
        start_tree_.get(0, q);
      return;
    }
    q.resize(arm_->dof());
    for (int j = 0; j < arm_->dof(); ++j)
      q[j] = std::uniform_real_distribution<double>(arm_->joints()[j].lower,
                                                    arm_->joints()[j].upper)(rng_);
  }

  // One step of at most step_size from node `from` towards `target`, checked the way it will
  // be executed.
  Growth extend(Tree& tree, int from, const JointVector& target, int& added) {
    if (constraint_) return grow(tree, from, target, 1, false, added);
    tree.get(from, from_);
    const Growth growth = step(from_, target, motionOf(tree), to_);
    if (growth == Growth::trapped) return growth;
    added = tree.add(to_, from);
    return growth;
  }

  // The straight step from `from` towards `target` into `to`, validated. Returns reached when
  // `to` is the target, advanced when it got closer, trapped when no valid step exists.
  Growth step(const JointVector& from, const JointVector& target, Motion motion, JointVector& to) {
    const double distance = (target - from).norm();
    const bool reaches = distance <= step_;
    to = reaches ? target : JointVector(from + (target - from) * (step_ / distance));
    if (checkStep(from, to, motion) != MotionCheck::valid) return Growth::trapped;
    return reaches ? Growth::reached : Growth::advanced;
  }

  // Up to `max_steps` nodes along the motion the constraint steers from node `from` towards
  // `target` (arriving `exactly` there, or however the constraint arrives), one every
  // step_size of joint-space travel; `last` is the last node added. The motion is steered once
  // and checked piece by piece as it grows; each node keeps the waypoints from its parent, so
  // the path returned is the motion that was checked.
  Growth grow(Tree& tree, int from, const JointVector& target, int max_steps, bool exactly,
              int& last) {
    const Motion motion = motionOf(tree);
    steered_.clear();
    tree.get(from, from_);
    const bool whole = exactly ? constraint_->steer(from_, target, motion, steered_)
                               : constraint_->steerToward(from_, target, motion, steered_);
    int node = from;
    int steps = 0;
    size_t edge_start = 0;  // first waypoint after `node`
    double along = 0.0;
    for (size_t k = 0; k < steered_.size() && steps < max_steps; ++k) {
      const JointVector& previous = k == 0 ? from_ : steered_[k - 1];
      if (validator_->checkPieces(previous, {&steered_[k], 1}) != MotionCheck::valid) break;
      along += (steered_[k] - previous).norm();
      const bool end = k + 1 == steered_.size();
      if (along < step_ && !end) continue;
      node = last = tree.add(steered_[k], node, {steered_.data() + edge_start, k + 1 - edge_start});
      edge_start = k + 1;
      along = 0.0;
      ++steps;
      if (end && whole) return Growth::reached;
    }
    return steps > 0 ? Growth::advanced : Growth::trapped;
  }

  // The step as the robot will run it: forwards in the start tree, backwards in the goal tree.
  MotionCheck checkStep(const JointVector& from, const JointVector& to, Motion motion) const {
    if (motion == Motion::forward) return validator_->checkMotion(from, to);
    if (!validator_->stateValid(to)) return MotionCheck::collision;
    return validator_->checkMotion(to, from);
  }

  // Extends towards `target` until it is reached or growth stops.
  Growth connect(Tree& tree, const JointVector& target, int& last) {
    const int start = tree.nearest(target);
    if (constraint_) return grow(tree, start, target, std::numeric_limits<int>::max(), true, last);
    int node = start;
    for (;;) {
      int added = -1;
      const Growth growth = extend(tree, node, target, added);
      if (added >= 0) last = added;
      if (growth != Growth::advanced) return added >= 0 ? growth : Growth::trapped;
      node = added;
    }
  }

  // The path from the start tree's root to `in_start`, then from `in_goal` (the same
  // configuration) down to its goal root: its nodes in path_, and in edges_ the waypoints of
  // each motion between consecutive nodes, in the order the robot runs them.
  void extractPath(int in_start, int in_goal) {
    path_.clear();
    edges_.clear();
    for (int node = in_start; node >= 0; node = start_tree_.parent(node)) {
      path_.push_back(start_tree_.get(node, from_));
      if (start_tree_.parent(node) >= 0) edges_.push_back(edgeOf(start_tree_, node, false));
    }
    std::reverse(path_.begin(), path_.end());
    std::reverse(edges_.begin(), edges_.end());
    for (int node = in_goal; goal_tree_.parent(node) >= 0; node = goal_tree_.parent(node)) {
      path_.push_back(goal_tree_.get(goal_tree_.parent(node), from_));
      edges_.push_back(edgeOf(goal_tree_, node, true));
    }
  }

  // The executed waypoints of the motion between `node` and its parent: parent to node in the
  // start tree; node to parent in the goal tree, whose edges are listed from the parent.
  Path edgeOf(const Tree& tree, int node, bool backwards) const {
    JointVector q;
    const std::span<const JointVector> edge = tree.edge(node);
    if (edge.empty()) return {tree.get(backwards ? tree.parent(node) : node, q)};
    if (!backwards) return Path(edge.begin(), edge.end());
    Path reversed(edge.rbegin() + 1, edge.rend());
    reversed.push_back(tree.get(tree.parent(node), q));
    return reversed;
  }

  const ArmModel* arm_;
  const IkSolver* ik_;  // may be null: then constrained problems are searched by RRT-Connect
  CarryingSearch carrying_;
  int initial_capacity_;
  int direct_attempts_;  // goals tried by a direct connect before sampling
  int restart_after_;    // iterations without a path before the trees start again
  double goal_bias_;     // constrained search: how often to grow towards the other root
  PathSmoother smoother_;
  // Per query.
  std::optional<MotionValidator> validator_;  // for the query under way
  const MotionConstraint* constraint_ = nullptr;
  double step_ = 0.1;
  PlanningStatistics statistics_;
  std::mt19937 rng_;
  // Kept between queries so a warm planner does not allocate.
  Tree start_tree_, goal_tree_;
  Path path_, steered_;
  std::vector<Path> edges_;  // edges_[k]: the executed waypoints from path_[k] to path_[k + 1]
  JointVector random_, reached_, from_, to_;
};

}  // namespace
}  // namespace manip::rrt

MANIP_PLUGIN(manip::Planner, "rrt_connect", manip::rrt::RrtConnect)
