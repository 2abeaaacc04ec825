// Where manip-vision-bench's frames come from: a renderer, a camera, and the truth of each frame
// as the frame was made (never from a reader).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "manip/vision/board_reader.hpp"
#include "manip/vision/random_board.hpp"

namespace manip::vision {

struct BenchFrame {
  cv::Mat image;
  std::array<PieceColour, 9> squares{};
  std::vector<TruePiece> pieces;  // on the board (square >= 0) and off it
  // Where the renderer knows it (the second): each square's share in view (of its table, or of
  // its piece's top), and whether its piece is washed out by glare. -1: not known.
  std::array<double, 9> visible{-1, -1, -1, -1, -1, -1, -1, -1, -1};
  std::array<bool, 9> washed_out{};
  bool arm_clear = true;  // the arm is out of view, or parked clear of the board
};

struct SourceOptions {
  std::string renderer = "first";  // first | second
  std::string view = "above";      // above | mast
  std::string calibration;         // the first renderer: instead of the view's shipped file
  double arm_share = 0.5;          // the first renderer: frames with the arm in view
  unsigned seed = 1;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual BenchFrame frame(int index) = 0;
  virtual const CameraCalibration& calibration() const = 0;
  virtual std::string cameraName() const = 0;
};

// Throws Error for an unknown renderer or view, or a bad calibration file.
std::unique_ptr<FrameSource> makeFrameSource(const SourceOptions& options);

}  // namespace manip::vision
