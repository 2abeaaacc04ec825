#include "manip/vision/table_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>

namespace manip::vision {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for fillConvexPoly: positions to 1/16 pixel
constexpr int kCircleSides = 48;

cv::Scalar shade(const cv::Scalar& colour, double factor) {
  return {colour[0] * factor, colour[1] * factor, colour[2] * factor};
}

// One thing to draw: its outline points in table coordinates (3-D), the top outline (drawn
// brighter, on top), its colour and how high it reaches (the drawing order).
struct Solid {
  std::vector<cv::Point3d> outline, top;
  cv::Scalar colour;
  double top_height = 0.0;
  bool box = false;
  double order = 0.0;  // among solids as high: far pieces first, then boxes as the scene has them
};

Solid cylinderSolid(const Cylinder& c) {
  Solid s;
  for (int k = 0; k < kCircleSides; ++k) {
    const double a = 2 * M_PI * k / kCircleSides;
    const double x = c.centre.x() + c.radius * std::cos(a),
                 y = c.centre.y() + c.radius * std::sin(a);
    s.outline.emplace_back(x, y, 0.0);
    s.outline.emplace_back(x, y, c.height);
    s.top.emplace_back(x, y, c.height);
  }
  s.colour = c.colour;
  s.top_height = c.height;
  return s;
}

Solid boxSolid(const Box& b) {
  Solid s;
  double highest = -1e9;
  std::vector<std::pair<double, cv::Point3d>> corners;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d local((k & 1 ? 0.5 : -0.5) * b.size.x(),
                                (k & 2 ? 0.5 : -0.5) * b.size.y(),
                                (k & 4 ? 0.5 : -0.5) * b.size.z());
    const Eigen::Vector3d p = b.pose * local;
    s.outline.emplace_back(p.x(), p.y(), p.z());
    corners.emplace_back(p.z(), s.outline.back());
    highest = std::max(highest, p.z());
  }
  // The face seen from above: the four highest corners.
  std::sort(corners.begin(), corners.end(), [](auto& a, auto& b) { return a.first > b.first; });
  for (int k = 0; k < 4; ++k) s.top.push_back(corners[k].second);
  s.colour = b.colour;
  s.top_height = highest;
  s.box = true;
  return s;
}

// Table points of a board line: a rectangle along `along` through `middle`.
std::vector<cv::Point3d> lineRectangle(const Eigen::Vector2d& middle, const Eigen::Vector2d& along,
                                       double length, double width) {
  const Eigen::Vector2d across(-along.y(), along.x());
  std::vector<cv::Point3d> corners;
  for (const auto& [s, w] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const Eigen::Vector2d p = middle + along * (s * length / 2) + across * (w * width / 2);
    corners.emplace_back(p.x(), p.y(), 0.0);
  }
  return corners;
}

}  // namespace

Variation randomVariation(std::mt19937& rng, const VariationLimits& limits, int width, int height) {
  auto uniform = [&](double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(rng);
  };
  auto symmetric = [&](double limit) { return uniform(-limit, limit); };
  Variation v;
  v.gain = 1.0 + symmetric(limits.gain);
  v.cast = {1.0 + symmetric(limits.cast), 1.0 + symmetric(limits.cast),
            1.0 + symmetric(limits.cast)};
  v.gradient = {symmetric(limits.gradient), symmetric(limits.gradient)};
  const int spots = std::uniform_int_distribution<int>(0, std::max(0, limits.glare_spots))(rng);
  for (int k = 0; k < spots; ++k)
    v.glare.push_back({{uniform(0, width), uniform(0, height)},
                       uniform(15, 50),
                       uniform(0.2, 1.0) * limits.glare_strength});
  v.blur_sigma = limits.blur_sigma > 0.3 ? uniform(0.3, limits.blur_sigma) : limits.blur_sigma;
  v.noise_sigma = limits.noise_sigma > 1.0 ? uniform(1.0, limits.noise_sigma) : limits.noise_sigma;
  v.camera_turn = {symmetric(limits.camera_turn), symmetric(limits.camera_turn),
                   symmetric(limits.camera_turn)};
  v.camera_shift = {symmetric(limits.camera_shift), symmetric(limits.camera_shift),
                    symmetric(limits.camera_shift)};
  v.noise_seed = static_cast<unsigned>(rng());
  return v;
}

