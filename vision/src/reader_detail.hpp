// What the board reader's steps share (board_reader.cpp, board_lines.cpp, board_pieces.cpp).
#pragma once

#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "manip/camera.hpp"

namespace manip::vision::detail {

inline cv::Point2d apply(const cv::Matx33d& h, const cv::Point2d& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

inline void colourMask(const cv::Mat& hsv, const HsvRange& range, cv::Mat& mask) {
  const auto& lo = range.low;
  const auto& hi = range.high;
  if (lo[0] <= hi[0]) {
    cv::inRange(hsv, cv::Scalar(lo[0], lo[1], lo[2]), cv::Scalar(hi[0], hi[1], hi[2]), mask);
    return;
  }
  cv::Mat upper;  // a hue range through 0 (reds): two boxes
  cv::inRange(hsv, cv::Scalar(lo[0], lo[1], lo[2]), cv::Scalar(179, hi[1], hi[2]), mask);
  cv::inRange(hsv, cv::Scalar(0, lo[1], lo[2]), cv::Scalar(hi[0], hi[1], hi[2]), upper);
  mask |= upper;
}

inline std::string format(const char* pattern, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace manip::vision::detail
