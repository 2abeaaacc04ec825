// Role `camera`: renders the simulator's table through the calibrated camera (vision's
// TableRenderer): the board's lines, every simulated object as a piece in its colour (by name:
// "blue...", "green...", anything else grey), the arm's links and the mast where they hide what
// is below them, and fixed clutter outside the arm's reach. Each frame draws its own lighting,
// glare, blur, noise and a small camera pose error from the plugin's seed, so a game meets
// what a real camera would give it, and the same seed gives the same frames.
#include <cstdio>
#include <random>
#include <string>
#include <utility>

#include "manip/actuator.hpp"
#include "manip/arm_model.hpp"
#include "manip/camera.hpp"
#include "manip/vision/table_renderer.hpp"

namespace manip::sim_camera {
namespace {

using vision::Box;
using vision::Cylinder;

constexpr long kMaxPixels = 2048L * 2048L;
constexpr double kMaxBlur = 10.0;  // pixels of sigma

class SimCamera : public Camera {
 public:
  explicit SimCamera(PluginContext& context) : arm_(context.arm) {
    PluginParams& p = context.params;
    const std::string file = p.text("calibration", "");
    if (file.empty()) p.fail("calibration", "missing required parameter 'calibration' (a file)");
    const unsigned seed = static_cast<unsigned>(p.integer("seed", 1));
    limits_.gain = p.number("lighting", limits_.gain);
    limits_.cast = p.number("colour_cast", limits_.cast);
    limits_.gradient = p.number("gradient", limits_.gradient);
    limits_.glare_spots = p.integer("glare_spots", limits_.glare_spots);
    limits_.glare_strength = p.number("glare_strength", limits_.glare_strength);
    limits_.blur_sigma = p.number("blur", limits_.blur_sigma);
    limits_.noise_sigma = p.number("noise", limits_.noise_sigma);
    limits_.camera_shift = p.number("pose_error", limits_.camera_shift);
    const double pose_error_deg = p.number("pose_error_deg", limits_.camera_turn * 180 / M_PI);
    limits_.camera_turn = pose_error_deg * M_PI / 180;
    const int distractors = p.integer("distractors", 3);
    checkVariation(p, pose_error_deg);
    if (distractors < 0 || distractors > 20) p.fail("distractors", "'distractors' must be 0..20");
    if (!arm_) throw Error("sim_camera needs an arm_model");
    if (!context.actuator || !context.actuator->observer())
      throw Error(
          "sim_camera renders the simulator's table: the config's actuator must observe "
          "the objects (plugin 'sim')");
    actuator_ = context.actuator;
    CameraCalibration calibration = CameraCalibration::load(p.resolvePath(file));
    checkImageSize(p, calibration);
    renderer_ = std::make_unique<vision::TableRenderer>(std::move(calibration));
    rng_.seed(seed);

    // Clutter stays where it was put, beyond the arm's reach, so that nothing pushes into it.
    const CameraCalibration& c = renderer_->calibration();
    const cv::Matx33d image_to_table = vision::toCv(c.table_to_image).inv();
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const cv::Point2d corner : {cv::Point2d(0, 0), cv::Point2d(c.width, 0),
                                     cv::Point2d(0, c.height), cv::Point2d(c.width, c.height)}) {
      const cv::Vec3d t = image_to_table * cv::Vec3d(corner.x, corner.y, 1.0);
      x0 = std::min(x0, t[0] / t[2]), x1 = std::max(x1, t[0] / t[2]);
      y0 = std::min(y0, t[1] / t[2]), y1 = std::max(y1, t[1] / t[2]);
    }
    vision::addDistractors(rng_, distractors, {x0, y0, x1, y1}, {{Eigen::Vector2d::Zero(), 0.52}},
                           clutter_);
  }

