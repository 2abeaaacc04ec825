// Closed-form kinematics of a planar arm: every joint turns about an axis parallel to the base
// z axis, so the tool pose in the table plane is a sum of rotated offsets, a handful of sines
// and cosines instead of a chain of 3D transforms (Hand/Eye tool pose: 61 ns against 153 ns
// through the general chain, `manip_benchmarks --benchmark_filter=ToolFrame|PlanarToolPose`). An
// arm model offers it when its description is planar (ArmModel::planarChain()); planners' hot loops
// use it where they can.
#pragma once

#include <cmath>
#include <vector>

#include "manip/types.hpp"

namespace manip {

struct PlanarChain {
  // Joint j's frame in the frame before it (the base for j = 0), at q = 0: an offset in the
  // plane and a turn about z; the joint then turns by `sign` * q[j].
  struct Joint {
    double x = 0.0, y = 0.0, angle = 0.0, sign = 1.0;
  };
  std::vector<Joint> joints;
  Joint tool;  // the tool frame in the last joint's frame (sign unused)

  PlanarPose toolPose(const JointVector& q) const {
    double x = 0.0, y = 0.0, heading = 0.0, c = 1.0, s = 0.0;
    for (size_t j = 0; j < joints.size(); ++j) {
      const Joint& joint = joints[j];
      x += c * joint.x - s * joint.y;
      y += s * joint.x + c * joint.y;
      heading += joint.angle + joint.sign * q[static_cast<int>(j)];
      c = std::cos(heading);
      s = std::sin(heading);
    }
    x += c * tool.x - s * tool.y;
    y += s * tool.x + c * tool.y;
    return {x, y, wrapAngle(heading + tool.angle)};
  }
};

}  // namespace manip
