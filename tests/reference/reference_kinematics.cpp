#include "reference_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace manip::reference {
namespace {

constexpr double kWalkStep = 0.2 * M_PI / 180.0;  // rad, the data sheet's walk
constexpr double kChord = 0.001;                  // m, centre travel that gets judged
constexpr double kTurnRadius = 0.00025;           // m, "in place" for a turn
constexpr double kHeadingNoise = 1e-9;            // rad, below this the heading did not change

// a - b wrapped into [-pi, pi].
double angleBetween(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

double angleOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

struct Measured {
  Eigen::Vector2d centre;
  double turn = 0.0;  // how far the tool turned for the probe, signed
};

// The point joint `j` turns the tool about: the tool moves from p0 to p1 by a rotation about
// it, p1 - c = R (p0 - c), so (I - R) c = p1 - R p0.
Measured rotationCentre(const ArmModel& arm, int j) {
  constexpr double kProbe = 0.5;  // rad, inside every limit the arms have
  JointVector q = JointVector::Zero(arm.dof());
  const PlanarPose a = toolOf(arm, q);
  q[j] = kProbe;
  const PlanarPose b = toolOf(arm, q);
  const double turn = angleBetween(b.heading, a.heading);
  const Eigen::Rotation2Dd rotation(turn);
  const Eigen::Vector2d p0(a.x, a.y), p1(b.x, b.y);
  const Eigen::Matrix2d lhs = Eigen::Matrix2d::Identity() - rotation.toRotationMatrix();
  return {lhs.inverse() * (p1 - rotation * p0), turn};
}

}  // namespace

PlanarPose toolOf(const ArmModel& arm, const JointVector& q) {
  return planarPose(arm.toolFrame(q));
}

Planar3Ik::Planar3Ik(const ArmModel& arm) : arm_(arm) {
  if (arm.dof() != 3)
    throw Error("reference IK: the arm has " + std::to_string(arm.dof()) + " joints, not 3");
  Eigen::Vector2d centres[3];
  for (int j = 0; j < 3; ++j) {
    const Measured m = rotationCentre(arm, j);
    centres[j] = m.centre;
    senses_[j] = m.turn > 0 ? 1.0 : -1.0;
  }
  const PlanarPose zero = toolOf(arm, JointVector::Zero(3));
  const Eigen::Vector2d tool(zero.x, zero.y);
  shoulder_ = centres[0];
  const Eigen::Vector2d links[3] = {centres[1] - centres[0], centres[2] - centres[1],
                                    tool - centres[2]};
  for (int i = 0; i < 3; ++i) {
    lengths_[i] = links[i].norm();
    zero_angles_[i] = angleOf(links[i]);
  }
  zero_angles_[3] = zero.heading;
  // The model must reproduce the arm: checked at a few configurations inside the limits.
  for (const double f : {0.3, -0.6, 0.9}) {
    JointVector q(3);
    for (int j = 0; j < 3; ++j) {
      const JointInfo& joint = arm.joints()[j];
      q[j] = joint.lower + (joint.upper - joint.lower) * (0.5 + 0.4 * f * (j % 2 ? -1 : 1));
    }
    const PlanarPose want = toolOf(arm, q);
    const auto got = solve(want, branchOf(q));
    if (!got || (*got - q).cwiseAbs().maxCoeff() > 1e-6)
      throw Error("reference IK: the arm is not a planar 3R chain it can model");
  }
}

std::optional<JointVector> Planar3Ik::solve(const PlanarPose& tool, int branch) const {
  const double l1 = lengths_[0], l2 = lengths_[1], l3 = lengths_[2];
  // The tool hangs off the wrist at a fixed angle to the heading.
  const double wrist_to_tool = tool.heading - zero_angles_[3] + zero_angles_[2];
  const Eigen::Vector2d wrist = Eigen::Vector2d(tool.x, tool.y) - l3 * unit(wrist_to_tool);
  const Eigen::Vector2d d = wrist - shoulder_;
  const double cos_bend = (d.squaredNorm() - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (!(std::abs(cos_bend) <= 1.0)) return std::nullopt;
  const double bend = (branch >= 0 ? 1.0 : -1.0) * std::acos(cos_bend);  // link 2 vs link 1
  const double upper = angleOf(d) - std::atan2(l2 * std::sin(bend), l1 + l2 * std::cos(bend));
  const double fore = upper + bend;  // world angle of link 2
  JointVector q(3);
  q[0] = senses_[0] * wrapAngle(upper - zero_angles_[0]);
  q[1] = senses_[1] * wrapAngle(bend - (zero_angles_[1] - zero_angles_[0]));
  q[2] = senses_[2] * wrapAngle(tool.heading - zero_angles_[3] - (fore - zero_angles_[1]));
  for (int j = 0; j < 3; ++j)
    if (q[j] < arm_.joints()[j].lower || q[j] > arm_.joints()[j].upper) return std::nullopt;
  return q;
}

int Planar3Ik::branchOf(const JointVector& q) const {
  const double bend = wrapAngle(senses_[1] * q[1] + zero_angles_[1] - zero_angles_[0]);
  return bend >= 0 ? 1 : -1;
}

bool CarryJudge::segment(const JointVector& a, const JointVector& b) {
  const int steps =
      std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / kWalkStep)));
  bool ok = true;
  for (int k = 1; k <= steps; ++k) {
    const JointVector q = k == steps ? b : JointVector(a + (b - a) * (double(k) / steps));
    const PlanarPose here = toolOf(*arm_, q);
    const double travelled = std::hypot(here.x - anchor_.x, here.y - anchor_.y);
    const double turned = angleBetween(here.heading, anchor_.heading);
    if (travelled >= kChord) {
      const double halfway = anchor_.heading + turned / 2.0;
      const double direction = std::atan2(here.y - anchor_.y, here.x - anchor_.x);
      if (std::abs(angleBetween(direction, halfway)) > max_deviation_) ok = false;
      anchor_ = here;
    } else if (travelled < kTurnRadius && std::abs(turned) > kHeadingNoise) {
      anchor_.heading = here.heading;  // a turn in place; the centre stays where it began
    }
  }
  return ok;
}

bool keepsCarryRule(const ArmModel& arm, const Path& path, double max_deviation) {
  if (path.empty()) return true;
  CarryJudge judge(arm, max_deviation, toolOf(arm, path.front()));
  bool ok = true;
  for (size_t i = 0; i + 1 < path.size(); ++i) ok = judge.segment(path[i], path[i + 1]) && ok;
  return ok;
}

}  // namespace manip::reference
