#include "kdl_chain.hpp"

#include <string>
#include <vector>

namespace manip::kdl_ik {

KDL::Frame toKdl(const Eigen::Isometry3d& frame) {
  const Eigen::Matrix3d r = frame.linear();
  const Eigen::Vector3d p = frame.translation();
  // KDL::Rotation takes its elements row by row.
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

namespace {

// The fixed transform origin_j of each joint: at q = 0 the joint's own turn is the identity.
std::vector<Eigen::Isometry3d> jointOrigins(const ArmModel& arm) {
  std::vector<Eigen::Isometry3d> frames;
  arm.linkFrames(JointVector::Zero(arm.dof()), frames);
  if (static_cast<int>(frames.size()) != arm.dof() + 1)
    throw Error("kdl_ik: the arm model gives " + std::to_string(frames.size()) +
                " link frames for " + std::to_string(arm.dof()) +
                " joints; a serial chain has one more link than joints");
  std::vector<Eigen::Isometry3d> origins;
  for (int j = 0; j < arm.dof(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    origins.push_back(frames[k].inverse(Eigen::Isometry) * frames[k + 1]);
  }
  return origins;
}

}  // namespace

KDL::Chain chainOf(const ArmModel& arm) {
  if (arm.dof() < 1) throw Error("kdl_ik: the arm has no joints");
  const std::vector<Eigen::Isometry3d> origins = jointOrigins(arm);
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("base_to_" + arm.joints()[0].name, KDL::Joint(KDL::Joint::Fixed),
                                toKdl(origins[0])));
  for (int j = 0; j < arm.dof(); ++j) {
    const JointInfo& info = arm.joints()[static_cast<std::size_t>(j)];
    const Eigen::Vector3d axis = info.axis.normalized();
    const bool last = j + 1 == arm.dof();
    const Eigen::Isometry3d& tip =
        last ? arm.toolOffset() : origins[static_cast<std::size_t>(j + 1)];
    chain.addSegment(
        KDL::Segment(info.name,
                     KDL::Joint(info.name, KDL::Vector::Zero(),
                                KDL::Vector(axis.x(), axis.y(), axis.z()), KDL::Joint::RotAxis),
                     toKdl(tip)));
  }
  return chain;
}

double toolReach(const ArmModel& arm) {
  double reach = arm.toolOffset().translation().norm();
  for (const Eigen::Isometry3d& origin : jointOrigins(arm)) reach += origin.translation().norm();
  return reach;
}

}  // namespace manip::kdl_ik
