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

// An object at a planar pose, its lowest point `elevation` above the table (z = 0).
inline btTransform restingPose(const Shape& shape, const PlanarPose& pose, double elevation = 0.0) {
  return toBullet(manip::restingPose(shape, pose, elevation));
}

// The Bullet shape, grown by `padding` on every side, its rounding margin at most `margin`
// (a sphere's margin is its radius; a hull's margin is added outside it).
inline std::unique_ptr<btConvexShape> makeConvexShape(const Shape& shape, double padding,
                                                      double margin) {
  std::unique_ptr<btConvexInternalShape> convex;
  switch (shape.kind) {
    case Shape::Kind::box:
      convex = std::make_unique<btBoxShape>(btVector3(shape.box_size.x() / 2 + padding,
                                                      shape.box_size.y() / 2 + padding,
                                                      shape.box_size.z() / 2 + padding));
      break;
    case Shape::Kind::cylinder:
      convex = std::make_unique<btCylinderShapeZ>(
          btVector3(shape.radius + padding, shape.radius + padding, shape.height / 2 + padding));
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
