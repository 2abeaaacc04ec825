#include "plane_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <utility>

namespace manip::rrt {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr std::int64_t kCellBias = 1 << 20;  // grid indices made non-negative for the key
// Goals closer than this to one another share a position for the heuristic.
constexpr double kSamePosition = 1e-4;
// Both fronts' states together, about 400 bytes each with their tree nodes and edges.
constexpr int kMaxLatticeStates = 1'000'000;

double distance(const PlanarPose& a, const PlanarPose& b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}

void requirePositive(PluginParams& params, const char* key, double value) {
  if (!(value > 0.0)) params.fail(key, std::string("'") + key + "' must be positive");
}

// The grid's keys hold 2^20 cells each way from the origin and 2^19 headings: the smallest
// cells keep a table of hundreds of metres inside them. The state cap bounds the memory.
void checkLatticeRanges(PluginParams& params, const LatticeParameters& l) {
  requirePositive(params, "lattice_cell", l.cell_size);
  requirePositive(params, "lattice_heading_cell", l.heading_cell);
  requirePositive(params, "lattice_goal_reach", l.goal_reach);
  params.requireRange("lattice_cell", l.cell_size, 0.0005, 0.05, " m");
  params.requireRange("lattice_heading_cell", l.heading_cell, 0.5 * kDegree, std::numbers::pi,
                      " rad", "0.5 to 180 deg");
  if (l.weight < 1.0) params.fail("lattice_weight", "'lattice_weight' must be at least 1");
  params.requireRange("lattice_weight", l.weight, 1.0, 100.0, "");
  params.requireRange("lattice_goal_reach", l.goal_reach, 0.001, 0.5, " m");
  params.requireRange("lattice_meet_tries", l.meet_tries, 1, 64, " joins",
                      "each is a steered motion, tried for every new state");
  params.requireRange(
      "lattice_max_states", l.max_states, 16, kMaxLatticeStates, " states",
      "about 400 bytes a state: " + std::to_string(kMaxLatticeStates) + " is about 400 MB");
}

// Each move is followed by IK at its waypoints: the bounds keep a move a few hundred of them.
void checkMoveRanges(PluginParams& params, const PlaneMoveParameters& m) {
  for (const auto& [key, value] : {std::pair{"lattice_push_length", m.push_length},
                                   {"lattice_turn_angle", m.turn_angle},
                                   {"lattice_waypoint_spacing", m.waypoint_spacing},
                                   {"lattice_waypoint_turn", m.waypoint_turn}})
    requirePositive(params, key, value);
  params.requireRange("lattice_push_length", m.push_length, 0.001, 0.1, " m");
  params.requireRange("lattice_turn_angle", m.turn_angle, 0.5 * kDegree, std::numbers::pi, " rad",
                      "0.5 to 180 deg");
  params.requireRange("lattice_waypoint_spacing", m.waypoint_spacing, 0.0005, 0.05, " m");
  params.requireRange("lattice_waypoint_turn", m.waypoint_turn, 0.1 * kDegree, 10 * kDegree, " rad",
                      "0.1 to 10 deg");
}

}  // namespace

CarryingSearch readCarryingSearch(PluginParams& params) {
  CarryingSearch search;
  const std::string kind = params.text("constrained_search", "lattice");
  if (kind != "lattice" && kind != "rrt")
    params.fail("constrained_search", "'constrained_search' must be 'lattice' or 'rrt'");
  search.lattice = kind == "lattice";
  search.fallback = params.flag("lattice_fallback", false);
  LatticeParameters& l = search.lattice_parameters;
  l.cell_size = params.number("lattice_cell", l.cell_size);
  l.heading_cell = params.number("lattice_heading_cell", l.heading_cell);
  l.weight = params.number("lattice_weight", l.weight);
  l.goal_reach = params.number("lattice_goal_reach", l.goal_reach);
  l.meet_tries = params.integer("lattice_meet_tries", l.meet_tries);
  l.max_states = params.integer("lattice_max_states", l.max_states);
  PlaneMoveParameters& m = search.moves;
  m.push_length = params.number("lattice_push_length", m.push_length);
  m.turn_angle = params.number("lattice_turn_angle", m.turn_angle);
  m.waypoint_spacing = params.number("lattice_waypoint_spacing", m.waypoint_spacing);
  m.waypoint_turn = params.number("lattice_waypoint_turn", m.waypoint_turn);
  checkLatticeRanges(params, l);
  checkMoveRanges(params, m);
  return search;
}

