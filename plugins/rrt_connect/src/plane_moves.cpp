#include "plane_moves.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "manip/planar_chain.hpp"

namespace manip::rrt {
namespace {

// Halvings of one piece before a move is given up: near a stretched or folded arm a few IK
// points are not dense enough for the joint interpolation between them to stay admissible.
constexpr int kMaxHalvings = 6;
constexpr double kTightWrist = 135.0 * std::numbers::pi / 180.0;  // rad, half the range

}  // namespace

PlaneMoves::PlaneMoves(const ArmModel& arm, const IkSolver& ik, const MotionConstraint& constraint,
                       const CarryingModel& model, const PlaneMoveParameters& parameters)
    : arm_(arm),
      ik_(ik),
      constraint_(constraint),
      planar_(arm.planarChain()),
      model_(model),
      parameters_(parameters) {
  for (const double offset : model_.push_offsets)
    moves_.push_back({parameters_.push_length, offset, 0.0, 0.0, parameters_.push_length});
  const double arc = model_.turn_radius * parameters_.turn_angle;
  moves_.push_back({arc, 0.0, 1.0 / model_.turn_radius, 0.0, arc});
  moves_.push_back({arc, 0.0, -1.0 / model_.turn_radius, 0.0, arc});
  // A wrist narrower than +-kTightWrist leaves little room for arcs: turning in place wherever
  // one arc fails is what solves such arms (the family's arm 4, +-110 deg: 0 -> 5 of 24 scenes),
  // while on a wide wrist it only makes failing searches slower (the Hand/Eye's +-150 deg: a
  // laid-out game 95 s against 11 s). With a wide wrist, only where both arcs fail.
  const std::vector<JointInfo>& joints = arm.joints();
  const bool tight_wrist =
      !joints.empty() && joints.back().upper - joints.back().lower < 2.0 * kTightWrist;
  arcs_refused_before_pivots_ =
      tight_wrist ? 1 : static_cast<int>(moves_.size() - model_.push_offsets.size());
  // Turns in place by whole arcs' turns: the widest the hand allows, and half of it.
  const int widest = static_cast<int>(std::floor(model_.max_pivot / parameters_.turn_angle));
  for (const int arcs : {widest, widest / 2}) {
    if (arcs < 1) continue;
    const double turn = arcs * parameters_.turn_angle;
    const double leads = model_.pivot_lead_in + model_.pivot_lead_out;
    for (const double sign : {1.0, -1.0})
      moves_.push_back({leads, 0.0, 0.0, sign * turn, leads + turn * model_.turn_radius});
  }
}

PlanarPose PlaneMoves::end(const PlanarPose& from, const PlaneMove& move, Motion motion) const {
  const bool forward = motion == Motion::forward;
  if (move.pivot == 0.0) return along(from, move, forward ? move.length : -move.length);
  // Forward: lead-in along the heading, the turn, lead-out along the new heading. Backward: the
  // same traced back from its end.
  const double sense = forward ? 1.0 : -1.0;
  const double first = forward ? model_.pivot_lead_in : model_.pivot_lead_out;
  const double second = forward ? model_.pivot_lead_out : model_.pivot_lead_in;
  const double turned = wrapAngle(from.heading + sense * move.pivot);
  return {from.x + sense * (first * std::cos(from.heading) + second * std::cos(turned)),
          from.y + sense * (first * std::sin(from.heading) + second * std::sin(turned)), turned};
}

PlanarPose PlaneMoves::toolPose(const JointVector& q) const {
  return planar_ ? planar_->toolPose(q) : arm_.toolPose(q);
}

PlanarPose PlaneMoves::along(const PlanarPose& from, const PlaneMove& move, double distance) {
  const double direction = from.heading + move.offset;  // of the motion, at the start
  const double k = move.curvature;
  if (std::abs(k) < 1e-12)
    return {from.x + distance * std::cos(direction), from.y + distance * std::sin(direction),
            from.heading};
  const double turned = k * distance;
  return {from.x + (std::sin(direction + turned) - std::sin(direction)) / k,
          from.y + (std::cos(direction) - std::cos(direction + turned)) / k,
          wrapAngle(from.heading + turned)};
}

bool PlaneMoves::follow(const JointVector& q, const PlanarPose& from, const PlaneMove& move,
                        Motion motion, Path& waypoints) const {
  if (move.pivot != 0.0) return constraint_.pivot(q, move.pivot, motion, waypoints);
  const size_t first = waypoints.size();
  const double turning = std::abs(move.curvature) * move.length;
  const int pieces =
      std::max({1, static_cast<int>(std::ceil(move.length / parameters_.waypoint_spacing)),
                static_cast<int>(std::ceil(turning / parameters_.waypoint_turn))});
  // Backward: the move traced back from `from`, so the tool ends where it would have started.
  const double sense = motion == Motion::forward ? 1.0 : -1.0;
  const auto pose_at = [&](double distance) { return along(from, move, sense * distance); };
  JointVector previous = q;
  for (int k = 1; k <= pieces; ++k) {
    if (!followCurve(ik_, constraint_, pose_at, move.length * (k - 1) / pieces,
                     move.length * k / pieces, motion, model_.max_joint_jump, kMaxHalvings,
                     previous, waypoints)) {
      waypoints.resize(first);
      return false;
    }
  }
  return true;
}

}  // namespace manip::rrt