void addDistractors(std::mt19937& rng, int count, const cv::Vec4d& area,
                    const std::vector<std::pair<Eigen::Vector2d, double>>& keep_clear,
                    TableScene& scene) {
  static const cv::Scalar others[] = {{40, 40, 200},   {40, 200, 220},  {30, 120, 230},
                                      {235, 235, 235}, {140, 140, 140}, {40, 70, 110}};
  auto uniform = [&](double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(rng);
  };
  for (int placed = 0, tries = 0; placed < count && tries < 200; ++tries) {
    const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
    const cv::Scalar other = others[std::uniform_int_distribution<int>(0, 5)(rng)];
    Box box;
    box.pose = Eigen::Translation3d(uniform(area[0], area[2]), uniform(area[1], area[3]), 0.0) *
               Eigen::AngleAxisd(uniform(-M_PI, M_PI), Eigen::Vector3d::UnitZ());
    switch (kind) {
      case 0:  // a flat sheet
        box.size = {uniform(0.05, 0.11), uniform(0.04, 0.08), 0.001};
        box.colour = other;
        break;
      case 1:  // a block
        box.size = {uniform(0.025, 0.05), uniform(0.025, 0.05), uniform(0.02, 0.04)};
        box.colour = other;
        break;
      case 2:  // a pen in a piece's colour: long and thin, so not a piece
        box.size = {uniform(0.11, 0.14), 0.009, 0.009};
        box.colour = std::uniform_int_distribution<int>(0, 1)(rng) ? palette::blue : palette::green;
        break;
      default:  // a disc that is no piece's colour
        box.size = {uniform(0.03, 0.05), 0.0, 0.003};
        break;
    }
    const Eigen::Vector2d centre = box.pose.translation().head<2>();
    const double reach = kind == 3 ? box.size.x() / 2 : box.size.head<2>().norm() / 2;
    bool clear = true;
    for (const auto& [point, radius] : keep_clear)
      clear &= (point - centre).norm() > radius + reach;
    for (const Box& b : scene.boxes)
      clear &=
          (b.pose.translation().head<2>() - centre).norm() > b.size.head<2>().norm() / 2 + reach;
    if (!clear) continue;
    box.pose.translation().z() = box.size.z() / 2;
    if (kind == 3)
      scene.cylinders.push_back({centre, box.size.x() / 2, box.size.z(), other});
    else
      scene.boxes.push_back(box);
    ++placed;
  }
}

TableRenderer::TableRenderer(CameraCalibration calibration)
    : calibration_(std::move(calibration)),
      intrinsics_(toCv(calibration_.intrinsics)),
      pose_(poseFromCalibration(calibration_)) {}

