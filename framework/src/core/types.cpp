#include "manip/types.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace manip {

double wrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle, kTwoPi);
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  if (wrapped > std::numbers::pi) wrapped -= kTwoPi;
  return wrapped;
}

PlanarPose planarPose(const Eigen::Isometry3d& frame) {
  return {frame.translation().x(), frame.translation().y(),
          std::atan2(frame.linear()(1, 0), frame.linear()(0, 0))};
}

Eigen::Isometry2d toIsometry(const PlanarPose& pose) {
  Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
  t.translation() = Eigen::Vector2d(pose.x, pose.y);
  t.linear() = Eigen::Rotation2Dd(pose.heading).toRotationMatrix();
  return t;
}

PlanarPose toPose(const Eigen::Isometry2d& t) {
  return {t.translation().x(), t.translation().y(), std::atan2(t.linear()(1, 0), t.linear()(0, 0))};
}

Shape Shape::box(const Eigen::Vector3d& size) {
  Shape s;
  s.kind = Kind::box;
  s.box_size = size;
  return s;
}

Shape Shape::cylinder(double radius, double height) {
  Shape s;
  s.kind = Kind::cylinder;
  s.radius = radius;
  s.height = height;
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.kind = Kind::sphere;
  s.radius = radius;
  return s;
}

const char* toString(Shape::Kind kind) {
  switch (kind) {
    case Shape::Kind::box:
      return "box";
    case Shape::Kind::cylinder:
      return "cylinder";
    case Shape::Kind::sphere:
      return "sphere";
    case Shape::Kind::mesh:
      return "mesh";
  }
  return "?";
}

ConfigError::ConfigError(const std::string& file, int line, int column, const std::string& what)
    : Error(line > 0
                ? file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what
                : file + ": " + what),
      file_(file),
      line_(line) {}

// Out-of-line destructors give each class one home for its vtable and type info, so
// exceptions cross library boundaries safely.
Error::~Error() = default;
ConfigError::~ConfigError() = default;

double lowestPoint(const Shape& shape) {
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
  double lowest = shape.hull_points.empty() ? 0.0 : shape.hull_points.front().z();
  for (const auto& point : shape.hull_points) lowest = std::min(lowest, point.z());
  return lowest;
}

Eigen::Isometry3d restingPose(const Shape& shape, const PlanarPose& pose, double elevation) {
  Eigen::Isometry3d placed = Eigen::Isometry3d::Identity();
  placed.translation() = Eigen::Vector3d(pose.x, pose.y, elevation - lowestPoint(shape));
  placed.rotate(Eigen::AngleAxisd(pose.heading, Eigen::Vector3d::UnitZ()));
  return placed;
}

}  // namespace manip
