#include "manip/planar_chain.hpp"

#include "manip/arm_model.hpp"

namespace manip {

std::optional<PlanarChain> planarChainOf(const ArmModel& arm) {
  if (const PlanarChain* offered = arm.planarChain()) return *offered;
  // The planar model holds for an upright frame; a tilt of 1e-9 rad moves a point 0.5 m out by
  // half a nanometre.
  auto upright = [](const Eigen::Matrix3d& r) { return std::abs(r(2, 2) - 1.0) < 1e-9; };
  auto inPlane = [](const Eigen::Isometry3d& t) {
    const PlanarPose pose = planarPose(t);
    return PlanarChain::Joint{pose.x, pose.y, pose.heading, 1.0};
  };
  std::vector<Eigen::Isometry3d> frames;
  arm.linkFrames(JointVector::Zero(arm.dof()), frames);
  if (!frames[0].isApprox(Eigen::Isometry3d::Identity(), 1e-12)) return std::nullopt;
  std::vector<PlanarChain::Joint> joints;
  for (int j = 0; j < arm.dof(); ++j) {
    const Eigen::Vector3d& axis = arm.joints()[static_cast<size_t>(j)].axis;
    if (!upright(frames[j + 1].linear()) || std::abs(std::abs(axis.z()) - 1.0) > 1e-9)
      return std::nullopt;
    PlanarChain::Joint joint = inPlane(frames[j].inverse() * frames[j + 1]);
    joint.sign = axis.z() > 0 ? 1.0 : -1.0;
    joints.push_back(joint);
  }
  if (!upright(arm.toolOffset().linear())) return std::nullopt;
  return PlanarChain(std::move(joints), inPlane(arm.toolOffset()));
}

}  // namespace manip
