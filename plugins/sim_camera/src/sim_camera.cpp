// Role `camera`: renders the simulator's table through the calibrated camera: the board's lines,
// every simulated object as a piece in its colour, the arm's links and the mast where they hide
// what is below them, and fixed clutter outside the arm's reach, with each frame's own
// lighting, glare, blur, noise and a small camera pose error from the plugin's seed, so a game
// meets what a real camera would give it, and the same seed gives the same frames. The drawing
// (vision's TableRenderer, on OpenCV) is a module of its own (frames.hpp), loaded at the first
// frame: a config that is only loaded or checked never maps OpenCV.
// std::filesystem, as the framework's loader uses: no Boost.Filesystem library to link.
#define BOOST_DLL_USE_STD_FS
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdio>
#include <string>
#include <utility>

#include "frames.hpp"
#include "manip/actuator.hpp"
#include "manip/arm_model.hpp"
#include "manip/camera.hpp"

namespace manip::sim_camera {
namespace {

constexpr long kMaxPixels = 2048L * 2048L;
constexpr double kMaxBlur = 10.0;  // pixels of sigma

class SimCamera : public Camera {
 public:
  explicit SimCamera(PluginContext& context) : arm_(context.arm) {
    PluginParams& p = context.params;
    const std::string file = p.text("calibration", "");
    if (file.empty()) p.fail("calibration", "missing required parameter 'calibration' (a file)");
    const unsigned seed = static_cast<unsigned>(p.integer("seed", 1));
    vision::VariationLimits& limits = settings_.limits;
    limits.gain = p.number("lighting", limits.gain);
    limits.cast = p.number("colour_cast", limits.cast);
    limits.gradient = p.number("gradient", limits.gradient);
    limits.glare_spots = p.integer("glare_spots", limits.glare_spots);
    limits.glare_strength = p.number("glare_strength", limits.glare_strength);
    limits.blur_sigma = p.number("blur", limits.blur_sigma);
    limits.noise_sigma = p.number("noise", limits.noise_sigma);
    limits.camera_shift = p.number("pose_error", limits.camera_shift);
    const double pose_error_deg = p.number("pose_error_deg", limits.camera_turn * 180 / M_PI);
    limits.camera_turn = pose_error_deg * M_PI / 180;
    const int distractors = p.integer("distractors", 3);
    checkVariation(p, pose_error_deg);
    if (distractors < 0 || distractors > 20) p.fail("distractors", "'distractors' must be 0..20");
    if (!arm_) throw Error("sim_camera needs an arm_model");
    if (!context.actuator || !context.actuator->observer())
      throw Error(
          "sim_camera renders the simulator's table: the config's actuator must observe "
          "the objects (plugin 'sim')");
    actuator_ = context.actuator;
    calibration_ = CameraCalibration::load(p.resolvePath(file));
    checkImageSize(p, calibration_);
    settings_.seed = seed;
    settings_.distractors = distractors;
    settings_.clutter_area = tableSeen(calibration_);
  }

  Image capture() override {
    if (!frames_) frames_ = loadFrames();
    arm_->linkFrames(actuator_->jointState(), link_frames_);
    const auto& links = arm_->links();
    boxes_.clear();
    for (size_t link = 0; link < links.size(); ++link)
      for (const CollisionBody& body : links[link].bodies) {
        ArmBox box;
        box.pose = link_frames_[link] * body.origin;
        box.size = body.shape.kind == Shape::Kind::box
                       ? body.shape.box_size
                       : Eigen::Vector3d(2 * body.shape.radius, 2 * body.shape.radius,
                                         std::max(body.shape.height, 2 * body.shape.radius));
        box.mast = link == 0;
        boxes_.push_back(box);
      }
    return frames_->render(actuator_->observer()->observeObjects(), boxes_);
  }

  const CameraCalibration& calibration() const override { return calibration_; }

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
    under("lighting", settings_.limits.gain);
    under("colour_cast", settings_.limits.cast);
    under("gradient", settings_.limits.gradient);
    within("glare_strength", settings_.limits.glare_strength, 1.0, "");
    if (settings_.limits.glare_spots < 0 || settings_.limits.glare_spots > 10)
      p.fail("glare_spots", "'glare_spots' must be 0..10");
    within("blur", settings_.limits.blur_sigma, kMaxBlur, " pixels");
    within("noise", settings_.limits.noise_sigma, 50.0, " grey levels");
    within("pose_error", settings_.limits.camera_shift, 0.05, " m");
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

  // The table area the image covers (x0, y0, x1, y1): its corners mapped back to the table.
  static std::array<double, 4> tableSeen(const CameraCalibration& c) {
    const Eigen::Matrix3d image_to_table = c.table_to_image.inverse();
    std::array<double, 4> area{1e9, 1e9, -1e9, -1e9};
    for (const auto& [u, v] : {std::pair{0, 0}, {c.width, 0}, {0, c.height}, {c.width, c.height}}) {
      const Eigen::Vector3d t = image_to_table * Eigen::Vector3d(u, v, 1.0);
      area[0] = std::min(area[0], t.x() / t.z()), area[2] = std::max(area[2], t.x() / t.z());
      area[1] = std::min(area[1], t.y() / t.z()), area[3] = std::max(area[3], t.y() / t.z());
    }
    return area;
  }

  // The renderer module beside this plugin (in its sim_camera/ folder).
  std::unique_ptr<Frames> loadFrames() {
    const boost::dll::fs::path module =
        boost::dll::this_line_location().parent_path() / kFramesModule;
    try {
      module_.load(module);
    } catch (const std::exception& e) {
      throw Error("sim_camera cannot load its renderer " + module.string() + ": " + e.what());
    }
    return module_.get_alias<MakeFrames>(kMakeFramesSymbol)(calibration_, settings_);
  }

  const ArmModel* arm_;
  Actuator* actuator_ = nullptr;
  CameraCalibration calibration_;
  FrameSettings settings_;
  boost::dll::shared_library module_;  // before frames_: destroyed after it
  std::unique_ptr<Frames> frames_;
  std::vector<Eigen::Isometry3d> link_frames_;
  std::vector<ArmBox> boxes_;
};

}  // namespace
}  // namespace manip::sim_camera

MANIP_PLUGIN(manip::Camera, "sim_camera", manip::sim_camera::SimCamera)
