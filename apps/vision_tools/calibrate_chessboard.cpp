// The lens from chessboard images: the images found, read and checked, the chessboards'
// corners found to a fraction of a pixel, and OpenCV's calibrateCamera on them.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "calibrate_camera.hpp"

namespace manip::vision_tools::calibrate {
namespace {

std::string sizeText(cv::Size size) {
  return std::to_string(size.width) + " x " + std::to_string(size.height);
}

bool isImageName(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp";
}

// The smallest distance between neighbouring corners, pixels.
double cornerSpacing(const std::vector<cv::Point2f>& corners, cv::Size pattern) {
  double spacing = std::numeric_limits<double>::infinity();
  for (int r = 0; r < pattern.height; ++r)
    for (int c = 0; c < pattern.width; ++c) {
      const cv::Point2f p = corners[r * pattern.width + c];
      if (c + 1 < pattern.width)
        spacing = std::min(spacing, cv::norm(corners[r * pattern.width + c + 1] - p));
      if (r + 1 < pattern.height)
        spacing = std::min(spacing, cv::norm(corners[(r + 1) * pattern.width + c] - p));
    }
  return spacing;
}

std::optional<std::vector<cv::Point2f>> findCorners(const cv::Mat& gray, cv::Size pattern) {
  std::vector<cv::Point2f> corners;
  if (cv::findChessboardCorners(gray, pattern, corners,
                                cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    // A window of a third of the corner spacing each way never reaches a neighbouring corner,
    // whose edges would pull the refinement towards it.
    const int half = std::clamp(static_cast<int>(cornerSpacing(corners, pattern) / 3), 2, 11);
    cv::cornerSubPix(gray, corners, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 50, 1e-4));
    return corners;
  }
  // The sector-based detector finds boards the classic one misses (blur, uneven light), and
  // its corners are already refined.
  if (cv::findChessboardCornersSB(gray, pattern, corners, cv::CALIB_CB_ACCURACY)) return corners;
  return std::nullopt;
}

}  // namespace

std::vector<cv::Point2d> Lens::undistort(const std::vector<cv::Point2d>& pixels) const {
  if (pixels.empty()) return {};
  std::vector<cv::Point2d> out;
  // More iterations than the default five: strong barrel distortion at the image's edge needs
  // them for a hundredth of a pixel.
  cv::undistortPoints(pixels, out, camera, distortion, cv::noArray(), camera,
                      cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 50, 1e-12));
  return out;
}

std::vector<cv::Point2d> Lens::distort(const std::vector<cv::Point2d>& undistorted) const {
  if (undistorted.empty()) return {};
  std::vector<cv::Point3d> rays;
  for (const cv::Point2d& p : undistorted)
    rays.emplace_back((p.x - camera(0, 2)) / camera(0, 0), (p.y - camera(1, 2)) / camera(1, 1),
                      1.0);
  std::vector<cv::Point2d> out;
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera, distortion, out);
  return out;
}

std::vector<std::string> listImages(const std::vector<std::string>& paths,
                                    const std::string& option) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code error;
    if (!fs::is_directory(path, error)) {
      if (!fs::exists(path, error)) badInput(option + ": '" + path + "' does not exist");
      files.push_back(path);
      continue;
    }
    std::vector<std::string> found;
    for (const fs::directory_entry& entry : fs::directory_iterator(path, error))
      if (entry.is_regular_file(error) && isImageName(entry.path()))
        found.push_back(entry.path().string());
    if (error) badInput(option + ": cannot list folder '" + path + "': " + error.message());
    if (found.empty())
      badInput(option + ": folder '" + path + "' has no .png, .jpg, .jpeg or .bmp images");
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

cv::Mat readImage(const std::string& file, const std::string& option) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error))
    badInput(option + ": '" + file + "' is not a file");
  if (!std::ifstream(file)) badInput(option + ": cannot read '" + file + "'");
  // haveImageReader looks at the file's signature, so that a file which is not an image is
  // refused as such (imread only returns an empty matrix).
  cv::Mat image;
  if (cv::haveImageReader(file)) image = cv::imread(file, cv::IMREAD_COLOR);
  if (image.empty()) badInput(option + ": '" + file + "' is not an image that OpenCV can read");
  return image;
}

Lens calibrateLens(const std::vector<std::string>& files, cv::Size pattern, double square) {
  // Every image read and its size checked before any is searched: bad input is reported
  // before the slower search, and whatever image it is in.
  std::vector<cv::Mat> grays;
  for (const std::string& file : files) {
    cv::Mat gray;
    cv::cvtColor(readImage(file, "--chessboard"), gray, cv::COLOR_BGR2GRAY);
    if (!grays.empty() && gray.size() != grays.front().size())
      badInput("--chessboard: '" + file + "' is " + sizeText(gray.size()) + " pixels, but '" +
               files.front() + "' is " + sizeText(grays.front().size()) +
               ": all the images must be of one size");
    grays.push_back(gray);
  }
  std::vector<std::vector<cv::Point2f>> image_points;
  for (size_t i = 0; i < files.size(); ++i) {
    if (auto corners = findCorners(grays[i], pattern))
      image_points.push_back(std::move(*corners));
    else
      std::cerr << "warning: no " << pattern.width << "x" << pattern.height
                << " chessboard found in '" << files[i] << "'; it is left out\n";
  }
  const std::string pattern_text =
      std::to_string(pattern.width) + "x" + std::to_string(pattern.height);
  if (image_points.size() < 3)
    unusable("--chessboard: a " + pattern_text + " chessboard was found in " +
             std::to_string(image_points.size()) + " of " + std::to_string(files.size()) +
             " images; calibration needs at least 3");

  std::vector<cv::Point3f> board;
  for (int r = 0; r < pattern.height; ++r)
    for (int c = 0; c < pattern.width; ++c)
      board.emplace_back(static_cast<float>(c * square), static_cast<float>(r * square), 0.0f);
  const std::vector<std::vector<cv::Point3f>> object_points(image_points.size(), board);
  Lens lens;
  lens.size = grays.front().size();
  cv::Mat camera, distortion;
  std::vector<cv::Mat> rotations, translations;
  lens.rms = cv::calibrateCamera(
      object_points, image_points, lens.size, camera, distortion, rotations, translations, 0,
      cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 100, 1e-12));
  camera.convertTo(camera, CV_64F);
  lens.camera = cv::Matx33d(camera);
  for (int k = 0; k < 5; ++k) lens.distortion[k] = distortion.at<double>(k);
  lens.made_from = "OpenCV calibrateCamera on the " + pattern_text + " chessboard (" +
                   cv::format("%g", square) + " m squares) found in " +
                   std::to_string(image_points.size()) + " of " + std::to_string(files.size()) +
                   " images";
  return lens;
}

}  // namespace manip::vision_tools::calibrate