LatticeFront::LatticeFront(const PlaneMoves& moves, const MotionValidator& validator, Motion motion,
                           const LatticeParameters& parameters)
    : moves_(moves),
      validator_(validator),
      motion_(motion),
      parameters_(parameters),
      heading_cells_(std::max<std::int64_t>(
          1, std::llround(2 * std::numbers::pi / parameters.heading_cell))) {}

LatticeFront::Cell LatticeFront::cellOf(const PlanarPose& pose, int branch) const {
  const double turn = (pose.heading + std::numbers::pi) / (2 * std::numbers::pi);
  return {static_cast<std::int64_t>(std::floor(pose.x / parameters_.cell_size)),
          static_cast<std::int64_t>(std::floor(pose.y / parameters_.cell_size)),
          static_cast<std::int64_t>(std::floor(turn * static_cast<double>(heading_cells_))),
          branch};
}

std::uint64_t LatticeFront::keyOf(const Cell& cell) const {
  const std::int64_t heading = ((cell.heading % heading_cells_) + heading_cells_) % heading_cells_;
  return (static_cast<std::uint64_t>(cell.x + kCellBias) << 42) |
         (static_cast<std::uint64_t>(cell.y + kCellBias) << 20) |
         (static_cast<std::uint64_t>(cell.branch) << 19) | static_cast<std::uint64_t>(heading);
}

double LatticeFront::heuristic(const PlanarPose& pose) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const PlanarPose& aim : aims_) nearest = std::min(nearest, distance(aim, pose));
  return nearest;
}

void LatticeFront::push(int node) {
  const State& state = states_[static_cast<size_t>(node)];
  open_.push_back({state.cost + parameters_.weight * heuristic(state.pose), node});
  std::push_heap(open_.begin(), open_.end(), std::greater<>());
}

void LatticeFront::reset(Tree& tree, const std::vector<PlanarPose>& aims) {
  tree_ = &tree;
  roots_ = tree.size();
  expansions_ = 0;
  aims_.clear();
  for (const PlanarPose& aim : aims)
    if (std::none_of(aims_.begin(), aims_.end(),
                     [&](const PlanarPose& known) { return distance(known, aim) < kSamePosition; }))
      aims_.push_back(aim);
  states_.clear();
  cells_.clear();
  open_.clear();
  JointVector q;
  for (int root = 0; root < roots_; ++root) {
    tree.get(root, q);
    states_.push_back({moves_.toolPose(q), 0.0, false, branchOf(q)});
    cells_.emplace(keyOf(cellOf(states_.back().pose, states_.back().branch)), root);
    push(root);  // every root is grown, whatever shares its cell
  }
}

