// The camera model shared by the renderer and the reader: OpenCV views of the framework's plain
// Image and calibration, and the camera's pose recovered from its table homography.
//
// A homography from the table plane is K [r1 r2 t] up to scale (r1, r2 the rotation's first
// columns, t the translation): the calibration file gives K and the homography, so the pose
// follows, and with it the homography of any plane parallel to the table (the pieces' tops).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "manip/camera.hpp"

namespace manip::vision {

// A view of `image` without copying; the Image must outlive it.
cv::Mat wrap(const Image& image);
Image toImage(const cv::Mat& bgr);

cv::Matx33d toCv(const Eigen::Matrix3d& m);

// Where the camera is: a point X on the table or above it is at R X + t in camera coordinates.
struct CameraPose {
  cv::Matx33d rotation = cv::Matx33d::eye();
  cv::Vec3d translation{0.0, 0.0, 1.0};

  // The same pose turned by the rotation vector `turn` (rad, in the camera frame) and moved by
  // `shift` (m, in the camera frame): a camera that sits not quite where it was calibrated.
  CameraPose perturbed(const cv::Vec3d& turn, const cv::Vec3d& shift) const;
};

// The pose from the calibration's intrinsics and table homography. Throws Error when the
// homography is not that of a plane in front of the camera.
CameraPose poseFromCalibration(const CameraCalibration& calibration);

// The homography from the plane z = `height` (table coordinates, metres) to undistorted pixels.
cv::Matx33d planeToImage(const cv::Matx33d& intrinsics, const CameraPose& pose, double height);

// Pixels per metre on the table near `point`, from the homography's local scale.
double pixelsPerMetre(const cv::Matx33d& table_to_image, const Eigen::Vector2d& point);

}  // namespace manip::vision
