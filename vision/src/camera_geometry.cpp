#include "manip/vision/camera_geometry.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>

namespace manip::vision {

cv::Mat wrap(const Image& image) {
  // OpenCV's header needs a non-const pointer; the reader only reads through it.
  return cv::Mat(image.height, image.width, CV_8UC3,
                 const_cast<std::uint8_t*>(image.bgr.data()));  // NOLINT
}

Image toImage(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  Image image;
  image.width = bgr.cols;
  image.height = bgr.rows;
  image.bgr.resize(static_cast<size_t>(bgr.cols) * bgr.rows * 3);
  cv::Mat view = wrap(image);
  bgr.copyTo(view);
  return image;
}

cv::Matx33d toCv(const Eigen::Matrix3d& m) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
  return out;
}

CameraPose CameraPose::perturbed(const cv::Vec3d& turn, const cv::Vec3d& shift) const {
  cv::Matx33d extra;
  cv::Rodrigues(turn, extra);
  return {extra * rotation, extra * translation + shift};
}

CameraPose poseFromCalibration(const CameraCalibration& calibration) {
  const cv::Matx33d m = toCv(calibration.intrinsics).inv() * toCv(calibration.table_to_image);
  cv::Vec3d r1(m(0, 0), m(1, 0), m(2, 0)), r2(m(0, 1), m(1, 1), m(2, 1)),
      t(m(0, 2), m(1, 2), m(2, 2));
  double scale = 2.0 / (cv::norm(r1) + cv::norm(r2));
  if (!std::isfinite(scale))
    throw Error(calibration.file + ": 'table_to_image' does not map the table plane");
  if (t[2] * scale < 0) scale = -scale;  // the table lies in front of the camera
  r1 *= scale;
  r2 *= scale;
  t *= scale;
  // The columns of a measured homography are not quite orthonormal: take the nearest rotation.
  const cv::Vec3d r3 = r1.cross(r2);
  cv::Matx33d approx(r1[0], r2[0], r3[0], r1[1], r2[1], r3[1], r1[2], r2[2], r3[2]);
  cv::SVD svd(approx);
  CameraPose pose;
  pose.rotation = cv::Matx33d(cv::Mat(svd.u * svd.vt));
  pose.translation = t;
  if (t[2] <= 0)
    throw Error(calibration.file + ": 'table_to_image' puts the table behind the camera");
  return pose;
}

cv::Matx33d planeToImage(const cv::Matx33d& intrinsics, const CameraPose& pose, double height) {
  const cv::Matx33d& r = pose.rotation;
  const cv::Vec3d t = pose.translation + height * cv::Vec3d(r(0, 2), r(1, 2), r(2, 2));
  const cv::Matx33d rt(r(0, 0), r(0, 1), t[0], r(1, 0), r(1, 1), t[1], r(2, 0), r(2, 1), t[2]);
  return intrinsics * rt;
}

double pixelsPerMetre(const cv::Matx33d& h, const Eigen::Vector2d& point) {
  auto project = [&](double x, double y) {
    const cv::Vec3d p = h * cv::Vec3d(x, y, 1.0);
    return cv::Point2d(p[0] / p[2], p[1] / p[2]);
  };
  const double step = 0.01;
  const cv::Point2d o = project(point.x(), point.y());
  const double dx = cv::norm(project(point.x() + step, point.y()) - o);
  const double dy = cv::norm(project(point.x(), point.y() + step) - o);
  return std::sqrt(dx * dy) / step;
}

}  // namespace manip::vision