void LatticeFront::expandNext(std::vector<int>& added) {
  int node = -1;
  while (!open_.empty() && node < 0) {
    std::pop_heap(open_.begin(), open_.end(), std::greater<>());
    const int candidate = open_.back().second;
    open_.pop_back();
    const State& state = states_[static_cast<size_t>(candidate)];
    // Skipped: a state already expanded, or one a cheaper state replaced in its cell.
    if (state.expanded) continue;
    if (candidate >= roots_ && cells_[keyOf(cellOf(state.pose, state.branch))] != candidate)
      continue;
    node = candidate;
  }
  if (node < 0) return;
  states_[static_cast<size_t>(node)].expanded = true;
  ++expansions_;
  JointVector q;
  tree_->get(node, q);
  const State from = states_[static_cast<size_t>(node)];  // a copy: states_ grows below
  // Turns in place only where arcs leave the arm's reach or limits (a wrist at its limit; how
  // many, PlaneMoves says from the arm): anywhere else, and where an arc only meets an
  // obstacle, they multiply the states that differ by heading alone (crowded scenes 25-40%
  // slower).
  int arcs_refused = 0;
  for (const PlaneMove& move : moves_.moves()) {
    if (move.pivot != 0.0 && arcs_refused < moves_.arcsRefusedBeforePivots()) continue;
    const bool arc = move.curvature != 0.0;
    const PlanarPose end = moves_.end(from.pose, move, motion_);
    const double cost = from.cost + move.cost;
    std::uint64_t key = keyOf(cellOf(end, from.branch));
    // The end pose is known before any IK: a cell that holds a cheaper state costs nothing.
    const auto known = cells_.find(key);
    if (known != cells_.end()) {
      const State& there = states_[static_cast<size_t>(known->second)];
      if (there.expanded || there.cost <= cost) continue;
    }
    waypoints_.clear();
    if (!moves_.follow(q, from.pose, move, motion_, waypoints_)) {
      if (arc) ++arcs_refused;
      continue;
    }
    if (validator_.checkPieces(q, waypoints_) != MotionCheck::valid) continue;
    const int branch = branchOf(waypoints_.back());
    if (branch != from.branch) {
      key = keyOf(cellOf(end, branch));
      const auto taken = cells_.find(key);
      if (taken != cells_.end() && (states_[static_cast<size_t>(taken->second)].expanded ||
                                    states_[static_cast<size_t>(taken->second)].cost <= cost))
        continue;
    }
    const int child = tree_->add(waypoints_.back(), node, waypoints_);
    states_.push_back({end, cost, false, branch});
    cells_[key] = child;
    push(child);
    added.push_back(child);
  }
}

void LatticeFront::near(const PlanarPose& pose, std::vector<int>& out) const {
  const Cell centre = cellOf(pose, 0);
  for (int branch = 0; branch <= 1; ++branch)
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dh = -1; dh <= 1; ++dh) {
          const auto found =
              cells_.find(keyOf({centre.x + dx, centre.y + dy, centre.heading + dh, branch}));
          if (found != cells_.end()) out.push_back(found->second);
        }
}

std::string describeFailure(const LatticeResult& result, int goals,
                            const LatticeParameters& parameters) {
  char grid[64];
  std::snprintf(grid, sizeof grid, "%.1f mm x %.1f deg", parameters.cell_size * 1000,
                parameters.heading_cell / kDegree);
  const std::string sides = std::to_string(result.start_states) + " states from the start, " +
                            std::to_string(result.goal_states) + " traced back from the " +
                            std::to_string(goals) + " goals";
  switch (result.outcome) {
    case LatticeOutcome::exhausted:
      return std::string(
                 "the piece cannot be carried there: searching the tool's plane pose by "
                 "pushes and arcs (collision-free, within the joint limits, on a ") +
             std::string(grid) + " grid), every state " +
             (result.goal_side_spent ? "from which a goal can still be pushed into"
                                     : "the start can push the piece to") +
             " was reached and the two sides never meet (" + sides + ")";
    case LatticeOutcome::state_limit:
      return "the plane search stopped at its cap of " + std::to_string(parameters.max_states) +
             " states (lattice_max_states) before the two sides met (" + sides + ")";
    default:
      return "the plane search had " + sides;
  }
}

PlaneLattice::PlaneLattice(const PlaneMoves& moves, const MotionValidator& validator,
                           const MotionConstraint& constraint, const LatticeParameters& parameters)
    : moves_(moves),
      validator_(validator),
      constraint_(constraint),
      parameters_(parameters),
      forward_(moves, validator, Motion::forward, parameters),
      backward_(moves, validator, Motion::backward, parameters) {}

