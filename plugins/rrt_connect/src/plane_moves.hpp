// The moves a pushing hand has in the table plane, as joint motions: a push of the tool along
// a direction at most a few tens of degrees off its heading, and a turn along a tight arc. The
// lattice search (plane_lattice.hpp) strings them together; this maps each one to joint
// waypoints by IK, every waypoint the solution nearest the one before (so the arm stays on
// its branch), and asks the motion constraint whether each straight joint piece between them
// is admissible, halving a piece until it is. The moves are proposals: the constraint is the
// judge, so a move that asks for more than the hand allows is refused, never let through.
#pragma once

#include <vector>

#include "manip/arm_model.hpp"
#include "manip/carrying.hpp"
#include "manip/ik_solver.hpp"
#include "manip/motion_constraint.hpp"
#include "manip/types.hpp"

namespace manip::rrt {

// The tool travels `length` metres with its direction of motion `offset` radians off its
// heading, the heading turning at `curvature` radians per metre (0: a straight push). A pivot
// (`pivot` != 0) is the constraint's turn in place by that many radians, with its short pushes
// before and after (MotionConstraint::pivot). `cost` is what the search counts for the move:
// its length, and for a pivot the length of an arc turning as far (turning is not free).
struct PlaneMove {
  double length = 0.0;
  double offset = 0.0;
  double curvature = 0.0;
  double pivot = 0.0;
  double cost = 0.0;
};

// The search's resolution; the moves themselves (push offsets, the turning radius, what is a
// change of branch) are the motion constraint's (CarryingModel).
struct PlaneMoveParameters {
  double push_length = 0.010;                  // m, of one push
  double turn_angle = 0.2617993877991494;      // rad (15 deg), heading change of one arc
  double waypoint_spacing = 0.005;             // m of travel between IK points
  double waypoint_turn = 0.08726646259971647;  // rad (5 deg) of turning between IK points
};

class PlaneMoves {
 public:
  PlaneMoves(const ArmModel& arm, const IkSolver& ik, const MotionConstraint& constraint,
             const CarryingModel& model, const PlaneMoveParameters& parameters);

  const std::vector<PlaneMove>& moves() const { return moves_; }
  // How many of the arcs from a state must leave the reach or the limits before the search
  // turns in place there (plane_lattice.cpp): one for an arm with a tight wrist, all of them
  // otherwise.
  int arcsRefusedBeforePivots() const { return arcs_refused_before_pivots_; }
  PlanarPose toolPose(const JointVector& q) const;
  // Where `move` made from `from` ends (backward: where it starts, to end at `from`), in
  // closed form (no IK).
  PlanarPose end(const PlanarPose& from, const PlaneMove& move, Motion motion) const;
  // The pose `distance` along a push or arc `move` from `from`, in closed form.
  static PlanarPose along(const PlanarPose& from, const PlaneMove& move, double distance);

  // Appends the joint waypoints of `move` from configuration `q` (tool at `from`) to
  // `waypoints`, the last one where the move ends. Forward: the move is made from `from`, each
  // straight piece admissible when run from the waypoint before to the next. Backward: the move
  // is traced back from `from` (the tool ends where it would have started the move to get to
  // `from`), and each piece is admissible when run the other way, from the waypoint after to
  // the one before: the robot will run it towards `from`. False (with `waypoints` as it was)
  // when IK leaves the reach, the limits or the branch, or a piece cannot be made admissible.
  bool follow(const JointVector& q, const PlanarPose& from, const PlaneMove& move, Motion motion,
              Path& waypoints) const;

 private:
  const ArmModel& arm_;
  const IkSolver& ik_;
  const MotionConstraint& constraint_;
  const PlanarChain* planar_;
  CarryingModel model_;
  PlaneMoveParameters parameters_;
  std::vector<PlaneMove> moves_;
  int arcs_refused_before_pivots_ = 0;
};

}  // namespace manip::rrt
