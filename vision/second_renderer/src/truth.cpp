#include "truth.hpp"

#include <algorithm>
#include <cmath>

#include "camera_effects.hpp"
#include "geometry.hpp"

namespace manip::second_renderer {
namespace {

// Seen: inside the image, and nothing nearer on the line from the lens (but `self`, whose own
// surface the point is on).
bool seen(const CameraModel& c, const std::vector<Solid>& solids, const Eigen::Vector3d& point,
          int self) {
  const auto pixel = c.project(point);
  if (!pixel || pixel->x() < -0.5 || pixel->y() < -0.5 || pixel->x() > c.width - 0.5 ||
      pixel->y() > c.height - 0.5)
    return false;
  const Eigen::Vector3d to = point - c.centre;
  const float distance = float(to.norm());
  const Eigen::Vector3f origin = c.centre.cast<float>(), dir = (to / to.norm()).cast<float>();
  Hit hit;
  for (size_t k = 0; k < solids.size(); ++k)
    if (int(k) != self && intersect(solids[k], origin, dir, distance - 1e-4f, hit)) return false;
  return true;
}

double seenFraction(const CameraModel& c, const std::vector<Solid>& solids,
                    const std::vector<Eigen::Vector3d>& points, int self) {
  int count = 0;
  for (const Eigen::Vector3d& p : points) count += seen(c, solids, p, self);
  return double(count) / double(points.size());
}

// Points spread evenly over a piece's top (a sunflower pattern).
std::vector<Eigen::Vector3d> topPoints(const Solid& s) {
  constexpr int kPoints = 128;
  std::vector<Eigen::Vector3d> points;
  const double r = s.half.x(), z = s.centre.z() + s.half.z();
  for (int i = 0; i < kPoints; ++i) {
    const double rho = r * std::sqrt((i + 0.5) / kPoints), a = i * 2.399963229728653;
    points.emplace_back(s.centre.x() + rho * std::cos(a), s.centre.y() + rho * std::sin(a), z);
  }
  return points;
}

// A 12 x 12 grid over the inside of a square's cell, between the lines.
std::vector<Eigen::Vector3d> cellPoints(const manip::BoardMarks& b, int square) {
  std::vector<Eigen::Vector3d> points;
  const double side = b.pitch - b.line_width;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      const Eigen::Vector2d p = b.square(square) +
                                side * ((i + 0.5) / 12 - 0.5) * b.column_direction +
                                side * ((j + 0.5) / 12 - 0.5) * b.row_direction;
      points.emplace_back(p.x(), p.y(), 1e-4);
    }
  return points;
}

double saturation(const Eigen::Vector3f& v) {
  const float hi = v.maxCoeff();
  return hi > 0 ? (hi - v.minCoeff()) / hi : 0.0;
}

// Washed out: glare halves (or worse) the saturation the camera would record of the piece's
// visible top without it; judged on the drawn pixels, before blur and noise. One pass for all.
std::vector<bool> washedOut(const CameraModel& c, const Scene& scene, const Rendered& r) {
  std::vector<bool> washed(scene.pieces.size(), false);
  if (scene.light.glares.empty()) return washed;
  const cv::Mat glare = glareMap(scene.light, c.width, c.height);
  const Tone tone(scene.sensor, c.width, c.height);
  std::vector<double> plain(washed.size(), 0.0), veiled(washed.size(), 0.0);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const int piece = r.piece_index.at<std::int16_t>(y, x);
      if (piece < 0 || r.surface.at<std::uint8_t>(y, x) != std::uint8_t(Surface::piece_top))
        continue;
      const cv::Vec3f& bgr = r.linear.at<cv::Vec3f>(y, x);
      const Eigen::Vector3f rgb(bgr[2], bgr[1], bgr[0]);
      const float a = glare.at<float>(y, x);
      plain[piece] += saturation(tone(rgb, float(x), float(y)));
      veiled[piece] += saturation(tone(withGlare(rgb, a, scene.light), float(x), float(y)));
    }
  for (size_t i = 0; i < washed.size(); ++i) washed[i] = plain[i] > 0 && veiled[i] < 0.5 * plain[i];
  return washed;
}

}  // namespace

void fillTruth(const CameraModel& camera, const Scene& scene, const manip::BoardMarks& board,
               const Rendered& rendered, Frame& frame) {
  frame.pieces = scene.pieces;
  frame.squares = scene.squares;
  const std::vector<bool> washed = washedOut(camera, scene, rendered);
  for (size_t k = 0; k < scene.solids.size(); ++k) {
    const int piece = scene.solids[k].piece;
    if (piece < 0) continue;
    TruePiece& p = frame.pieces[piece];
    p.visible = seenFraction(camera, scene.solids, topPoints(scene.solids[k]), int(k));
    p.washed_out = washed[piece];
  }
  for (int square = 0; square < 9; ++square)
    frame.square_visible[square] =
        seenFraction(camera, scene.solids, cellPoints(board, square), -1);
  for (const TruePiece& p : frame.pieces)
    if (p.square >= 0) frame.square_visible[p.square] = p.visible;
}

}  // namespace manip::second_renderer
