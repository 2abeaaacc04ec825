// Role `camera`: a real USB camera through OpenCV's VideoCapture on Video4Linux2, with the
// calibration file that says how its image maps to the table. The device is opened once, in
// the constructor, so a missing or wrong device is a config error at start-up rather than a
// failure in the middle of a game. A frame read waits at most the V4L2 back-end's own select
// timeout (10 s); a frame of another size than the calibration's is refused.
#include <filesystem>
#include <opencv2/videoio.hpp>
#include <string>

#include "manip/camera.hpp"
#include "manip/vision/camera_geometry.hpp"

namespace manip::v4l2_camera {
namespace {

constexpr long kMaxPixels = 4096L * 2160L;

class V4l2Camera : public Camera {
 public:
  explicit V4l2Camera(PluginContext& context) {
    PluginParams& p = context.params;
    device_ = p.text("device", "/dev/video0");
    const std::string file = p.text("calibration", "");
    const int warm_up = p.integer("warm_up_frames", 5);
    if (file.empty()) p.fail("calibration", "missing required parameter 'calibration' (a file)");
    if (warm_up < 0 || warm_up > 100) p.fail("warm_up_frames", "'warm_up_frames' must be 0..100");
    calibration_ = CameraCalibration::load(p.resolvePath(file));
    // A frame, its copy as an Image and the board reader's planes are a few bytes a pixel each.
    const long pixels = static_cast<long>(calibration_.width) * calibration_.height;
    if (pixels > kMaxPixels)
      p.fail("calibration", "the calibration's image is " + std::to_string(calibration_.width) +
                                " x " + std::to_string(calibration_.height) +
                                " pixels; v4l2_camera takes at most " + std::to_string(kMaxPixels) +
                                " pixels (4096 x 2160, the largest USB cameras' frames)");
    // Checked before OpenCV sees it: VideoCapture on a missing path only logs a warning.
    std::error_code ec;
    if (!std::filesystem::exists(device_, ec))
      p.fail("device", "no camera at '" + device_ +
                           "' (no such device): is it plugged in? 'v4l2-ctl --list-devices' "
                           "lists the cameras");
    if (!capture_.open(device_, cv::CAP_V4L2) || !capture_.isOpened())
      p.fail("device", "'" + device_ +
                           "' cannot be opened as a V4L2 camera (not a video "
                           "capture device, or busy)");
    capture_.set(cv::CAP_PROP_FRAME_WIDTH, calibration_.width);
    capture_.set(cv::CAP_PROP_FRAME_HEIGHT, calibration_.height);
    // The first frames of many cameras are dark while the exposure settles. A read that fails
    // ends the warm-up: each would wait the back-end's 10 s, and capture() says what is wrong.
    cv::Mat frame;
    for (int k = 0; k < warm_up && capture_.read(frame); ++k) {
    }
  }

  Image capture() override {
    cv::Mat frame;
    if (!capture_.read(frame) || frame.empty())
      throw Error("v4l2_camera: no frame from '" + device_ +
                  "' (unplugged, or the read timed out)");
    if (frame.cols != calibration_.width || frame.rows != calibration_.height)
      throw Error("v4l2_camera: '" + device_ + "' gives " + std::to_string(frame.cols) + " x " +
                  std::to_string(frame.rows) + " frames but the calibration (" + calibration_.file +
                  ") is for " + std::to_string(calibration_.width) + " x " +
                  std::to_string(calibration_.height));
    if (frame.type() != CV_8UC3)
      throw Error("v4l2_camera: '" + device_ + "' gives no colour frames");
    return vision::toImage(frame);
  }

  const CameraCalibration& calibration() const override { return calibration_; }

 private:
  std::string device_;
  CameraCalibration calibration_;
  cv::VideoCapture capture_;
};

}  // namespace
}  // namespace manip::v4l2_camera

MANIP_PLUGIN(manip::Camera, "v4l2_camera", manip::v4l2_camera::V4l2Camera)
