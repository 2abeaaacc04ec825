// Role `planner`: a path from a start to any of a set of goals, valid in a collision world and,
// when given, obeying a motion constraint on every step.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

class CollisionWorld;
class MotionConstraint;

struct PlanningParameters {
  double step_size = 0.1;          // rad, longest edge added to a tree (max-norm)
  double check_resolution = 0.01;  // rad, spacing of collision checks along an edge
  int max_iterations = 1000000;    // a cap; the time limit is the usual budget
  double time_limit = 5.0;         // s
  unsigned seed = 1;
  bool smooth = true;
};

struct PlanningProblem {
  JointVector start;
  std::vector<JointVector> goals;
  const CollisionWorld* world = nullptr;
  const MotionConstraint* constraint = nullptr;  // null: unconstrained
  PlanningParameters parameters;
  const std::atomic<bool>* cancel = nullptr;  // set to true from another thread to stop
};

enum class PlanStatus {
  solved,
  start_invalid,
  goals_invalid,
  iteration_limit,
  time_limit,
  cancelled
};
const char* toString(PlanStatus status);

struct PlanningStatistics {
  int iterations = 0;
  int start_tree_size = 0;
  int goal_tree_size = 0;
  long collision_checks = 0;
  int restarts = 0;             // times the search started again from its roots
  double planning_time = 0.0;   // s
  double smoothing_time = 0.0;  // s
};

struct PlanningResult {
  PlanStatus status = PlanStatus::cancelled;
  Path path;  // start first, a goal last; every straight segment valid at check_resolution
  PlanningStatistics statistics;
  std::string message;

  bool solved() const { return status == PlanStatus::solved; }
};

class MANIP_API Planner : public Plugin {
 public:
  static constexpr const char* kRole = "planner";

  virtual PlanningResult plan(const PlanningProblem& problem) = 0;
};

}  // namespace manip
