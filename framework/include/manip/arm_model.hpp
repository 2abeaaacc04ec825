// Role `arm_model`: the arm's joints, limits, kinematics and collision geometry, read from a
// robot description. Links are numbered from the base (0) outwards along the chain.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "manip/planar_chain.hpp"
#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

struct JointInfo {
  std::string name;
  double lower = 0.0;                               // rad
  double upper = 0.0;                               // rad
  double max_velocity = 0.0;                        // rad/s, 0 when the description gives none
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the frame of the link it moves
};

struct CollisionBody {
  Shape shape;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
};

struct LinkInfo {
  std::string name;
  std::vector<CollisionBody> bodies;
};

class MANIP_API ArmModel : public Plugin {
 public:
  static constexpr const char* kRole = "arm_model";

  virtual const std::vector<JointInfo>& joints() const = 0;
  // Links that carry a frame along the chain, base first; the last is the one the tool is on.
  virtual const std::vector<LinkInfo>& links() const = 0;
  // Pairs (a < b) of links whose bodies must be checked against each other.
  virtual const std::vector<std::pair<int, int>>& selfCollisionPairs() const = 0;

  // Frame of every link in the base frame; `frames` is resized to links().size().
  virtual void linkFrames(const JointVector& q, std::vector<Eigen::Isometry3d>& frames) const = 0;
  // The tool frame (the point a pushed object sits at) in the base frame.
  virtual Eigen::Isometry3d toolFrame(const JointVector& q) const = 0;
  // The tool frame projected onto the table plane (through the closed form, if the arm has one).
  PlanarPose toolPose(const JointVector& q) const {
    const PlanarChain* planar = planarChain();
    return planar ? planar->toolPose(q) : planarPose(toolFrame(q));
  }
  // The tool frame relative to the frame of the last link.
  virtual const Eigen::Isometry3d& toolOffset() const = 0;

  // Closed-form planar kinematics, when every joint turns about the base z axis; null else.
  virtual const PlanarChain* planarChain() const { return nullptr; }

  int dof() const { return static_cast<int>(joints().size()); }
};

// The radius about the base of a sphere that holds every collision body and the tool frame of
// `arm` in every configuration. For revolute joints the distance between successive link
// frames does not change with the joints, so the sum of those distances, plus each link's
// farthest body, bounds it. Objects beyond it (and beyond a carried piece) cannot be touched.
MANIP_API double armReach(const ArmModel& arm);

}  // namespace manip
