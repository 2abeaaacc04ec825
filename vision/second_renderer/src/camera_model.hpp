// The renderer's own camera: a pinhole with OpenCV's lens distortion (k1 k2 p1 p2 k3) at a pose
// over the table, and for every output pixel the ray it sees, so that drawing by casting those
// rays puts each point where the distorted projection says.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "manip/second_renderer/second_renderer.hpp"

namespace manip::second_renderer {

struct CameraModel {
  int width = 640;
  int height = 480;
  Eigen::Matrix3d intrinsics = Eigen::Matrix3d::Identity();
  std::array<double, 5> distortion{0.0, 0.0, 0.0, 0.0, 0.0};
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // world to camera
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();        // the lens, in table metres
  std::vector<Eigen::Vector3f> rays;  // per pixel, rows top first: unit direction in the world
  std::vector<float> table_depth;     // per pixel: how far along its ray the table is (or inf)

  // A block of pixels and the cone that holds all their rays: what a solid must reach into for
  // any of them to see it.
  struct Tile {
    int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
    Eigen::Vector3f axis;
    float cos_half, sin_half;  // of the cone's half angle
  };
  std::vector<Tile> tiles;

  const Eigen::Vector3f& ray(int x, int y) const { return rays[size_t(y) * width + x]; }
  // The distorted pixel of a world point, none when it is not in front of the lens.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world) const;
  // Table plane (z = 0) to undistorted pixels, scaled so that its last entry is 1.
  Eigen::Matrix3d tableToImage() const;
};

CameraModel makeCameraModel(View view);

}  // namespace manip::second_renderer
