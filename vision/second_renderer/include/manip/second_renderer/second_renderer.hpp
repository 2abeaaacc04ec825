// A second, independent renderer of the Hand/Eye table: photographs of the board, its pieces,
// the arm, the mast and some clutter, through a camera with real lens distortion, with the truth
// of what was drawn. It exists to judge the board reader with images made by other hands than
// the project's own renderer, so it shares nothing with it but the calibration file format.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "manip/camera.hpp"

namespace manip::second_renderer {

// Where the camera is: 1.2 m above the table looking down, or the webcam on top of the mast.
enum class View { above, mast };

enum class Colour { empty, blue, green };

// What the nearest surface seen at a pixel is (Frame::surface).
enum class Surface : std::uint8_t {
  table,
  ink,  // the board's lines
  paper,
  clutter,  // blocks and pens
  mast,     // the mast and the webcam on it
  arm,
  piece_top,
  piece_side,
  outside,  // past the table's edge
};

struct TruePiece {
  Colour colour = Colour::empty;
  Eigen::Vector2d position{0.0, 0.0};  // table m
  int square = -1;                     // 0..8, or -1 off the board
  double visible = 0.0;     // 0..1 of the top disc seen (not hidden by the arm, clutter or a piece)
  bool washed_out = false;  // glare over it strong enough that its colour is mostly lost
};

struct Frame {
  cv::Mat bgr;                             // width x height, CV_8UC3, after JPEG encode/decode
  std::array<Colour, 9> squares{};         // the truth, from how the scene was made
  std::array<double, 9> square_visible{};  // 0..1 of each empty cell, or of its piece's top
  std::vector<TruePiece> pieces;           // every piece, on the board and off it

  // For tests and inspection: what each pixel's centre sees, before blur and compression.
  cv::Mat surface;      // CV_8UC1, a Surface per pixel
  cv::Mat piece_index;  // CV_16SC1, the index into `pieces` seen at the pixel, else -1
  std::array<double, 3> arm_joints{};       // shoulder, elbow, wrist (rad, relative)
  double arm_height = 0.0;                  // the links' centre above the table, m
  bool arm_parked = false;                  // at a rest pose clear of the board
  Eigen::Vector3d to_light{0.0, 0.0, 1.0};  // unit, towards the main light
  int jpeg_quality = 0;
};

class SecondRenderer {
 public:
  explicit SecondRenderer(View view);
  ~SecondRenderer();
  SecondRenderer(SecondRenderer&&) noexcept;
  SecondRenderer& operator=(SecondRenderer&&) noexcept;

  View view() const;
  // The calibration a user would write for this camera, in the project's format: the renderer's
  // own intrinsics, distortion and pose (table_to_image = K [r1 r2 t], scaled to a last entry
  // of 1), the data sheet's board and pieces, and HSV ranges measured from its own frames.
  const manip::CameraCalibration& calibration() const;
  // One frame, the same bytes for the same (seed, index). The table's wood and the board's ink
  // follow the seed alone (one table, photographed again and again); everything else changes
  // with the index.
  Frame frame(unsigned seed, int index) const;

 private:
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

}  // namespace manip::second_renderer