cv::Mat TableRenderer::render(const TableScene& scene, const Variation& variation) const {
  const CameraPose pose = pose_.perturbed(variation.camera_turn, variation.camera_shift);
  cv::Vec3d rvec;
  cv::Rodrigues(pose.rotation, rvec);
  const std::vector<double> distortion(calibration_.distortion.begin(),
                                       calibration_.distortion.end());
  auto project = [&](const std::vector<cv::Point3d>& points) {
    std::vector<cv::Point2d> pixels;
    cv::projectPoints(points, rvec, pose.translation, intrinsics_, distortion, pixels);
    std::vector<cv::Point> fixed;
    for (const auto& p : pixels)
      fixed.emplace_back(cvRound(p.x * (1 << kShift)), cvRound(p.y * (1 << kShift)));
    return fixed;
  };
  cv::Mat image(calibration_.height, calibration_.width, CV_8UC3, palette::table);
  auto fill = [&](const std::vector<cv::Point3d>& points, const cv::Scalar& colour, bool hull) {
    std::vector<cv::Point> polygon = project(points);
    if (hull) cv::convexHull(std::vector<cv::Point>(polygon), polygon);
    cv::fillConvexPoly(image, polygon, colour, cv::LINE_AA, kShift);
  };

  if (scene.board) {
    const BoardMarks& b = calibration_.board;
    for (int k = 0; k < 4; ++k) {
      const double side = k % 2 == 0 ? -0.5 : 0.5;
      const Eigen::Vector2d across = k < 2 ? b.row_direction : b.column_direction;
      const Eigen::Vector2d along = k < 2 ? b.column_direction : b.row_direction;
      const auto [from, to] = scene.line_drawn[k];
      if (to <= from) continue;
      const Eigen::Vector2d middle =
          b.centre + side * b.pitch * across + ((from + to) / 2 - 0.5) * 3 * b.pitch * along;
      fill(lineRectangle(middle, along, (to - from) * 3 * b.pitch, b.line_width), palette::lines,
           false);
    }
  }
  // A solid reaching within 5 cm of the lens or behind it is what the camera is mounted on (the
  // mast under a mast camera): a pinhole cannot draw it, and a real camera sits clear of it.
  const auto depth = [&](const cv::Point3d& p) {
    const cv::Vec3d r = pose.rotation * cv::Vec3d(p.x, p.y, p.z) + pose.translation;
    return r[2];
  };
  // Far to near: what reaches higher hides what is below it, and of two pieces as high, the one
  // nearer an oblique camera hides the one behind it. Boxes as high keep the scene's order.
  std::vector<Solid> solids;
  for (const Cylinder& c : scene.cylinders) {
    solids.push_back(cylinderSolid(c));
    solids.back().order = -depth({c.centre.x(), c.centre.y(), c.height});
  }
  for (const Box& b : scene.boxes) {
    solids.push_back(boxSolid(b));
    solids.back().order = static_cast<double>(solids.size());
  }
  std::erase_if(solids, [&](const Solid& s) {
    return std::any_of(s.outline.begin(), s.outline.end(),
                       [&](const cv::Point3d& p) { return depth(p) < 0.05; });
  });
  std::sort(solids.begin(), solids.end(), [](const Solid& a, const Solid& b) {
    return std::tuple(a.top_height, a.box, a.order) < std::tuple(b.top_height, b.box, b.order);
  });
  for (const Solid& s : solids) {
    fill(s.outline, shade(s.colour, 0.72), true);  // the sides, in their own shadow
    fill(s.top, s.colour, true);
  }

  // Light: level and colour cast, a gradient across the table, glare, then the lens and sensor.
  // In float, in buffers kept from frame to frame (fresh ones cost more in page faults).
  Scratch& s = scratch_;
  s.light.create(image.size(), CV_32FC3);
  const cv::Vec3d cast = variation.cast * variation.gain;
  for (int v = 0; v < image.rows; ++v) {
    cv::Vec3f* row = s.light.ptr<cv::Vec3f>(v);
    const double across_v = variation.gradient[1] * (static_cast<double>(v) / image.rows - 0.5);
    for (int u = 0; u < image.cols; ++u) {
      const double level =
          1.0 + variation.gradient[0] * (static_cast<double>(u) / image.cols - 0.5) + across_v;
      row[u] = cv::Vec3f(cast * level);
    }
  }
  s.glare.create(image.size(), CV_32FC3);
  s.glare.setTo(cv::Scalar::all(0));
  for (const Glare& spot : variation.glare) {
    const int reach = static_cast<int>(3 * spot.radius);
    const cv::Rect box = cv::Rect(cvRound(spot.centre.x) - reach, cvRound(spot.centre.y) - reach,
                                  2 * reach + 1, 2 * reach + 1) &
                         cv::Rect(0, 0, image.cols, image.rows);
    for (int v = box.y; v < box.y + box.height; ++v) {
      cv::Vec3f* row = s.glare.ptr<cv::Vec3f>(v);
      for (int u = box.x; u < box.x + box.width; ++u) {
        const double d2 =
            (u - spot.centre.x) * (u - spot.centre.x) + (v - spot.centre.y) * (v - spot.centre.y);
        const float g = std::min(
            1.0f, row[u][0] + static_cast<float>(spot.strength *
                                                 std::exp(-d2 / (2 * spot.radius * spot.radius))));
        row[u] = {g, g, g};
      }
    }
  }
  cv::Mat& lit = s.lit;
  image.convertTo(lit, CV_32FC3);
  cv::multiply(lit, s.light, lit);
  cv::subtract(cv::Scalar::all(255), lit, s.to_white);
  cv::multiply(s.to_white, s.glare, s.to_white);
  cv::add(lit, s.to_white, lit);
  if (variation.blur_sigma > 0.05) cv::GaussianBlur(lit, lit, cv::Size(), variation.blur_sigma);
  if (variation.noise_sigma > 0) {
    s.noise.create(lit.size(), CV_32FC3);
    cv::RNG rng(variation.noise_seed);
    rng.fill(s.noise, cv::RNG::NORMAL, 0.0, variation.noise_sigma);
    cv::add(lit, s.noise, lit);
  }
  lit.convertTo(image, CV_8UC3);  // saturating
  return image;
}

}  // namespace manip::vision
