// Shadows from the lamp and the darkening of the table at the foot of whatever stands on it.
// A grid of 1 cm cells over the table lists, per cell, the solids whose shadow or foot may reach
// it, so that a point tests only those few.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "scene.hpp"

namespace manip::second_renderer {

class ShadowCaster {
 public:
  ShadowCaster(const std::vector<Solid>& solids, const Eigen::Vector3f& to_light);
  // Whether the lamp is seen from a surface point (normal n) of solid `self` (-1: the table).
  bool lit(const Eigen::Vector3f& p, const Eigen::Vector3f& n, int self) const;
  // 1 in the open, less beside a solid standing on the table (p on the table or paper).
  float contact(const Eigen::Vector3f& p, int self) const;

 private:
  struct Foot {
    Eigen::Vector2f centre, axis, half;  // an oriented rectangle, or a disc of radius half.x
    bool round = false;
    float falloff = 0.0f;      // m; 0 for solids that do not stand on the table
    Eigen::Vector3f to_light;  // the light's direction in the solid's frame
  };
  // The cell's index at a table point, -1 off the grid.
  static int cell(float x, float y) {
    const int cx = int((x - kGridLow) * (1.0f / kGridCell));
    const int cy = int((y - kGridLow) * (1.0f / kGridCell));
    if (x < kGridLow || y < kGridLow || cx >= kGridCells || cy >= kGridCells) return -1;
    return cy * kGridCells + cx;
  }
  void markShadow(int solid, const std::vector<Eigen::Vector2f>& points);
  void markFoot(int solid, const Eigen::Vector2f& lo, const Eigen::Vector2f& hi);

  static constexpr float kGridLow = -1.1f, kGridCell = 0.01f;  // 1 cm cells over the table
  static constexpr int kGridCells = 220;

  const std::vector<Solid>& solids_;
  Eigen::Vector3f to_light_;
  std::vector<Foot> feet_;
  std::vector<std::uint64_t> shadow_cells_;  // a bit for each solid whose shadow may fall there
  std::vector<std::uint64_t> foot_cells_;    // and for each whose contact shadow may
};

}  // namespace manip::second_renderer
