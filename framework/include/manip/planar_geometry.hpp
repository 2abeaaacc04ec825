// Oriented rectangles and circles in the plane, and their exact overlap tests by the separating
// axis theorem (the seed thesis, "Collision Detection"): two convex shapes are apart if and
// only if some axis separates their projections. For rectangles the candidate axes are their
// edge normals; a rectangle and a circle are apart when the circle's centre is farther than
// its radius from the rectangle's nearest point, which is the same test along the one axis
// that matters.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace manip::planar {

struct Frame2 {
  double c = 1.0, s = 0.0;  // cos and sin of the heading
  Eigen::Vector2d t = Eigen::Vector2d::Zero();

  Eigen::Vector2d apply(const Eigen::Vector2d& p) const {
    return {c * p.x() - s * p.y() + t.x(), s * p.x() + c * p.y() + t.y()};
  }
  Frame2 operator*(const Frame2& o) const {
    return {c * o.c - s * o.s, s * o.c + c * o.s, apply(o.t)};
  }
  static Frame2 fromAngle(double angle, Eigen::Vector2d t = Eigen::Vector2d::Zero()) {
    return {std::cos(angle), std::sin(angle), t};
  }
};

// A rectangle (half extents hx, hy) or a circle (radius r), placed by `pose`; `bound` is the
// radius of a circle about pose.t that contains it.
struct Shape2 {
  bool is_circle = false;
  double hx = 0.0, hy = 0.0, r = 0.0;
  Frame2 pose;
  double bound = 0.0;

  static Shape2 rectangle(double hx, double hy, Frame2 pose) {
    return {false, hx, hy, 0.0, pose, std::hypot(hx, hy)};
  }
  static Shape2 circle(double r, Frame2 pose) { return {true, 0.0, 0.0, r, pose, r}; }
  Shape2 placed(const Frame2& frame) const {
    Shape2 moved = *this;
    moved.pose = frame * pose;
    return moved;
  }
};

inline bool separatedAlong(const Shape2& a, const Shape2& b, const Eigen::Vector2d& d, double nx,
                           double ny) {
  const double ra = a.hx * std::abs(a.pose.c * nx + a.pose.s * ny) +
                    a.hy * std::abs(-a.pose.s * nx + a.pose.c * ny);
  const double rb = b.hx * std::abs(b.pose.c * nx + b.pose.s * ny) +
                    b.hy * std::abs(-b.pose.s * nx + b.pose.c * ny);
  return std::abs(d.x() * nx + d.y() * ny) > ra + rb;
}

inline bool rectanglesOverlap(const Shape2& a, const Shape2& b) {
  const Eigen::Vector2d d = b.pose.t - a.pose.t;
  return !(
      separatedAlong(a, b, d, a.pose.c, a.pose.s) || separatedAlong(a, b, d, -a.pose.s, a.pose.c) ||
      separatedAlong(a, b, d, b.pose.c, b.pose.s) || separatedAlong(a, b, d, -b.pose.s, b.pose.c));
}

inline bool rectangleCircleOverlap(const Shape2& rect, const Shape2& circle) {
  const Eigen::Vector2d d = circle.pose.t - rect.pose.t;
  const double local_x = rect.pose.c * d.x() + rect.pose.s * d.y();
  const double local_y = -rect.pose.s * d.x() + rect.pose.c * d.y();
  const double gap_x = std::max(std::abs(local_x) - rect.hx, 0.0);
  const double gap_y = std::max(std::abs(local_y) - rect.hy, 0.0);
  return gap_x * gap_x + gap_y * gap_y <= circle.r * circle.r;
}

inline bool overlap(const Shape2& a, const Shape2& b) {
  const double reach = a.bound + b.bound;
  if ((a.pose.t - b.pose.t).squaredNorm() > reach * reach) return false;
  if (a.is_circle && b.is_circle) return true;  // the bounds are the circles themselves
  if (a.is_circle) return rectangleCircleOverlap(b, a);
  if (b.is_circle) return rectangleCircleOverlap(a, b);
  return rectanglesOverlap(a, b);
}

}  // namespace manip::planar
