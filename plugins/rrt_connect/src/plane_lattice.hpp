// The constrained (carrying) search: Hybrid A* over the tool's plane pose (x, y, heading), after
// D. Dolgov, S. Thrun, M. Montemerlo and J. Diebel, "Path Planning for Autonomous Vehicles in
// Unknown Semi-structured Environments" (International Journal of Robotics Research 29(5),
// 2010), run from both ends (I. Pohl, "Bi-directional Search", Machine Intelligence 6, 1971).
//
// Each state is a continuous pose with the joint configuration that holds it. States grow by
// the hand's own moves (plane_moves.hpp: pushes inside the cone, tight arcs and, where an arc
// leaves the reach or the limits, the constraint's turns in place; mapped to
// joints by IK on the arm's branch, each joint piece judged by the constraint and checked for
// limits and collisions): forwards from the start, and traced back from every goal, so the
// goal front holds the states from which a goal can be pushed into. A cell of the (x, y,
// heading) grid keeps the cheapest state of each front that reached it. When a new state lies
// near states of the other front (the neighbouring cells, or within `goal_reach` of its
// roots), the constraint's own steered motion (for the c-bracket, a Dubins path of pushes and
// arcs) tries to join them: the analytic expansion of the paper, aimed at the other front.
// The front with fewer open states grows first, so a goal the hand cannot push into (a pocket
// closed by the other pieces, the reach and the wrist) is found out after the few hundred
// states of its pocket, not after the whole table.
//
// Measured against the joint-space RRT-Connect it replaced, on the 252 boards with two pieces
// placed (the next piece from the spawn to a free square): 230 solved within 10 s and 22 time
// outs before; 243 solved (median 2 ms, worst 0.49 s) and 9 reported impossible within 0.34 s
// after. The benchmark suite's median request is unchanged (0.97 ms), its corridor scene went
// from 2.2 s (2 of 3 solved) to 11 ms.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "manip/motion_validator.hpp"
#include "manip/plugin_params.hpp"
#include "plane_moves.hpp"
#include "tree.hpp"

namespace manip::rrt {

struct LatticeParameters {
  double cell_size = 0.005;                  // m, of the grid's x and y
  double heading_cell = 0.2617993877991494;  // rad (15 deg), of its heading
  double weight = 1.5;                       // f = cost + weight * distance to the other end
  double goal_reach = 0.05;                  // m: states this near the other end's roots join them
  int meet_tries = 4;                        // steered joins each new state tries, best first
  int max_states = 200000;                   // both fronts together: a cap on memory
};

// How the planner searches with a motion constraint, from its parameters (docs/formats.md).
struct CarryingSearch {
  bool lattice = true;    // false: RRT-Connect with steered growth, as without the lattice
  bool fallback = false;  // a spent lattice hands the rest of the time to RRT-Connect
  LatticeParameters lattice_parameters;
  PlaneMoveParameters moves;
};
CarryingSearch readCarryingSearch(PluginParams& params);

// One end of the search: states grown from the roots of a tree, in one direction.
class LatticeFront {
 public:
  LatticeFront(const PlaneMoves& moves, const MotionValidator& validator, Motion motion,
               const LatticeParameters& parameters);

  // The tree's nodes so far are the roots; the heuristic aims at `aims` (the other end).
  void reset(Tree& tree, const std::vector<PlanarPose>& aims);
  bool spent() const { return open_.empty(); }
  size_t openCount() const { return open_.size(); }
  int expansions() const { return expansions_; }
  // Expands the cheapest open state; the states it added are appended to `added`.
  void expandNext(std::vector<int>& added);
  const PlanarPose& pose(int node) const { return states_[static_cast<size_t>(node)].pose; }
  double cost(int node) const { return states_[static_cast<size_t>(node)].cost; }
  // This front's states whose cell is next to (or is) the cell of `pose`.
  void near(const PlanarPose& pose, std::vector<int>& out) const;
  int roots() const { return roots_; }

 private:
  struct State {
    PlanarPose pose;
    double cost = 0.0;  // metres the tool travelled from a root
    bool expanded = false;
    int branch = 0;  // the arm's elbow side: a pose held on the other side is another state
  };
  struct Cell {
    std::int64_t x, y, heading;
    int branch;
  };

  // 1 with the elbow bent one way (or straight), 0 the other: the two IK branches of a 3R arm
  // reach different states from the same pose (the wrist's limits differ), so each keeps its own.
  static int branchOf(const JointVector& q) { return q.size() > 1 && q[1] < 0.0 ? 0 : 1; }
  Cell cellOf(const PlanarPose& pose, int branch) const;
  std::uint64_t keyOf(const Cell& cell) const;
  double heuristic(const PlanarPose& pose) const;
  void push(int node);

  const PlaneMoves& moves_;
  const MotionValidator& validator_;
  Motion motion_;
  LatticeParameters parameters_;
  std::int64_t heading_cells_;
  // Per search.
  Tree* tree_ = nullptr;
  int roots_ = 0;
  int expansions_ = 0;
  std::vector<PlanarPose> aims_;
  std::vector<State> states_;                     // indexed like the tree's nodes
  std::unordered_map<std::uint64_t, int> cells_;  // the cheapest state in each cell
  std::vector<std::pair<double, int>> open_;      // a binary heap on f
  Path waypoints_;
};

enum class LatticeOutcome { reached, exhausted, state_limit, time_limit, cancelled };

struct LatticeResult {
  LatticeOutcome outcome = LatticeOutcome::exhausted;
  int in_start = -1;  // reached: the start tree's node that is ...
  int in_goal = -1;   // ... this goal tree node
  int expansions = 0;
  int start_states = 0, goal_states = 0;  // of each front
  bool goal_side_spent = false;           // exhausted: the goals' front ran out (else the start's)
};

// Why the search ended without a path, in words, for the planner's message.
std::string describeFailure(const LatticeResult& result, int goals,
                            const LatticeParameters& parameters);

class PlaneLattice {
 public:
  using Clock = std::chrono::steady_clock;

  PlaneLattice(const PlaneMoves& moves, const MotionValidator& validator,
               const MotionConstraint& constraint, const LatticeParameters& parameters);

  // Grows `start_tree` from its root and `goal_tree` from its roots (the goals) until the two
  // join, one front is spent, or the deadline passes. Every edge holds its executed waypoints.
  LatticeResult search(Tree& start_tree, Tree& goal_tree, Clock::time_point deadline,
                       const std::atomic<bool>* cancel);

 private:
  // Tries to join the new state `node` of one front to the other's states near it.
  bool meet(int node, bool forward, LatticeResult& result);
  bool join(int in_start, int in_goal, LatticeResult& result);

  const PlaneMoves& moves_;
  const MotionValidator& validator_;
  const MotionConstraint& constraint_;
  LatticeParameters parameters_;
  LatticeFront forward_, backward_;
  Tree* start_tree_ = nullptr;
  Tree* goal_tree_ = nullptr;
  std::vector<int> added_, near_;
  std::vector<std::pair<double, int>> ranked_;
  JointVector a_, b_;
  Path waypoints_;
};

}  // namespace manip::rrt
