// Rays against the scene's convex solids, in each solid's own frame: boxes by their slabs,
// cylinders by their side and end caps. Inline: the drawing loop calls them for every pixel a
// solid may cover.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "scene.hpp"

namespace manip::second_renderer {

struct Hit {
  float t = std::numeric_limits<float>::infinity();
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();  // world, outwards
};

// Only hits in front of the origin count: rays start at the lens or on another solid's surface.
constexpr float kRayEpsilon = 1e-6f;

inline bool hitBox(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& h,
                   float tmax, float& t, Eigen::Vector3f& n) {
  float near = -std::numeric_limits<float>::infinity(), far = tmax;
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12f) {
      if (std::abs(o[i]) > h[i]) return false;
      continue;
    }
    const float inv = 1.0f / d[i];
    float t1 = (-h[i] - o[i]) * inv, t2 = (h[i] - o[i]) * inv;
    if (t1 > t2) std::swap(t1, t2);
    if (t1 > near) near = t1, axis = i;
    far = std::min(far, t2);
    if (near > far) return false;
  }
  if (axis < 0 || near <= kRayEpsilon) return false;
  t = near;
  n = Eigen::Vector3f::Zero();
  n[axis] = d[axis] > 0 ? -1.0f : 1.0f;
  return true;
}

inline bool hitCylinder(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float r, float hz,
                        float tmax, float& t, Eigen::Vector3f& n) {
  bool found = false;
  const float a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-12f) {
    const float b = o.x() * d.x() + o.y() * d.y();
    const float c = o.x() * o.x() + o.y() * o.y() - r * r;
    const float disc = b * b - a * c;
    if (disc >= 0) {
      const float ts = (-b - std::sqrt(disc)) / a;
      if (ts > kRayEpsilon && ts < tmax && std::abs(o.z() + ts * d.z()) <= hz) {
        t = tmax = ts;
        n = Eigen::Vector3f(o.x() + ts * d.x(), o.y() + ts * d.y(), 0.0f) / r;
        found = true;
      }
    }
  }
  if (std::abs(d.z()) > 1e-12f) {  // the cap facing the ray
    const float side = d.z() < 0 ? 1.0f : -1.0f;
    const float tc = (side * hz - o.z()) / d.z();
    const float x = o.x() + tc * d.x(), y = o.y() + tc * d.y();
    if (tc > kRayEpsilon && tc < tmax && x * x + y * y <= r * r) {
      t = tc;
      n = Eigen::Vector3f(0.0f, 0.0f, side);
      found = true;
    }
  }
  return found;
}

// The same with the ray already in the solid's frame (for many rays from one origin, or in one
// direction); the normal stays in the solid's frame.
inline bool intersectLocal(const Solid& s, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                           float tmax, float& t, Eigen::Vector3f& n) {
  return s.shape == Shape::box ? hitBox(o, d, s.half, tmax, t, n)
                               : hitCylinder(o, d, s.half.x(), s.half.z(), tmax, t, n);
}

// The nearest hit closer than tmax, with its world normal.
inline bool intersect(const Solid& s, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir,
                      float tmax, Hit& hit) {
  const Eigen::Vector3f o = s.axes.transpose() * (origin - s.centre);
  const Eigen::Vector3f d = s.axes.transpose() * dir;
  float t;
  Eigen::Vector3f n;
  const bool found = s.shape == Shape::box ? hitBox(o, d, s.half, tmax, t, n)
                                           : hitCylinder(o, d, s.half.x(), s.half.z(), tmax, t, n);
  if (!found) return false;
  hit.t = t;
  hit.normal = s.axes * n;
  return true;
}

}  // namespace manip::second_renderer
