// Shared by the plugins built on Bullet (bullet_collision, sim): framework shapes and poses as
// Bullet ones. Header only; both plugins use Bullet's double-precision build.
#pragma once

#include <btBulletCollisionCommon.h>
#include <memory>

#include "manip/types.hpp"

namespace manip::bullet_common {

inline btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return btTransform(
      btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

// The lowest point of a shape in its own frame.
inline double lowestPoint(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::box:
      return -shape.box_size.z() / 2;
    case Shape::Kind::cylinder:
      return -shape.height / 2;
    case Shape::Kind::sphere:
      return -shape.radius;
    case Shape::Kind::mesh:
      break;
  }
  double lowest = 0.0;
  for (const auto& point : shape.hull_points) lowest = std::min(lowest, point.z());
  return lowest;
}

// An object resting on the table (its lowest point at z = 0) at a planar pose.
inline btTransform restingPose(const Shape& shape, const PlanarPose& pose) {
  Eigen::Isometry3d placed = Eigen::Isometry3d::Identity();
  placed.translation() = Eigen::Vector3d(pose.x, pose.y, -lowestPoint(shape));
  placed.rotate(Eigen::AngleAxisd(pose.heading, Eigen::Vector3d::UnitZ()));
  return toBullet(placed);
}

// The Bullet shape, grown by `padding` in the plane, its rounding margin at most `margin`
// (a sphere's margin is its radius; a hull's margin is added outside it).
inline std::unique_ptr<btConvexShape> makeConvexShape(const Shape& shape, double padding,
                                                      double margin) {
  std::unique_ptr<btConvexInternalShape> convex;
  switch (shape.kind) {
    case Shape::Kind::box:
      convex = std::make_unique<btBoxShape>(btVector3(shape.box_size.x() / 2 + padding,
                                                      shape.box_size.y() / 2 + padding,
                                                      shape.box_size.z() / 2));
      break;
    case Shape::Kind::cylinder:
      convex = std::make_unique<btCylinderShapeZ>(
          btVector3(shape.radius + padding, shape.radius + padding, shape.height / 2));
      break;
    case Shape::Kind::sphere:
      return std::make_unique<btSphereShape>(shape.radius + padding);
    case Shape::Kind::mesh: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& point : shape.hull_points)
        hull->addPoint(btVector3(point.x(), point.y(), point.z()), false);
      hull->recalcLocalAabb();
      hull->optimizeConvexHull();
      hull->setMargin(margin + padding);
      return hull;
    }
  }
  convex->setMargin(std::min(convex->getMargin(), margin));
  return convex;
}

}  // namespace manip::bullet_common
