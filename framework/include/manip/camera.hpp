// Role `camera`: a source of images of the table, with the calibration that maps them to table
// coordinates. A simulated camera renders the simulator's table; a real one reads a device.
//
// The interface holds plain data so that libmanip does not depend on an image library: the
// board reader (vision/, OpenCV) wraps an Image without copying it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

// An 8-bit image, three channels in blue, green, red order, rows top first without padding.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> bgr;  // width * height * 3 bytes
};

// A colour class as an OpenCV HSV box: hue 0..179, saturation and value 0..255. A hue range
// whose low end is above its high end wraps through 0 (reds).
struct HsvRange {
  std::array<int, 3> low{0, 0, 0};
  std::array<int, 3> high{179, 255, 255};
};

// The board's lines drawn on the table: the reference the reader re-fits its view to. Square
// index = 3 * row + col; square (row, col) is centred at
// centre + pitch * ((col - 1) * column_direction + (row - 1) * row_direction).
// Four lines of `line_width`, each 3 * pitch long, separate the squares.
struct BoardMarks {
  Eigen::Vector2d centre{0.230, -0.230};
  double pitch = 0.075;
  Eigen::Vector2d column_direction{-M_SQRT1_2, -M_SQRT1_2};  // unit
  Eigen::Vector2d row_direction{-M_SQRT1_2, M_SQRT1_2};      // unit, perpendicular to columns
  double line_width = 0.006;

  Eigen::Vector2d square(int index) const {
    return centre + pitch * ((index % 3 - 1) * column_direction + (index / 3 - 1) * row_direction);
  }
};

// What a camera sees and how: the image size, the pinhole intrinsics and distortion, the
// homography from the table plane (z = 0, metres) to pixels, the board it looks at, the pieces'
// size and the colours of lines and pieces in its images. Loaded from a calibration file
// (docs/formats.md#camera-calibration-files).
struct CameraCalibration {
  std::string file;  // where it was read, for messages
  int width = 640;
  int height = 480;
  Eigen::Matrix3d intrinsics = Eigen::Matrix3d::Identity();   // fx 0 cx; 0 fy cy; 0 0 1
  std::array<double, 5> distortion{0.0, 0.0, 0.0, 0.0, 0.0};  // k1 k2 p1 p2 k3 (OpenCV)
  Eigen::Matrix3d table_to_image = Eigen::Matrix3d::Identity();
  BoardMarks board;
  double piece_radius = 0.0185;
  double piece_height = 0.030;
  HsvRange lines, blue, green;

  // Throws ConfigError (file:line:column) for a missing or malformed entry, unknown keys, a
  // singular homography, or a homography that puts the board outside the image.
  static CameraCalibration load(const std::string& file);
};

class MANIP_API Camera : public Plugin {
 public:
  static constexpr const char* kRole = "camera";

  // One frame of the table as it is now. Throws Error saying why when there is none (a device
  // that went away, a read that timed out).
  virtual Image capture() = 0;
  virtual const CameraCalibration& calibration() const = 0;
};

}  // namespace manip
