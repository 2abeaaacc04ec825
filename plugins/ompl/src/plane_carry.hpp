// Carrying through OMPL: with a motion constraint the ompl planner searches over the tool's
// plane pose (x, y, heading), an SE(2) space measured and interpolated along forward Dubins
// paths (manip/dubins.hpp, after L. E. Dubins, American Journal of Mathematics 79, 1957) with
// the fingers a fixed offset off the direction of travel: a Dubins car moves only forwards, on
// straight lines and arcs of a least radius, which is how a push-only bracket can move a piece
// (pushing inside the cone of its fingers, turning on tight arcs). Each motion keeps one of
// `push_offsets`; a node may change it (the direction of travel turns, the fingers do not).
// Without the offsets the push back into a walled square is often impossible: the wrist would
// leave its limits where the same push 25 deg off stays inside them.
//
// Each pose maps to one joint configuration on the IK branch the piece was taken on (a carried
// piece cannot change it). A motion between two poses is the shortest of their offset pushes that
// holds, followed by IK in small steps, each step the solution nearest the one before; every
// straight joint piece between them is judged by the motion constraint and checked for limits and
// collisions, so the constraint stays the judge. OMPL's RRT grows one tree from the start, biased
// towards the goals: its bidirectional planners grow the goal tree by interpolating away from the
// tree and then check the motion back, which in a forward-only space is a different, looping path.
//
// Joint-space planning with the constraint's steered motions (the plugin's way without this)
// stays available as `carrying: joint_space`; on the board's narrow gaps it rarely finds the
// carry in the time a move has.
#pragma once

#include <memory>
#include <vector>

#include "manip/arm_model.hpp"
#include "manip/carrying.hpp"
#include "manip/ik_solver.hpp"
#include "manip/motion_validator.hpp"
#include "manip/planner.hpp"
#include "manip/plugin_params.hpp"

namespace manip::ompl_planner {

// The search's own settings; the moves (push offsets, the tightest arc, what is a change of
// branch) are the motion constraint's CarryingModel.
struct PlaneCarryParameters {
  double waypoint_spacing = 0.002;  // m of travel between IK points on a Dubins path
  double range = 0.05;              // m, the longest motion RRT adds at once
  double goal_bias = 0.2;           // of RRT's samples, a goal pose
  double margin = 0.15;             // m, the sampled area around the start and goal positions

  // From the plugin's `carrying_*` parameters (docs/formats.md); errors at the key.
  static PlaneCarryParameters read(PluginParams& params);
};

class PlaneCarry {
 public:
  PlaneCarry(const ArmModel& arm, const IkSolver& ik, PlaneCarryParameters parameters);
  ~PlaneCarry();

  // A carrying path from problem.start to one of problem.goals (those on the start's branch),
  // every straight joint piece admissible and valid in `validator`'s world, along the moves of
  // problem.constraint's CarryingModel (which it must have).
  PlanningResult plan(const PlanningProblem& problem, const MotionValidator& validator);

 private:
  class Query;

  const ArmModel& arm_;
  const IkSolver& ik_;
  PlaneCarryParameters parameters_;
  CarryingModel model_;  // the constraint's, for the query being planned
};

}  // namespace manip::ompl_planner
