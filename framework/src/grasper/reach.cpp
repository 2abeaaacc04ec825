// The broad phase of a request: how far the arm reaches, and the scene without what lies
// beyond, so a table with 100,000 objects far away plans as fast as an empty one.
#include "manip/grasper.hpp"

#include <algorithm>
#include <cmath>

namespace manip {

double boundingRadius(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::box:
      return 0.5 * shape.box_size.norm();
    case Shape::Kind::cylinder:
      return std::hypot(shape.radius, shape.height);  // whichever way its axis points
    case Shape::Kind::sphere:
      return shape.radius;
    case Shape::Kind::mesh: {
      double farthest = 0.0;
      for (const auto& point : shape.hull_points) farthest = std::max(farthest, point.norm());
      return farthest;
    }
  }
  return 0.0;
}

double armReach(const ArmModel& arm) {
  std::vector<Eigen::Isometry3d> frames;
  arm.linkFrames(JointVector::Zero(arm.dof()), frames);
  double chain = frames.empty() ? 0.0 : frames.front().translation().norm(), reach = 0.0;
  const auto& links = arm.links();
  for (std::size_t i = 0; i < frames.size() && i < links.size(); ++i) {
    if (i > 0) chain += (frames[i].translation() - frames[i - 1].translation()).norm();
    double body = 0.0;
    for (const CollisionBody& b : links[i].bodies)
      body = std::max(body, b.origin.translation().norm() + boundingRadius(b.shape));
    reach = std::max(reach, chain + body);
  }
  return std::max(reach, chain + arm.toolOffset().translation().norm());
}

namespace {

// How far an object resting on the table reaches from its origin in the table plane.
double footprintRadius(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::box:
      return 0.5 * shape.box_size.head<2>().norm();
    case Shape::Kind::cylinder:
    case Shape::Kind::sphere:
      return shape.radius;
    case Shape::Kind::mesh:
      return boundingRadius(shape);
  }
  return boundingRadius(shape);
}

}  // namespace

Scene objectsWithinReach(const Scene& scene, double reach, double padding,
                         const std::string& keep) {
  double carried = 0.0;  // a carried piece reaches past the tool by its own size
  for (const SceneObject& object : scene.objects)
    if (object.movable) carried = std::max(carried, 2.0 * footprintRadius(object.spec.shape));
  const double limit = reach + carried + 2.0 * padding;
  Scene near;
  near.arm = scene.arm;
  near.request = scene.request;
  near.table_size = scene.table_size;
  for (const SceneObject& object : scene.objects) {
    const double distance = std::hypot(object.spec.pose.x, object.spec.pose.y) -
                            footprintRadius(object.spec.shape) - object.spec.padding;
    if (distance <= limit || object.spec.name == keep) near.objects.push_back(object);
  }
  return near;
}
}  // namespace manip
