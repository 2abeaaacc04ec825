// Reads the tic-tac-toe board from one camera image, as the thesis's ParseBoard did: find the
// board's four lines, the nine squares between them, and the blue and green pieces.
//
// 1. Lines: the calibration's line colour (HSV) makes a mask; HoughLinesP finds segments; the
//    segments near where the calibration expects each of the four lines are merged, and the
//    mask pixels along them fitted with cv::fitLine. The four lines cross in the corners of
//    the middle square.
// 2. The lines correct the calibration: a turn (from the four lines' directions, each measured
//    along its length) and a shift (from the corners) in the table plane take where the
//    calibration puts the board to where the lines say it is. This absorbs a camera that sits a
//    few millimetres or tenths of a degree off its calibration. A similarity fitted to the
//    corners alone was tried first: corners a square apart measure a turn 3 times worse than
//    the lines, and pieces half a metre from the board were 6 mm off (500 frames). The
//    corners' residual after the fit says whether the lines were the board's. Fewer than four
//    lines, or a poor fit, fall back to the calibration alone at half the confidence.
// 3. Pieces: per colour, an HSV mask, opened, its outer contours; a blob is a piece when its
//    area and elongation are a piece's. Seen from above a cylinder shows its top and part of
//    its side, an outline symmetric about the image of its axis's midpoint, so a blob's centre
//    is mapped to the table through the plane at half the piece's height. A blob partly hidden
//    (by the arm, a glare) is located by its enclosing circle instead of its centroid; a blob
//    of two or three pieces' area (pushed together) is split by k-means; a long blob (a pen,
//    or a piece touching one) is opened with a disc of a piece's radius and looked at again.
// 4. Each piece is on the square whose cell (between the lines) holds its centre, or elsewhere.
// 5. An empty square is empty only when its table was seen: a square whose samples are too
//    often neither table, line nor a piece read (the arm over it, a washed-out glare, a blob the
//    reader cannot explain) is `unknown`, never a guess.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "manip/camera.hpp"
#include "manip/vision/camera_geometry.hpp"

namespace manip::vision {

// `unknown` is for squares only: one the reader could not see well enough to say.
enum class PieceColour { none, blue, green, unknown };
const char* toString(PieceColour colour);

struct PieceReading {
  PieceColour colour = PieceColour::none;
  Eigen::Vector2d position{0.0, 0.0};  // table coordinates, m
  int square = -1;                     // 0..8, or -1 when not on the board
  cv::Point2d pixel;                   // the blob's centre in the image
  double visible = 1.0;                // the blob's area over a whole piece's, about
};

struct BoardReading {
  bool ok = false;
  std::string failure;  // why the image could not be read (ok false)
  std::array<PieceColour, 9> squares{};
  std::vector<PieceReading> pieces;  // every piece seen, on the board or elsewhere
  // 0..1: 1 when the four lines fit the board and every piece is whole, inside its cell and
  // alone there; lower for each doubt (see notes).
  double confidence = 0.0;
  std::vector<std::string> notes;        // doubts, in words
  int lines_found = 0;                   // of 4
  double board_fit_mm = -1.0;            // RMS distance of the fitted corners, -1 when not fitted
  std::array<cv::Point2d, 4> corners{};  // the middle square's corners in the image, when found
  std::array<double, 9> unseen{};        // of each empty square, the share not seen as table
};

// One reader per thread: read() reuses its image buffers, since a fresh 640 x 480 buffer per
// frame costs more in page faults than the reading itself (perf: 28% of the time).
class BoardReader {
 public:
  // An empty square with more than this share of it unseen is `unknown`.
  static constexpr double kUnseenShare = 0.12;

  explicit BoardReader(CameraCalibration calibration);

  BoardReading read(const cv::Mat& bgr) const;
  BoardReading read(const Image& image) const { return read(wrap(image)); }

  // `image` with what was read drawn on it: the lines, the squares' centres, each piece's
  // outline and square, the confidence and the failure or the notes.
  cv::Mat annotate(const cv::Mat& image, const BoardReading& reading) const;

  const CameraCalibration& calibration() const { return calibration_; }

 private:
  struct Line {
    cv::Point2d point, direction;  // undistorted pixels, unit direction
    bool found = false;
  };
  // `line_mask` covers line_roi_ of the image.
  std::array<Line, 4> findLines(const cv::Mat& line_mask) const;
  void findPieces(const cv::Mat& hsv, const HsvRange& range, PieceColour colour,
                  const cv::Matx33d& correction, BoardReading& reading) const;
  std::vector<std::vector<cv::Point>> withoutThinParts(const std::vector<cv::Point>& contour) const;
  double pieceArea(const cv::Point2d& pixel) const;  // of a whole piece's blob there, pixels
  void markUnseenSquares(const cv::Mat& bgr, const cv::Mat& hsv, const cv::Matx33d& correction,
                         BoardReading& reading) const;
  cv::Point2d undistort(const cv::Point2d& pixel) const;
  cv::Point2d distort(const cv::Point2d& undistorted_pixel) const;
  std::vector<cv::Point2d> undistort(const std::vector<cv::Point2d>& pixels) const;
  Eigen::Vector2d toTable(const cv::Matx33d& image_to_plane, const cv::Matx33d& correction,
                          const cv::Point2d& pixel) const;
  int squareOf(const Eigen::Vector2d& position, double* margin) const;

  CameraCalibration calibration_;
  cv::Matx33d intrinsics_;
  std::vector<double> distortion_;
  bool distorted_ = false;
  cv::Matx33d table_to_image_, image_to_table_, image_to_piece_middle_, piece_top_to_image_;
  std::array<cv::Point2d, 4> expected_line_points_, expected_line_directions_;
  std::array<Eigen::Vector2d, 4> corner_truth_;  // the middle square's corners on the table
  struct Scratch {
    cv::Mat hsv, lines, pieces;
  };
  mutable Scratch scratch_;
  cv::Rect line_roi_;  // where the board's lines can be: lines are looked for there only
  double piece_area_px_ = 0.0;
  double pixels_per_metre_ = 0.0;
};

}  // namespace manip::vision
