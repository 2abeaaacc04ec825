// Framework shapes as FCL geometry, and the cheap axis-aligned bounds a query rejects pairs with.
#pragma once

#include <fcl/geometry/collision_geometry.h>
#include <memory>
#include <string>

#include "manip/types.hpp"

namespace manip::fcl_plugin {

// One body's geometry, immutable once made, so that copies of a world can share it. Besides
// FCL's own object it keeps what bounds the shape in its frame: FCL's CollisionObject bounds a
// turned shape by a cube around its bounding sphere, loose enough for long thin links to pass
// many pairs on to the narrow phase that tight bounds reject.
struct Geometry {
  std::shared_ptr<const fcl::CollisionGeometryd> fcl;
  Shape::Kind kind = Shape::Kind::box;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // box and mesh: of the local bounding box
  Eigen::Vector3d half = Eigen::Vector3d::Zero();    // box and mesh: its half extents
  double radius = 0.0;                               // cylinder and sphere
  double half_height = 0.0;                          // cylinder
};

// The geometry of `shape` grown by `padding` on every side. `what` names the body in
// messages ("object 'cup'", "link 'hand'"). Throws Error for a mesh without usable triangles.
std::shared_ptr<const Geometry> makeGeometry(const Shape& shape, double padding,
                                             const std::string& what);

// An axis-aligned box in the world frame.
struct Bounds {
  Eigen::Vector3d low = Eigen::Vector3d::Zero();
  Eigen::Vector3d high = Eigen::Vector3d::Zero();
  bool overlaps(const Bounds& other) const {
    return (low.array() <= other.high.array()).all() && (other.low.array() <= high.array()).all();
  }
};
Bounds boundsOf(const Geometry& geometry, const Eigen::Isometry3d& pose);

}  // namespace manip::fcl_plugin
