// Step 1 of the board reader: the four board lines from the line-colour mask (board_reader.hpp).
// Segments come from HoughLinesP; each expected line takes the segments that lie along it
// (direction within 6 deg, both ends within a third of a square of where the calibration puts
// it), and its position is then fitted to the mask pixels along those segments, so the line
// is located to a fraction of a pixel however the Hough transform split it. A least-squares fit:
// the band already leaves out what is not the line, and a Huber fit took 6.7 ms of a 10 ms
// read for no better accuracy (manip-vision-bench, 200 frames: max error 3.5 mm Huber, 3.1 L2).
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "manip/vision/board_reader.hpp"

namespace manip::vision {
namespace {

cv::Point2d normalOf(const cv::Point2d& direction) { return {-direction.y, direction.x}; }

}  // namespace

std::array<BoardReader::Line, 4> BoardReader::findLines(const cv::Mat& line_mask) const {
  const double pitch_px = calibration_.board.pitch * pixels_per_metre_;
  const double width_px = calibration_.board.line_width * pixels_per_metre_;
  std::vector<cv::Vec4i> found;
  cv::HoughLinesP(line_mask, found, 1, CV_PI / 180, std::max(10, cvRound(0.4 * pitch_px)),
                  0.5 * pitch_px, 0.25 * pitch_px);
  std::vector<cv::Point2d> ends;
  const cv::Point2d offset = line_roi_.tl();
  for (const cv::Vec4i& s : found) {
    ends.emplace_back(cv::Point2d(s[0], s[1]) + offset);
    ends.emplace_back(cv::Point2d(s[2], s[3]) + offset);
  }
  ends = undistort(ends);
  std::vector<cv::Point> mask_points;
  cv::findNonZero(line_mask, mask_points);
  std::vector<cv::Point2d> pixels;
  pixels.reserve(mask_points.size());
  for (const cv::Point& p : mask_points) pixels.push_back(cv::Point2d(p) + offset);
  pixels = undistort(pixels);

  const double gate = pitch_px / 3, cos_gate = std::cos(6.0 * M_PI / 180.0);
  std::array<Line, 4> lines;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d p0 = expected_line_points_[k], d0 = expected_line_directions_[k];
    const cv::Point2d n0 = normalOf(d0);
    std::vector<cv::Point2d> along;
    for (size_t s = 0; s + 1 < ends.size(); s += 2) {
      const cv::Point2d a = ends[s], b = ends[s + 1];
      const double length = cv::norm(b - a);
      if (length < 1e-9 || std::abs((b - a).dot(d0)) / length < cos_gate) continue;
      if (std::abs(n0.dot(a - p0)) > gate || std::abs(n0.dot(b - p0)) > gate) continue;
      if (std::abs(d0.dot(a - p0)) > 1.7 * pitch_px || std::abs(d0.dot(b - p0)) > 1.7 * pitch_px)
        continue;
      along.push_back(a);
      along.push_back(b);
    }
    if (along.empty()) continue;
    cv::Vec4d rough;
    cv::fitLine(along, rough, cv::DIST_L2, 0, 0.01, 0.01);
    const cv::Point2d d(rough[0], rough[1]), p(rough[2], rough[3]), n = normalOf(d);
    // The mask pixels of this line: within its half width (and the blur) of the rough line,
    // and along the board's extent only, so that a line-coloured thing beyond it is left out.
    std::vector<cv::Point2d> band;
    for (const cv::Point2d& q : pixels)
      if (std::abs(n.dot(q - p)) <= width_px / 2 + 2.5 &&
          std::abs(d0.dot(q - p0)) <= 1.6 * pitch_px)
        band.push_back(q);
    Line& line = lines[k];
    line.found = true;
    if (band.size() < 10) {
      line.point = p;
      line.direction = d;
      continue;
    }
    cv::Vec4d fine;
    cv::fitLine(band, fine, cv::DIST_L2, 0, 0.01, 0.01);
    line.direction = {fine[0], fine[1]};
    line.point = {fine[2], fine[3]};
  }
  return lines;
}

}  // namespace manip::vision