LatticeResult PlaneLattice::search(Tree& start_tree, Tree& goal_tree, Clock::time_point deadline,
                                   const std::atomic<bool>* cancel) {
  start_tree_ = &start_tree;
  goal_tree_ = &goal_tree;
  LatticeResult result;
  std::vector<PlanarPose> goals, start{moves_.toolPose(start_tree.get(0, a_))};
  for (int g = 0; g < goal_tree.size(); ++g) goals.push_back(moves_.toolPose(goal_tree.get(g, a_)));
  forward_.reset(start_tree, goals);
  backward_.reset(goal_tree, start);
  auto finish = [&](LatticeOutcome outcome) {
    result.outcome = outcome;
    result.expansions = forward_.expansions() + backward_.expansions();
    result.start_states = start_tree.size();
    result.goal_states = goal_tree.size();
    return result;
  };
  if (meet(0, true, result)) return finish(LatticeOutcome::reached);
  for (long round = 0;; ++round) {
    if ((round & 15) == 0) {
      if (cancel && cancel->load()) return finish(LatticeOutcome::cancelled);
      if (Clock::now() > deadline) return finish(LatticeOutcome::time_limit);
    }
    // A spent front has reached every state it can: the two cannot meet.
    if (forward_.spent() || backward_.spent()) {
      result.goal_side_spent = backward_.spent();
      return finish(LatticeOutcome::exhausted);
    }
    const bool forward = forward_.openCount() <= backward_.openCount();
    added_.clear();
    (forward ? forward_ : backward_).expandNext(added_);
    for (const int node : added_)
      if (meet(node, forward, result)) return finish(LatticeOutcome::reached);
    if (start_tree.size() + goal_tree.size() >= parameters_.max_states)
      return finish(LatticeOutcome::state_limit);
  }
}

bool PlaneLattice::meet(int node, bool forward, LatticeResult& result) {
  const LatticeFront& mine = forward ? forward_ : backward_;
  const LatticeFront& other = forward ? backward_ : forward_;
  const PlanarPose& here = mine.pose(node);
  near_.clear();
  other.near(here, near_);
  for (int root = 0; root < other.roots(); ++root)
    if (distance(other.pose(root), here) <= parameters_.goal_reach &&
        std::find(near_.begin(), near_.end(), root) == near_.end())
      near_.push_back(root);
  // Best aligned first: when both headings lie along the chord from the start side's state
  // to the goal side's, the two are a straight push apart.
  ranked_.clear();
  for (const int there : near_) {
    const PlanarPose& f = forward ? here : other.pose(there);
    const PlanarPose& b = forward ? other.pose(there) : here;
    const double gap = distance(f, b);
    const double chord = gap > 1e-3 ? std::atan2(b.y - f.y, b.x - f.x) : f.heading;
    ranked_.push_back({std::abs(wrapAngle(f.heading - chord)) +
                           std::abs(wrapAngle(b.heading - chord)) + gap / parameters_.goal_reach,
                       there});
  }
  std::sort(ranked_.begin(), ranked_.end());
  const int tries = std::min(parameters_.meet_tries, static_cast<int>(ranked_.size()));
  for (int t = 0; t < tries; ++t) {
    const int there = ranked_[static_cast<size_t>(t)].second;
    if (forward ? join(node, there, result) : join(there, node, result)) return true;
  }
  return false;
}

bool PlaneLattice::join(int in_start, int in_goal, LatticeResult& result) {
  start_tree_->get(in_start, a_);
  goal_tree_->get(in_goal, b_);
  waypoints_.clear();
  if (!constraint_.steer(a_, b_, Motion::forward, waypoints_)) return false;
  if (validator_.checkPieces(a_, waypoints_) != MotionCheck::valid) return false;
  result.in_start = start_tree_->add(b_, in_start, waypoints_);
  result.in_goal = in_goal;
  return true;
}

}  // namespace manip::rrt
