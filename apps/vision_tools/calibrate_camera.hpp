// The steps of `manip calibrate-camera` (docs/formats.md#making-one-manip-calibrate-camera):
// the lens from chessboard images, the board's line ends in one image of the table, and the
// homography from the table to the undistorted image.
#pragma once

#include <array>
#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "manip/camera.hpp"

namespace manip::vision_tools::calibrate {

// A failure with the exit status it gives: 1 an image could not be used, 2 bad input.
class Failure : public std::runtime_error {
 public:
  Failure(int status, const std::string& what) : std::runtime_error(what), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};
[[noreturn]] inline void badInput(const std::string& what) { throw Failure(2, what); }
[[noreturn]] inline void unusable(const std::string& what) { throw Failure(1, what); }

// The camera's lens: what the chessboard images give, or an existing calibration file.
struct Lens {
  cv::Size size;
  cv::Matx33d camera = cv::Matx33d::eye();                // fx 0 cx; 0 fy cy; 0 0 1
  std::array<double, 5> distortion{0, 0, 0, 0, 0};        // k1 k2 p1 p2 k3
  std::string made_from;                                  // for the output file's header
  double rms = std::numeric_limits<double>::quiet_NaN();  // chessboard reprojection, pixels

  // Distorted pixels to undistorted ones (P = K), and back.
  std::vector<cv::Point2d> undistort(const std::vector<cv::Point2d>& pixels) const;
  std::vector<cv::Point2d> distort(const std::vector<cv::Point2d>& undistorted) const;
};

// The image files that `paths` name: files as they are, folders as their .png, .jpg, .jpeg and
// .bmp files in name order. Throws badInput naming `option` and the path that has none.
std::vector<std::string> listImages(const std::vector<std::string>& paths,
                                    const std::string& option);
// A colour image; throws badInput naming `option` and the file when it is not one.
cv::Mat readImage(const std::string& file, const std::string& option);

// OpenCV's calibrateCamera on the chessboards (`pattern` inner corners, `square` metres) found
// in `files`, with k1 k2 p1 p2 k3. Warns on stderr of each image without one.
Lens calibrateLens(const std::vector<std::string>& files, cv::Size pattern, double square);

// One board line found in the image, in undistorted pixels.
struct FoundLine {
  cv::Point2d point, direction;     // on the line; unit
  std::array<cv::Point2d, 2> ends;  // its extreme ends, in no particular order
};
// The board's four lines in `bgr`, from the line colour's mask: two pairs of roughly parallel
// lines (0 and 1, 2 and 3) that cross as a '#'. `width_ratio` is the lines' width over their
// length. Throws unusable saying what was found when that is not four such lines.
std::array<FoundLine, 4> findBoardLines(const cv::Mat& bgr, const HsvRange& colour,
                                        double width_ratio, const Lens& lens);

// The documented order of line ends: line k's first end is 2k, its second 2k + 1. Lines 0 and
// 1 run along column_direction at row offsets -0.5 and +0.5 pitch, lines 2 and 3 along
// row_direction at column offsets -0.5 and +0.5; each from -1.5 (first end) to +1.5 pitches.
std::array<cv::Point2d, 8> lineEndsOnTable(const BoardMarks& board);

// The homography from the table to undistorted pixels and how well it fits.
struct TableFit {
  cv::Matx33d table_to_image = cv::Matx33d::eye();  // H(2, 2) = 1
  std::vector<cv::Point2d> ends;  // the line ends used, distorted pixels, documented order
  double rms = 0;                 // of the ends through the homography, pixels
};
// From line ends given in distorted pixels: 8 (documented order) or 4 (each line's first end).
TableFit fitGivenEnds(const std::vector<cv::Point2d>& ends, const BoardMarks& board,
                      const Lens& lens);
// From the lines found: of the eight ways to name them, those that put the camera above the
// table, and of those the one whose squares land nearest where `prior` (a homography for an
// image of `prior_size`) puts them.
TableFit fitFoundLines(const std::array<FoundLine, 4>& lines, const BoardMarks& board,
                       const Lens& lens, const cv::Matx33d& prior, cv::Size prior_size);

// Writes the calibration file (docs/formats.md#camera-calibration-files): `header` lines as
// comments, the lens and homography, and the board, pieces and colours of `marks`. Loads it
// back with CameraCalibration::load before it replaces `file`, so that what is written is
// what the board reader will accept; throws unusable saying why when it is not.
void writeCalibration(const std::string& file, const std::vector<std::string>& header,
                      const Lens& lens, const TableFit& fit, const CameraCalibration& marks);

}  // namespace manip::vision_tools::calibrate
