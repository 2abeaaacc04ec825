#include "shadows.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "geometry.hpp"

namespace manip::second_renderer {

ShadowCaster::ShadowCaster(const std::vector<Solid>& solids, const Eigen::Vector3f& to_light)
    : solids_(solids),
      to_light_(to_light),
      shadow_cells_(size_t(kGridCells) * kGridCells, 0),
      foot_cells_(size_t(kGridCells) * kGridCells, 0) {
  const int count = std::min<int>(int(solids.size()), 64);  // a bit each in a cell's mask
  for (int i = 0; i < count; ++i) {
    const Solid& s = solids[i];
    Foot f;
    f.centre = s.centre.head<2>();
    const bool upright = std::abs(s.axes(2, 2)) > 0.9f;
    f.round = s.shape == Shape::cylinder && upright;
    f.axis = (upright ? s.axes.col(0) : s.axes.col(2)).head<2>().normalized();
    f.half = upright ? s.half.head<2>() : Eigen::Vector2f(s.half.z(), s.half.x());
    const float height =
        s.centre.z() + s.half.z() * std::abs(s.axes(2, 2)) + s.half.x() * std::abs(s.axes(2, 0));
    // Taller things hide more of the room's light from the table at their foot.
    if (s.on_table) f.falloff = std::clamp(0.3f * height, 0.002f, 0.02f);
    f.to_light = s.axes.transpose() * to_light;
    feet_.push_back(f);
    // The solid's shadow on the table: within the hull of its bounding box's corners and of
    // those corners cast along the light.
    std::vector<Eigen::Vector2f> points;
    Eigen::Vector2f lo = Eigen::Vector2f::Constant(1e9f), hi = -lo;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3f corner =
          s.centre + s.axes * Eigen::Vector3f(k & 1 ? s.half.x() : -s.half.x(),
                                              k & 2 ? s.half.y() : -s.half.y(),
                                              k & 4 ? s.half.z() : -s.half.z());
      points.push_back(corner.head<2>());
      points.push_back(corner.head<2>() -
                       std::max(corner.z(), 0.0f) / to_light.z() * to_light.head<2>());
      lo = lo.cwiseMin(corner.head<2>());
      hi = hi.cwiseMax(corner.head<2>());
    }
    markShadow(i, points);
    if (f.falloff > 0) markFoot(i, lo.array() - 4.0f * f.falloff, hi.array() + 4.0f * f.falloff);
  }
}

// Every cell within half a cell's diagonal of the points' convex hull.
void ShadowCaster::markShadow(int solid, const std::vector<Eigen::Vector2f>& points) {
  std::vector<cv::Point2f> in, hull;
  for (const Eigen::Vector2f& p : points) in.emplace_back(p.x(), p.y());
  cv::convexHull(in, hull);
  cv::Point2f lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
  for (const cv::Point2f& p : hull)
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)},
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  const auto index = [](float v) {
    return std::clamp(int(std::floor((v - kGridLow) / kGridCell)), 0, kGridCells - 1);
  };
  const float reach = 0.75f * kGridCell;
  for (int y = index(lo.y - reach); y <= index(hi.y + reach); ++y)
    for (int x = index(lo.x - reach); x <= index(hi.x + reach); ++x) {
      const cv::Point2f centre(kGridLow + (x + 0.5f) * kGridCell,
                               kGridLow + (y + 0.5f) * kGridCell);
      if (cv::pointPolygonTest(hull, centre, true) > -reach)
        shadow_cells_[size_t(y) * kGridCells + x] |= std::uint64_t(1) << solid;
    }
}

void ShadowCaster::markFoot(int solid, const Eigen::Vector2f& lo, const Eigen::Vector2f& hi) {
  const auto index = [](float v) {
    return std::clamp(int(std::floor((v - kGridLow) / kGridCell)), 0, kGridCells - 1);
  };
  for (int y = index(lo.y()); y <= index(hi.y()); ++y)
    for (int x = index(lo.x()); x <= index(hi.x()); ++x)
      foot_cells_[size_t(y) * kGridCells + x] |= std::uint64_t(1) << solid;
}

// A solid between p and the lamp casts its shadow on the table where p's does: the cell at
// p's own shadow lists every solid that can block it.
bool ShadowCaster::lit(const Eigen::Vector3f& p, const Eigen::Vector3f& n, int self) const {
  const Eigen::Vector2f shadow =
      p.head<2>() - std::max(p.z(), 0.0f) / to_light_.z() * to_light_.head<2>();
  const int at = cell(shadow.x(), shadow.y());
  std::uint64_t bits = at < 0 ? 0 : shadow_cells_[at];
  if (self >= 0 && self < 64) bits &= ~(std::uint64_t(1) << self);
  const Eigen::Vector3f origin = p + 1e-4f * n;
  float t;
  Eigen::Vector3f normal;
  while (bits) {
    const int j = std::countr_zero(bits);
    bits &= bits - 1;
    const Solid& s = solids_[j];
    if (intersectLocal(s, s.axes.transpose() * (origin - s.centre), feet_[j].to_light,
                       std::numeric_limits<float>::infinity(), t, normal))
      return false;
  }
  return true;
}

float ShadowCaster::contact(const Eigen::Vector3f& p, int self) const {
  const int at = cell(p.x(), p.y());
  std::uint64_t bits = at < 0 ? 0 : foot_cells_[at];
  float shade = 1.0f;
  while (bits) {
    const int j = std::countr_zero(bits);
    bits &= bits - 1;
    const Foot& f = feet_[j];
    if (j == self || f.falloff <= 0.0f) continue;
    const Eigen::Vector2f d = p.head<2>() - f.centre;
    float gap;
    if (f.round) {
      gap = std::max(0.0f, d.norm() - f.half.x());
    } else {
      const float a = std::max(0.0f, std::abs(d.dot(f.axis)) - f.half.x());
      const float b =
          std::max(0.0f, std::abs(f.axis.x() * d.y() - f.axis.y() * d.x()) - f.half.y());
      gap = std::sqrt(a * a + b * b);
    }
    if (gap > 4.0f * f.falloff) continue;  // under 2% darker: not worth the exponential
    shade *= 1.0f - 0.45f * std::exp(-gap / f.falloff);
  }
  return shade;
}

}  // namespace manip::second_renderer
