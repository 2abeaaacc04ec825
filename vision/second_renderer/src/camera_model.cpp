#include "camera_model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>

namespace manip::second_renderer {
namespace {

struct Mounting {
  Eigen::Vector3d lens;    // where the camera is
  Eigen::Vector3d target;  // the table point on its optical axis
  Eigen::Vector3d up;      // the world direction that points up in the image
  double roll;             // rad about the optical axis, from mounting it not quite level
  double fx, fy, cx, cy;   // a calibrated camera's numbers: never exactly round
  std::array<double, 5> distortion;
};

// The above camera: a USB camera on a boom 1.22 m over the arm's workspace, tilted 3 deg
// and turned 5 deg from the table's axes (nobody mounts one exactly square). Image up is
// towards +x, so the base and mast are low in the middle, the board right of centre and the
// spawn point left of it. About 660 pixels to the metre on the table, a 43 deg wide view.
Mounting aboveMounting() {
  return {{0.105, 0.020, 1.220},
          {0.160, -0.015, 0.0},
          {1.0, 0.09, 0.0},
          0.0,
          805.0,
          803.2,
          324.6,
          237.1,
          {-0.135, 0.062, 0.0006, -0.0004, -0.012}};
}

// The mast camera: a webcam (54 deg wide view, stronger barrel distortion) on a pan-tilt head
// on top of the 566.5 mm mast. The head's pan axis is the mast's axis, (-0.03, 0); the lens sits
// 3.5 cm out from it towards the board and 5.5 cm above the mast's top, which keeps the mast's
// top out of the view of the board's near corner (only a corner of it shows at the bottom).
// Panned 40 deg towards -y and tilted 64 deg down, at the board's centre, with 1.5 deg of roll.
Mounting mastMounting() {
  const Eigen::Vector3d target(0.225, -0.215, 0.0);
  const Eigen::Vector2d pan_axis(-0.030, 0.0);
  const Eigen::Vector2d towards = (target.head<2>() - pan_axis).normalized();
  const Eigen::Vector2d lens = pan_axis + 0.035 * towards;
  return {{lens.x(), lens.y(), 0.622},
          target,
          {0.0, 0.0, 1.0},
          -0.026,
          628.0,
          626.4,
          318.2,
          243.5,
          {-0.17, 0.040, -0.0007, 0.0005, -0.004}};
}

// World-to-camera rotation: camera z along the optical axis, x to the image's right, y down.
Eigen::Matrix3d lookAt(const Mounting& m) {
  const Eigen::Vector3d forward = (m.target - m.lens).normalized();
  const Eigen::Vector3d right0 = forward.cross(m.up).normalized();
  const Eigen::Vector3d down0 = forward.cross(right0);
  const double c = std::cos(m.roll), s = std::sin(m.roll);
  Eigen::Matrix3d r;
  r.row(0) = (c * right0 + s * down0).transpose();
  r.row(1) = (-s * right0 + c * down0).transpose();
  r.row(2) = forward.transpose();
  return r;
}

// Every pixel centre's ray, from OpenCV's inverse of the distortion iterated to convergence
// (its default 5 iterations leave tenths of a pixel at the corners of a wide lens).
std::vector<Eigen::Vector3f> pixelRays(const CameraModel& c) {
  std::vector<cv::Point2d> pixels;
  pixels.reserve(size_t(c.width) * c.height);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) pixels.emplace_back(x, y);
  cv::Matx33d k;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) k(i, j) = c.intrinsics(i, j);
  std::vector<cv::Point2d> normalised;
  cv::undistortPoints(
      pixels, normalised, k, c.distortion, cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
  std::vector<Eigen::Vector3f> rays;
  rays.reserve(normalised.size());
  const Eigen::Matrix3d to_world = c.rotation.transpose();
  for (const cv::Point2d& n : normalised)
    rays.push_back((to_world * Eigen::Vector3d(n.x, n.y, 1.0)).normalized().cast<float>());
  return rays;
}

// 16 x 16 pixel tiles, each with the cone of its pixels' rays: the rays of its corners and edge
// middles bound it (the field of rays is smooth), with a little room to spare.
std::vector<CameraModel::Tile> rayTiles(const CameraModel& c) {
  constexpr int kTile = 16;
  std::vector<CameraModel::Tile> tiles;
  for (int y0 = 0; y0 < c.height; y0 += kTile)
    for (int x0 = 0; x0 < c.width; x0 += kTile) {
      CameraModel::Tile t{
          x0, y0, std::min(x0 + kTile, c.width), std::min(y0 + kTile, c.height), {}, 0.0f, 0.0f};
      t.axis = c.ray((t.x0 + t.x1 - 1) / 2, (t.y0 + t.y1 - 1) / 2);
      float half = 0.0f;
      for (int k = 0; k < 9; ++k) {
        const int x = k % 3 == 0 ? t.x0 : k % 3 == 1 ? (t.x0 + t.x1 - 1) / 2 : t.x1 - 1;
        const int y = k / 3 == 0 ? t.y0 : k / 3 == 1 ? (t.y0 + t.y1 - 1) / 2 : t.y1 - 1;
        half = std::max(half, std::acos(std::clamp(t.axis.dot(c.ray(x, y)), -1.0f, 1.0f)));
      }
      half = 1.1f * half + 1e-3f;
      t.cos_half = std::cos(half);
      t.sin_half = std::sin(half);
      tiles.push_back(t);
    }
  return tiles;
}

}  // namespace

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d p = rotation * (world - centre);
  if (p.z() < 1e-6) return std::nullopt;
  const double x = p.x() / p.z(), y = p.y() / p.z();
  const auto& [k1, k2, p1, p2, k3] = distortion;
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  return Eigen::Vector2d(intrinsics(0, 0) * xd + intrinsics(0, 1) * yd + intrinsics(0, 2),
                         intrinsics(1, 1) * yd + intrinsics(1, 2));
}

Eigen::Matrix3d CameraModel::tableToImage() const {
  Eigen::Matrix3d rt;
  rt.col(0) = rotation.col(0);
  rt.col(1) = rotation.col(1);
  rt.col(2) = -rotation * centre;
  const Eigen::Matrix3d h = intrinsics * rt;
  return h / h(2, 2);
}

CameraModel makeCameraModel(View view) {
  const Mounting m = view == View::above ? aboveMounting() : mastMounting();
  CameraModel c;
  c.intrinsics << m.fx, 0.0, m.cx, 0.0, m.fy, m.cy, 0.0, 0.0, 1.0;
  c.distortion = m.distortion;
  c.rotation = lookAt(m);
  c.centre = m.lens;
  c.rays = pixelRays(c);
  for (const Eigen::Vector3f& r : c.rays)
    c.table_depth.push_back(r.z() < 0 ? float(-c.centre.z() / r.z())
                                      : std::numeric_limits<float>::infinity());
  c.tiles = rayTiles(c);
  return c;
}

}  // namespace manip::second_renderer
