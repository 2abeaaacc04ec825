// Straight lines of the tool, for the approach to a hold and the retreat from a delivery.
#pragma once

#include "manip/arm_model.hpp"
#include "manip/ik_solver.hpp"
#include "manip/motion_validator.hpp"

namespace manip::grasper_detail {

// The joint path that moves the tool in a straight line from `from` (joint configuration)
// to the position `to` keeping its heading, one IK point every `spacing` metres, each the
// solution nearest the one before (so it stays on one branch). Empty if IK fails or jumps, or
// any motion along it is invalid.
inline Path straightToolLine(const ArmModel& arm, const IkSolver& ik,
                             const MotionValidator& validator, const JointVector& from,
                             const Eigen::Vector2d& to, double spacing) {
  const PlanarPose start = arm.toolPose(from);
  const Eigen::Vector2d a(start.x, start.y);
  const int steps = std::max(1, static_cast<int>(std::ceil((to - a).norm() / spacing)));
  Path line{from};
  IkSolutions solutions;
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Vector2d p = a + (to - a) * (static_cast<double>(k) / steps);
    ik.solve({p.x(), p.y(), start.heading}, solutions);
    int best = -1;
    double best_jump = 0.3;  // rad: more than this between neighbours is a branch change
    for (int s = 0; s < solutions.count; ++s) {
      const double jump = (solutions.q[s] - line.back()).cwiseAbs().maxCoeff();
      if (jump < best_jump) {
        best_jump = jump;
        best = s;
      }
    }
    if (best < 0 || !validator.motionValid(line.back(), solutions.q[best])) return {};
    line.push_back(solutions.q[best]);
  }
  return line;
}

}  // namespace manip::grasper_detail
