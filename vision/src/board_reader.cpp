#include "manip/vision/board_reader.hpp"

#include "reader_detail.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace manip::vision {
namespace {

using detail::apply;
using detail::colourMask;
using detail::format;

cv::Point2d toPoint(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

// Where two lines (point, unit direction) cross; false when they are nearly parallel.
bool intersect(const cv::Point2d& p, const cv::Point2d& d, const cv::Point2d& q,
               const cv::Point2d& e, cv::Point2d& out) {
  const double det = d.x * e.y - d.y * e.x;
  if (std::abs(det) < 1e-6) return false;
  const double s = ((q.x - p.x) * e.y - (q.y - p.y) * e.x) / det;
  out = p + s * d;
  return true;
}

// The rigid motion that turns by `turn` and then shifts `from` onto `to` in least squares.
cv::Matx33d fitRigid(const std::array<Eigen::Vector2d, 4>& from,
                     const std::array<Eigen::Vector2d, 4>& to, double turn) {
  const Eigen::Rotation2Dd rotation(turn);
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  for (size_t k = 0; k < from.size(); ++k) shift += (to[k] - rotation * from[k]) / 4.0;
  const Eigen::Matrix2d r = rotation.toRotationMatrix();
  return {r(0, 0), r(0, 1), shift.x(), r(1, 0), r(1, 1), shift.y(), 0, 0, 1};
}

}  // namespace

const char* toString(PieceColour colour) {
  switch (colour) {
    case PieceColour::blue:
      return "blue";
    case PieceColour::green:
      return "green";
    case PieceColour::unknown:
      return "unknown";
    case PieceColour::none:
      break;
  }
  return "none";
}

BoardReader::BoardReader(CameraCalibration calibration)
    : calibration_(std::move(calibration)),
      intrinsics_(toCv(calibration_.intrinsics)),
      distortion_(calibration_.distortion.begin(), calibration_.distortion.end()) {
  for (double k : distortion_) distorted_ |= k != 0.0;
  const CameraPose pose = poseFromCalibration(calibration_);
  table_to_image_ = toCv(calibration_.table_to_image);
  image_to_table_ = table_to_image_.inv();
  image_to_piece_middle_ = planeToImage(intrinsics_, pose, calibration_.piece_height / 2).inv();
  piece_top_to_image_ = planeToImage(intrinsics_, pose, calibration_.piece_height);
  const BoardMarks& b = calibration_.board;
  pixels_per_metre_ = pixelsPerMetre(table_to_image_, b.centre);
  // Lines 0 and 1 run along the columns between the rows, 2 and 3 along the rows.
  for (int k = 0; k < 4; ++k) {
    const double side = k % 2 == 0 ? -0.5 : 0.5;
    const Eigen::Vector2d middle =
        b.centre + side * b.pitch * (k < 2 ? b.row_direction : b.column_direction);
    const Eigen::Vector2d along = k < 2 ? b.column_direction : b.row_direction;
    const cv::Point2d a = apply(table_to_image_, toPoint(middle));
    const cv::Point2d z = apply(table_to_image_, toPoint(middle + b.pitch * along));
    expected_line_points_[k] = a;
    expected_line_directions_[k] = (z - a) / cv::norm(z - a);
  }
  // The board's extent and a square more each way: room for a camera somewhat off its pose.
  std::vector<cv::Point2f> reach;
  for (int corner = 0; corner < 4; ++corner) {
    const Eigen::Vector2d p = b.centre + 2.5 * b.pitch *
                                             ((corner & 1 ? 1 : -1) * b.column_direction +
                                              (corner & 2 ? 1 : -1) * b.row_direction);
    reach.push_back(apply(table_to_image_, toPoint(p)));
  }
  line_roi_ = cv::boundingRect(reach) & cv::Rect(0, 0, calibration_.width, calibration_.height);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      corner_truth_[2 * i + j] = b.centre + (i - 0.5) * b.pitch * b.row_direction +
                                 (j - 0.5) * b.pitch * b.column_direction;
  const double r = calibration_.piece_radius * pixels_per_metre_;
  piece_area_px_ = M_PI * r * r;
}

cv::Point2d BoardReader::undistort(const cv::Point2d& pixel) const {
  if (!distorted_) return pixel;
  return undistort(std::vector<cv::Point2d>{pixel}).front();
}

std::vector<cv::Point2d> BoardReader::undistort(const std::vector<cv::Point2d>& pixels) const {
  if (!distorted_ || pixels.empty()) return pixels;
  std::vector<cv::Point2d> out;
  cv::undistortPoints(pixels, out, intrinsics_, distortion_, cv::noArray(), intrinsics_);
  return out;
}

Eigen::Vector2d BoardReader::toTable(const cv::Matx33d& image_to_plane,
                                     const cv::Matx33d& correction,
                                     const cv::Point2d& pixel) const {
  const cv::Point2d p = apply(correction, apply(image_to_plane, undistort(pixel)));
  return {p.x, p.y};
}

int BoardReader::squareOf(const Eigen::Vector2d& position, double* margin) const {
  const BoardMarks& b = calibration_.board;
  const Eigen::Vector2d rel = (position - b.centre) / b.pitch;
  const double col = rel.dot(b.column_direction), row = rel.dot(b.row_direction);
  auto border = [](double c) {  // distance to the nearest cell border, in squares
    return std::abs(std::abs(c - std::round(c)) - 0.5);
  };
  *margin = std::min(border(col), border(row));
  if (std::abs(col) > 1.5 || std::abs(row) > 1.5) {
    // Off the board: only the outer border matters, and only when the piece is near it.
    *margin = std::max(std::abs(col), std::abs(row)) - 1.5;
    return -1;
  }
  return 3 * (static_cast<int>(std::round(row)) + 1) + static_cast<int>(std::round(col)) + 1;
}

BoardReading BoardReader::read(const cv::Mat& bgr) const {
  BoardReading reading;
  reading.squares.fill(PieceColour::none);
  auto fail = [&](std::string why) {
    reading.ok = false;
    reading.failure = std::move(why);
    reading.confidence = 0.0;
    return reading;
  };
  if (bgr.empty()) return fail("the image is empty (no pixels)");
  if (bgr.type() != CV_8UC3)
    return fail("the image has " + std::to_string(bgr.channels()) + " channels of depth " +
                std::to_string(bgr.depth()) + "; expected 8-bit blue-green-red");
  if (bgr.cols != calibration_.width || bgr.rows != calibration_.height)
    return fail("the image is " + std::to_string(bgr.cols) + " x " + std::to_string(bgr.rows) +
                " pixels but the calibration (" + calibration_.file + ") is for " +
                std::to_string(calibration_.width) + " x " + std::to_string(calibration_.height));
  cv::Scalar mean, deviation;
  cv::meanStdDev(bgr, mean, deviation);
  const double spread = std::max({deviation[0], deviation[1], deviation[2]});
  if (spread < 4.0)
    return fail(
        format("the image is blank: uniform (brightness %.0f, standard deviation %.1f "
               "grey levels): is the lens covered or the camera not exposing?",
               (mean[0] + mean[1] + mean[2]) / 3, spread));

  cv::Mat& hsv = scratch_.hsv;
  cv::Mat& line_mask = scratch_.lines;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  colourMask(hsv(line_roi_), calibration_.lines, line_mask);
  const std::array<Line, 4> lines = findLines(line_mask);
  for (const Line& line : lines) reading.lines_found += line.found;
  if (reading.lines_found == 0)
    return fail(
        "no board lines found: nothing of the lines' colour lies where the calibration "
        "expects the board (" +
        std::to_string(cv::countNonZero(line_mask)) + " pixels of that colour in the image)");

  // The correction from the calibration's table to the board's, from the middle square's corners.
  cv::Matx33d correction = cv::Matx33d::eye();
  double board_confidence = 0.5;
  if (reading.lines_found == 4) {
    std::array<Eigen::Vector2d, 4> seen;
    bool crossed = true;
    for (int k = 0; k < 4; ++k) {
      cv::Point2d corner;
      crossed &= intersect(lines[k / 2].point, lines[k / 2].direction, lines[2 + k % 2].point,
                           lines[2 + k % 2].direction, corner);
      reading.corners[k] = corner;
      const cv::Point2d on_table = apply(image_to_table_, corner);
      seen[k] = {on_table.x, on_table.y};
    }
    // The turn from the lines' directions, each measured along its whole length (far better than
    // from corners a square apart); the shift from the corners. No scale: the corners are too
    // close together to measure one that would help pieces half a metre away.
    double turn = 0;
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d a = apply(image_to_table_, lines[k].point - 20 * lines[k].direction);
      const cv::Point2d z = apply(image_to_table_, lines[k].point + 20 * lines[k].direction);
      const Eigen::Vector2d along(z.x - a.x, z.y - a.y);
      const Eigen::Vector2d& truth =
          k < 2 ? calibration_.board.column_direction : calibration_.board.row_direction;
      double angle = std::atan2(along.x() * truth.y() - along.y() * truth.x(), along.dot(truth));
      if (angle > M_PI / 2) angle -= M_PI;  // a line has no sense of direction
      if (angle < -M_PI / 2) angle += M_PI;
      turn += angle / 4;
    }
    const cv::Matx33d s = fitRigid(seen, corner_truth_, turn);
    double squares = 0;
    Eigen::Vector2d shift = Eigen::Vector2d::Zero();
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d fitted = apply(s, toPoint(seen[k]));
      squares += (Eigen::Vector2d(fitted.x, fitted.y) - corner_truth_[k]).squaredNorm() / 4;
      shift += (corner_truth_[k] - seen[k]) / 4;
    }
    reading.board_fit_mm = std::sqrt(squares) * 1e3;
    const double shift_mm = shift.norm() * 1e3;
    if (!crossed || reading.board_fit_mm > 2.5) {
      reading.notes.push_back(format(
          "the four lines do not make the board's middle square (corners %.1f mm off a square): "
          "squares from the calibration alone",
          reading.board_fit_mm));
    } else if (shift_mm > 25.0) {
      reading.notes.push_back(
          format("the board is %.0f mm from where the calibration expects it: "
                 "squares from the calibration alone; recalibrate the camera",
                 shift_mm));
    } else {
      correction = s;
      board_confidence = 1.0;
    }
  } else {
    reading.notes.push_back("found " + std::to_string(reading.lines_found) +
                            " of the 4 board lines: squares from the calibration alone");
  }

  reading.confidence = board_confidence;
  findPieces(hsv, calibration_.blue, PieceColour::blue, correction, reading);
  findPieces(hsv, calibration_.green, PieceColour::green, correction, reading);

  // Each square holds at most one piece; a second one there is a doubt, and the nearer wins.
  std::array<double, 9> best;
  best.fill(1e9);
  for (const PieceReading& piece : reading.pieces) {
    if (piece.square < 0) continue;
    const double d = (piece.position - calibration_.board.square(piece.square)).norm();
    if (reading.squares[piece.square] != PieceColour::none) {
      reading.notes.push_back("two pieces on square " + std::to_string(piece.square));
      reading.confidence = std::min(reading.confidence, 0.3);
    }
    if (d < best[piece.square]) {
      best[piece.square] = d;
      reading.squares[piece.square] = piece.colour;
    }
  }
  markUnseenSquares(bgr, hsv, correction, reading);
  reading.ok = true;
  return reading;
}

}  // namespace manip::vision
