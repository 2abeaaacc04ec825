#include "fcl_shapes.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

namespace manip::fcl_plugin {
namespace {

using Mesh = fcl::BVHModel<fcl::OBBRSSd>;

struct LocalBox {
  Eigen::Vector3d low, high;
};

LocalBox boxOfPoints(const std::vector<Eigen::Vector3d>& points) {
  LocalBox box{points.front(), points.front()};
  for (const auto& p : points) {
    box.low = box.low.cwiseMin(p);
    box.high = box.high.cwiseMax(p);
  }
  return box;
}

std::vector<fcl::Triangle> checkedTriangles(const Shape& shape, const std::string& what) {
  if (shape.triangles.empty())
    throw Error(what + ": mesh " + (shape.source.empty() ? "(unnamed)" : shape.source) +
                " has no triangles; fcl_collision checks a mesh by its triangles (urdf_arm "
                "reads them from the file), so give it triangles or use a primitive shape");
  const auto count = static_cast<int>(shape.hull_points.size());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(shape.triangles.size());
  for (const auto& t : shape.triangles) {
    for (const int index : t)
      if (index < 0 || index >= count)
        throw Error(what + ": mesh " + shape.source + " has a triangle with vertex " +
                    std::to_string(index) + ", but only " + std::to_string(count) + " vertices");
    triangles.emplace_back(t[0], t[1], t[2]);
  }
  return triangles;
}

// Padding a mesh: the vertices are scaled about the centre of its bounding box, each axis by
// the factor that moves that box's sides out by `padding`. That is exact for a mesh of a box
// (the common case: a crate, a shelf) and grows the extreme points by `padding`; a vertex at a
// fraction f of the half width from the centre moves by f * padding, so slanted or concave
// parts grow by less. An offset surface would be exact but needs a mesh library FCL does not
// have; Bullet's hull margin differs too (it rounds the hull). Shapes for exact padding: box,
// cylinder, sphere.
std::vector<fcl::Vector3d> paddedVertices(const Shape& shape, double padding,
                                          const std::string& what) {
  std::vector<fcl::Vector3d> vertices(shape.hull_points.begin(), shape.hull_points.end());
  if (padding <= 0.0) return vertices;
  const LocalBox box = boxOfPoints(shape.hull_points);
  const Eigen::Vector3d center = (box.low + box.high) / 2;
  const Eigen::Vector3d half = (box.high - box.low) / 2;
  if ((half.array() <= 0.0).any())
    throw Error(what + ": mesh " + shape.source + " is flat in x, y or z and cannot be padded");
  const Eigen::Vector3d scale = (half.array() + padding) / half.array();
  for (auto& v : vertices) v = center + scale.cwiseProduct(v - center);
  return vertices;
}

std::shared_ptr<const Geometry> meshGeometry(const Shape& shape, double padding,
                                             const std::string& what) {
  const std::vector<fcl::Triangle> triangles = checkedTriangles(shape, what);
  const std::vector<fcl::Vector3d> vertices = paddedVertices(shape, padding, what);
  auto mesh = std::make_shared<Mesh>();
  mesh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  mesh->addSubModel(vertices, triangles);
  if (mesh->endModel() != fcl::BVH_OK)
    throw Error(what + ": FCL could not build a bounding volume tree of mesh " + shape.source);
  mesh->computeLocalAABB();

  auto geometry = std::make_shared<Geometry>();
  geometry->kind = Shape::Kind::mesh;
  const LocalBox box = boxOfPoints({vertices.begin(), vertices.end()});
  geometry->center = (box.low + box.high) / 2;
  geometry->half = (box.high - box.low) / 2;
  geometry->fcl = std::move(mesh);
  return geometry;
}

}  // namespace

std::shared_ptr<const Geometry> makeGeometry(const Shape& shape, double padding,
                                             const std::string& what) {
  if (shape.kind == Shape::Kind::mesh) return meshGeometry(shape, padding, what);
  auto geometry = std::make_shared<Geometry>();
  geometry->kind = shape.kind;
  switch (shape.kind) {
    case Shape::Kind::box: {
      const Eigen::Vector3d size = shape.box_size + Eigen::Vector3d::Constant(2 * padding);
      geometry->half = size / 2;
      geometry->fcl = std::make_shared<fcl::Boxd>(size);
      break;
    }
    case Shape::Kind::cylinder:
      geometry->radius = shape.radius + padding;
      geometry->half_height = shape.height / 2 + padding;
      geometry->fcl = std::make_shared<fcl::Cylinderd>(geometry->radius, 2 * geometry->half_height);
      break;
    case Shape::Kind::sphere:
      geometry->radius = shape.radius + padding;
      geometry->fcl = std::make_shared<fcl::Sphered>(geometry->radius);
      break;
    case Shape::Kind::mesh:
      break;
  }
  return geometry;
}

Bounds boundsOf(const Geometry& geometry, const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  Eigen::Vector3d center = pose.translation();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (geometry.kind) {
    case Shape::Kind::sphere:
      half.setConstant(geometry.radius);
      break;
    case Shape::Kind::cylinder: {
      // The end discs' extent along each world axis, plus the half height along the axis.
      const Eigen::Array3d axis = r.col(2).array().abs();
      half = (geometry.radius * (1.0 - axis.square()).max(0.0).sqrt() + geometry.half_height * axis)
                 .matrix();
      break;
    }
    case Shape::Kind::box:
    case Shape::Kind::mesh:
      center += r * geometry.center;
      half = r.cwiseAbs() * geometry.half;
      break;
  }
  return {center - half, center + half};
}

}  // namespace manip::fcl_plugin
