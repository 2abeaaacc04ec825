// What tests/test_second_renderer.cpp works with: one renderer of each view; the camera's pose
// recovered from a calibration alone, to project points with OpenCV independently of the
// renderer's own camera model.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "manip/second_renderer/second_renderer.hpp"

namespace manip::second_renderer {

inline const SecondRenderer& renderer(View view) {
  static const SecondRenderer above(View::above), mast(View::mast);
  return view == View::above ? above : mast;
}

inline std::string viewName(View view) { return view == View::above ? "above" : "mast"; }

// How GoogleTest names a view in its messages.
inline void PrintTo(View view, std::ostream* out) { *out << viewName(view); }

// The camera's pose recovered from the calibration alone: K^-1 H = s [r1 r2 t].
struct Pose {
  cv::Mat rvec, tvec, camera_matrix, distortion;
};

inline Pose poseOf(const CameraCalibration& c) {
  const Eigen::Matrix3d m = c.intrinsics.inverse() * c.table_to_image;
  double s = 1.0 / m.col(0).norm();
  if ((s * m.col(2)).z() < 0) s = -s;
  Eigen::Matrix3d r;
  r.col(0) = s * m.col(0);
  r.col(1) = s * m.col(1);
  r.col(2) = r.col(0).cross(r.col(1));
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  r = svd.matrixU() * svd.matrixV().transpose();
  Pose p;
  cv::Mat rot(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rot.at<double>(i, j) = r(i, j);
  cv::Rodrigues(rot, p.rvec);
  const Eigen::Vector3d t = s * m.col(2);
  p.tvec = (cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z());
  p.camera_matrix = cv::Mat(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.camera_matrix.at<double>(i, j) = c.intrinsics(i, j);
  p.distortion = cv::Mat(1, 5, CV_64F, const_cast<double*>(c.distortion.data())).clone();
  return p;
}

inline cv::Point2d projected(const Pose& pose, const Eigen::Vector3d& world) {
  std::vector<cv::Point3d> in{{world.x(), world.y(), world.z()}};
  std::vector<cv::Point2d> out;
  cv::projectPoints(in, pose.rvec, pose.tvec, pose.camera_matrix, pose.distortion, out);
  return out[0];
}

inline bool inImage(const cv::Point2d& p, int margin = 0) {
  return p.x >= margin && p.y >= margin && p.x < 640 - margin && p.y < 480 - margin;
}

inline Surface surfaceAt(const Frame& f, const cv::Point2d& p) {
  return Surface(f.surface.at<std::uint8_t>(int(std::lround(p.y)), int(std::lround(p.x))));
}

inline cv::Vec3b hsvAt(const Frame& f, const cv::Point2d& p) {
  cv::Mat bgr(1, 1, CV_8UC3, f.bgr.at<cv::Vec3b>(int(std::lround(p.y)), int(std::lround(p.x)))),
      hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  return hsv.at<cv::Vec3b>(0, 0);
}

inline bool inRange(const cv::Vec3b& hsv, const HsvRange& r) {
  const bool hue = r.low[0] <= r.high[0] ? hsv[0] >= r.low[0] && hsv[0] <= r.high[0]
                                         : hsv[0] >= r.low[0] || hsv[0] <= r.high[0];
  return hue && hsv[1] >= r.low[1] && hsv[1] <= r.high[1] && hsv[2] >= r.low[2] &&
         hsv[2] <= r.high[2];
}

}  // namespace manip::second_renderer
