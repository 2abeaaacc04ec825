// The arm model's kinematics as a KDL chain, and conversions between Eigen and KDL frames.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include "manip/arm_model.hpp"

namespace manip::kdl_ik {

KDL::Frame toKdl(const Eigen::Isometry3d& frame);

// The chain of `arm` read off its link frames at q = 0, so that any arm_model plugin works, not
// only URDF ones. ArmModel's convention is frames[j+1] = frames[j] * origin_j * R(q_j, axis_j):
// a fixed segment carries origin_0, then segment j turns about axis_j and ends at origin_{j+1}
// (the last one at the tool offset), which KDL composes the same way, joint.pose(q) * f_tip.
KDL::Chain chainOf(const ArmModel& arm);

// The largest distance the tool frame can be from the base origin: each joint turns the rest of
// the chain about an axis through its link's origin, so the distance between successive link
// origins never changes and their sum (plus the tool offset) bounds the reach.
double toolReach(const ArmModel& arm);

}  // namespace manip::kdl_ik