  Image capture() override {
    const CameraCalibration& c = renderer_->calibration();
    vision::TableScene scene = clutter_;
    for (const ObjectState& object : actuator_->observer()->observeObjects()) {
      const bool blue = object.name.rfind("blue", 0) == 0,
                 green = object.name.rfind("green", 0) == 0;
      scene.cylinders.push_back({{object.pose.x, object.pose.y},
                                 c.piece_radius,
                                 c.piece_height,
                                 blue    ? vision::palette::blue
                                 : green ? vision::palette::green
                                         : cv::Scalar(150, 150, 150)});
    }
    arm_->linkFrames(actuator_->jointState(), frames_);
    const auto& links = arm_->links();
    for (size_t link = 0; link < links.size(); ++link)
      for (const CollisionBody& body : links[link].bodies) {
        Box box;
        box.pose = frames_[link] * body.origin;
        box.size = body.shape.kind == Shape::Kind::box
                       ? body.shape.box_size
                       : Eigen::Vector3d(2 * body.shape.radius, 2 * body.shape.radius,
                                         std::max(body.shape.height, 2 * body.shape.radius));
        box.colour = link == 0 ? vision::palette::mast : vision::palette::arm;
        scene.boxes.push_back(box);
      }
    const vision::Variation variation = vision::randomVariation(rng_, limits_, c.width, c.height);
    return vision::toImage(renderer_->render(scene, variation));
  }

  const CameraCalibration& calibration() const override { return renderer_->calibration(); }

 private:
  // Every frame draws its variation within these: past them the image is no longer a view of
  // the table (a gain or a gradient through 0, the camera off the table), and the blur's kernel
  // grows with its sigma, a minute a frame at a sigma of a few hundred pixels.
  void checkVariation(PluginParams& p, double pose_error_deg) const {
    // Not PluginParams::requireRange: these bounds have no low, only "not negative" said apart,
    // and their messages read "must be at most HIGH" with %g values.
    auto within = [&](const char* key, double value, double high, const char* unit) {
      if (value < 0.0) p.fail(key, std::string("'") + key + "' must not be negative");
      if (value > high)
        p.fail(key, std::string("'") + key + "' must be at most " + shown(high) + unit + " (got " +
                        shown(value) + ")");
    };
    // Gains of 1 +- these, and a brightness of 1 +- the gradient at the image's corners.
    auto under = [&](const char* key, double value) {
      if (value < 0.0) p.fail(key, std::string("'") + key + "' must not be negative");
      if (value >= 0.9)
        p.fail(key,
               std::string("'") + key + "' must be under 0.9 (1 +- it; got " + shown(value) + ")");
    };
    under("lighting", limits_.gain);
    under("colour_cast", limits_.cast);
    under("gradient", limits_.gradient);
    within("glare_strength", limits_.glare_strength, 1.0, "");
    if (limits_.glare_spots < 0 || limits_.glare_spots > 10)
      p.fail("glare_spots", "'glare_spots' must be 0..10");
    within("blur", limits_.blur_sigma, kMaxBlur, " pixels");
    within("noise", limits_.noise_sigma, 50.0, " grey levels");
    within("pose_error", limits_.camera_shift, 0.05, " m");
    within("pose_error_deg", pose_error_deg, 5.0, " deg");
  }

  // A frame is rendered through five float buffers beside the image, about 80 bytes a pixel.
  static void checkImageSize(PluginParams& p, const CameraCalibration& c) {
    const long pixels = static_cast<long>(c.width) * c.height;
    if (pixels > kMaxPixels)
      p.fail("calibration", "the calibration's image is " + std::to_string(c.width) + " x " +
                                std::to_string(c.height) + " pixels; sim_camera renders at most " +
                                std::to_string(kMaxPixels) + " pixels (2048 x 2048, about " +
                                std::to_string(kMaxPixels * 80 >> 20) + " MB a frame)");
  }

  static std::string shown(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
  }

  const ArmModel* arm_;
  Actuator* actuator_ = nullptr;
  std::unique_ptr<vision::TableRenderer> renderer_;
  vision::VariationLimits limits_;
  vision::TableScene clutter_;
  std::mt19937 rng_;
  std::vector<Eigen::Isometry3d> frames_;
};

}  // namespace
}  // namespace manip::sim_camera

MANIP_PLUGIN(manip::Camera, "sim_camera", manip::sim_camera::SimCamera)
