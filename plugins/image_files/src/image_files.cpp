// Role `camera`: a folder of images played as a camera, one image a frame in name order. A game
// or a test runs on recorded frames (the tic-tac-toe game's --record writes them, NAME.frameNNN
// .png), or on photos of a real table, with the calibration of the camera that took them. The
// folder is listed once, in the constructor: an empty or missing folder is a config error at
// start-up; an image that cannot be decoded, or of another size, is an error at its frame.
#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "manip/camera.hpp"
#include "manip/vision/camera_geometry.hpp"
#include "manip/vision/image_files.hpp"

namespace manip::image_files {
namespace {

namespace fs = std::filesystem;

class ImageFiles : public Camera {
 public:
  explicit ImageFiles(PluginContext& context) {
    PluginParams& p = context.params;
    const std::string folder = p.text("folder", "");
    const std::string file = p.text("calibration", "");
    const std::string pattern = p.text("pattern", "");
    loop_ = p.flag("loop", false);
    if (folder.empty()) p.fail("folder", "missing required parameter 'folder' (of images)");
    if (file.empty()) p.fail("calibration", "missing required parameter 'calibration' (a file)");
    calibration_ = CameraCalibration::load(p.resolvePath(file));
    folder_ = p.resolvePath(folder);
    std::error_code error;
    if (!fs::is_directory(folder_, error)) p.fail("folder", "'" + folder_ + "' is not a folder");
    for (const auto& entry : fs::directory_iterator(folder_, error)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && vision::isImageFile(entry.path()) &&
          name.find(pattern) != std::string::npos)
        files_.push_back(entry.path().string());
    }
    std::sort(files_.begin(), files_.end());
    if (files_.empty())
      p.fail("folder", "'" + folder_ + "' has no image files" +
                           (pattern.empty() ? "" : " with '" + pattern + "' in their names") +
                           " (.png, .jpg, .jpeg, .bmp, .ppm, .tif, .tiff, .webp)");
  }

  Image capture() override {
    if (next_ == files_.size()) {
      if (!loop_)
        throw Error("image_files: all " + std::to_string(files_.size()) + " images of '" + folder_ +
                    "' have been played (set 'loop: true' to start again)");
      next_ = 0;
    }
    const std::string& file = files_[next_++];
    const cv::Mat frame = cv::imread(file, cv::IMREAD_COLOR);
    if (frame.empty()) throw Error("image_files: '" + file + "' is not an image OpenCV decodes");
    if (frame.cols != calibration_.width || frame.rows != calibration_.height)
      throw Error("image_files: '" + file + "' is " + std::to_string(frame.cols) + " x " +
                  std::to_string(frame.rows) + " pixels but the calibration (" + calibration_.file +
                  ") is for " + std::to_string(calibration_.width) + " x " +
                  std::to_string(calibration_.height));
    return vision::toImage(frame);
  }

  const CameraCalibration& calibration() const override { return calibration_; }

 private:
  CameraCalibration calibration_;
  std::string folder_;
  std::vector<std::string> files_;
  size_t next_ = 0;
  bool loop_ = false;
};

}  // namespace
}  // namespace manip::image_files

MANIP_PLUGIN(manip::Camera, "image_files", manip::image_files::ImageFiles)
