// The reference planner's own kinematics and carrying check, written from the Hand/Eye data
// sheet and the ArmModel interface alone: a closed-form IK for any planar 3R arm whose geometry
// is measured from forward kinematics, and a judge of the push rule that a carried path is
// built against, one segment at a time.
#pragma once

#include <cmath>
#include <optional>

#include "manip/arm_model.hpp"
#include "manip/types.hpp"

namespace manip::reference {

// The unit vector at `angle` from the x axis.
inline Eigen::Vector2d unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

// Closed-form inverse kinematics of a planar arm with three revolute joints about z. The link
// lengths, the angles of the links at q = 0 and the joints' senses are measured from
// ArmModel::toolFrame, so nothing about the arm is assumed beyond its being planar 3R.
class Planar3Ik {
 public:
  // Throws Error when the arm is not a planar 3R arm this model reproduces.
  explicit Planar3Ik(const ArmModel& arm);

  // The configuration on `branch` (+1 or -1, the sign of the elbow's bend) that puts the tool
  // at `tool`, within the joint limits; nullopt when there is none.
  std::optional<JointVector> solve(const PlanarPose& tool, int branch) const;
  // The branch `q` lies on (+1 or -1; +1 when the links are exactly in line).
  int branchOf(const JointVector& q) const;
  // Upper arm, forearm and wrist-to-tool lengths, in metres.
  double length(int link) const { return lengths_[link]; }
  double reach() const { return lengths_[0] + lengths_[1] + lengths_[2]; }
  Eigen::Vector2d shoulder() const { return shoulder_; }

 private:
  const ArmModel& arm_;
  Eigen::Vector2d shoulder_;
  double lengths_[3] = {0, 0, 0};
  double zero_angles_[4] = {0, 0, 0, 0};  // link 1, link 2, wrist-to-tool, heading at q = 0
  double senses_[3] = {1, 1, 1};          // +1 when a joint turns its link anticlockwise
};

// The tool frame projected on the table, from the general chain (as the re-checker takes it).
PlanarPose toolOf(const ArmModel& arm, const JointVector& q);

// The data sheet's carrying rule, judged on the continuous motion. Each straight joint segment
// is walked in steps of at most 0.2 deg; once the bracket centre is 1 mm or more from the
// anchor, that chord must lie within `max_deviation` of the heading halfway between anchor and
// here, and the anchor moves here. A turn in place (centre within 0.25 mm of the anchor, the
// heading changing) takes the new heading but keeps the anchor's centre, so that a slow creep
// during turns adds up and is judged.
class CarryJudge {
 public:
  CarryJudge(const ArmModel& arm, double max_deviation, const PlanarPose& start)
      : arm_(&arm), max_deviation_(max_deviation), anchor_(start) {}

  // Walks the segment a -> b; false when a chord breaks the rule. The anchor moves on either way.
  bool segment(const JointVector& a, const JointVector& b);
  const PlanarPose& anchor() const { return anchor_; }

 private:
  const ArmModel* arm_;  // a pointer, so that a judge can be copied and assigned
  double max_deviation_;
  PlanarPose anchor_;
};

// Whether the whole of `path` keeps the carrying rule within `max_deviation`.
bool keepsCarryRule(const ArmModel& arm, const Path& path, double max_deviation);

}  // namespace manip::reference
