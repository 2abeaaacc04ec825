// Between the sim_camera plugin and its renderer module. The plugin reads and checks its
// parameters without OpenCV; the renderer (vision's TableRenderer, on OpenCV) is a module of its
// own, loaded at the first frame, so that a process that only loads or checks a config never
// maps the image library (a third of `manip check-config`'s start-up went to OpenCV's symbols).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "manip/actuator.hpp"
#include "manip/camera.hpp"
#include "manip/types.hpp"
#include "manip/vision/variation_limits.hpp"

namespace manip::sim_camera {

// One collision body of the arm, as a box in table coordinates.
struct ArmBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size{0.01, 0.01, 0.01};
  bool mast = false;  // the base link's, drawn in the mast's colour
};

struct FrameSettings {
  vision::VariationLimits limits;
  int distractors = 3;
  unsigned seed = 1;
  std::array<double, 4> clutter_area{};  // x0, y0, x1, y1 on the table: where clutter may lie
};

// The frames of one camera: the same settings give the same frames.
class Frames {
 public:
  virtual ~Frames() = default;
  virtual Image render(const std::vector<ObjectState>& objects, const std::vector<ArmBox>& arm) = 0;
};

// The module's one entry point, found by this name.
using MakeFrames = std::unique_ptr<Frames>(const CameraCalibration& calibration,
                                           const FrameSettings& settings);
inline constexpr const char* kMakeFramesSymbol = "manip_sim_camera_frames";
inline constexpr const char* kFramesModule = "sim_camera/libmanip_sim_camera_frames.so";

}  // namespace manip::sim_camera
