// Renders the camera's image of a table: the board's lines, pieces as cylinders, boxes (the
// arm's links, the mast, clutter), seen through the calibrated pinhole camera, with the
// variation a real camera meets: lighting level, colour cast and gradient, glare, blur, noise,
// a camera that sits slightly off its calibrated pose, and distractor objects.
//
// Everything is drawn with OpenCV (fillConvexPoly with sub-pixel coordinates, GaussianBlur,
// randn), far to near, so nearer things hide what is behind them as a camera sees it.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "manip/camera.hpp"
#include "manip/vision/camera_geometry.hpp"
#include "manip/vision/variation_limits.hpp"

namespace manip::vision {

// Colours as the table shows them in even light (blue, green, red order, 0..255).
namespace palette {
inline const cv::Scalar table{172, 192, 206}, lines{150, 50, 215}, blue{190, 95, 25},
    green{60, 165, 40}, arm{70, 70, 74}, mast{95, 95, 100};
}

struct Cylinder {  // standing on the table
  Eigen::Vector2d centre{0.0, 0.0};
  double radius = 0.0185, height = 0.030;
  cv::Scalar colour = palette::blue;
};

struct Box {  // anywhere: its centre and axes in table coordinates
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size{0.01, 0.01, 0.01};
  cv::Scalar colour = palette::arm;
};

struct TableScene {
  bool board = true;  // draw the calibration's board lines
  // The drawn part of each line, as fractions of its length from its start: {0, 1} whole, {0, 0}
  // worn away. Lines 0 and 1 run along the columns (row 0 | row 1, row 1 | row 2), lines 2 and 3
  // along the rows (column 0 | 1, column 1 | 2), each from -1.5 to +1.5 squares.
  std::array<std::array<double, 2>, 4> line_drawn{{{0, 1}, {0, 1}, {0, 1}, {0, 1}}};
  std::vector<Cylinder> cylinders;
  std::vector<Box> boxes;
};

struct Glare {
  cv::Point2d centre;     // pixels
  double radius = 40;     // pixels, the spot's standard deviation
  double strength = 0.6;  // 0..1: how far towards white the spot's centre goes
};

// How one frame departs from the calibrated camera in even light.
struct Variation {
  double gain = 1.0;              // overall brightness
  cv::Vec3d cast{1.0, 1.0, 1.0};  // per channel (b, g, r)
  cv::Vec2d gradient{0.0, 0.0};   // brightness change across the image, per image width/height
  std::vector<Glare> glare;
  double blur_sigma = 0.0;          // pixels
  double noise_sigma = 0.0;         // grey levels
  cv::Vec3d camera_turn{0, 0, 0};   // rad, rotation vector in the camera frame
  cv::Vec3d camera_shift{0, 0, 0};  // m, in the camera frame
  unsigned noise_seed = 0;
};

Variation randomVariation(std::mt19937& rng, const VariationLimits& limits, int width, int height);

// Clutter that is neither a piece nor a board line: flat sheets and blocks in other colours,
// and pens in the pieces' colours (long and thin, so not pieces), placed where `keep_clear` (table
// points, each with its radius) leaves room, within `area` (x0, y0, x1, y1 on the table).
void addDistractors(std::mt19937& rng, int count, const cv::Vec4d& area,
                    const std::vector<std::pair<Eigen::Vector2d, double>>& keep_clear,
                    TableScene& scene);

// One renderer per thread: render() keeps its float buffers from frame to frame.
class TableRenderer {
 public:
  explicit TableRenderer(CameraCalibration calibration);

  cv::Mat render(const TableScene& scene, const Variation& variation = {}) const;
  const CameraCalibration& calibration() const { return calibration_; }

 private:
  struct Scratch {
    cv::Mat light, glare, lit, to_white, noise;
  };
  CameraCalibration calibration_;
  cv::Matx33d intrinsics_;
  CameraPose pose_;
  mutable Scratch scratch_;
};

}  // namespace manip::vision
