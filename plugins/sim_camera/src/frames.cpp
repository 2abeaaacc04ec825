// sim_camera's renderer module (frames.hpp): vision's TableRenderer draws the board's lines,
// every simulated object as a piece in its colour (by name: "blue...", "green...", anything
// else grey), the arm's links and the mast where they hide what is below them, and fixed
// clutter outside the arm's reach. Each frame draws its own lighting, glare, blur, noise and a
// small camera pose error from the seed.
#include <boost/dll/alias.hpp>
#include <random>

#include "frames.hpp"
#include "manip/vision/table_renderer.hpp"

namespace manip::sim_camera {
namespace {

class TableFrames : public Frames {
 public:
  TableFrames(const CameraCalibration& calibration, const FrameSettings& settings)
      : renderer_(calibration), limits_(settings.limits) {
    rng_.seed(settings.seed);
    // Clutter stays where it was put, beyond the arm's reach, so that nothing pushes into it.
    const auto& a = settings.clutter_area;
    vision::addDistractors(rng_, settings.distractors, {a[0], a[1], a[2], a[3]},
                           {{Eigen::Vector2d::Zero(), 0.52}}, clutter_);
  }

  Image render(const std::vector<ObjectState>& objects, const std::vector<ArmBox>& arm) override {
    const CameraCalibration& c = renderer_.calibration();
    vision::TableScene scene = clutter_;
    for (const ObjectState& object : objects) {
      const bool blue = object.name.rfind("blue", 0) == 0,
                 green = object.name.rfind("green", 0) == 0;
      scene.cylinders.push_back({{object.pose.x, object.pose.y},
                                 c.piece_radius,
                                 c.piece_height,
                                 blue    ? vision::palette::blue
                                 : green ? vision::palette::green
                                         : cv::Scalar(150, 150, 150)});
    }
    for (const ArmBox& body : arm)
      scene.boxes.push_back(
          {body.pose, body.size, body.mast ? vision::palette::mast : vision::palette::arm});
    const vision::Variation variation = vision::randomVariation(rng_, limits_, c.width, c.height);
    return vision::toImage(renderer_.render(scene, variation));
  }

 private:
  vision::TableRenderer renderer_;
  vision::VariationLimits limits_;
  vision::TableScene clutter_;
  std::mt19937 rng_;
};

std::unique_ptr<Frames> makeFrames(const CameraCalibration& calibration,
                                   const FrameSettings& settings) {
  return std::make_unique<TableFrames>(calibration, settings);
}

}  // namespace
}  // namespace manip::sim_camera

BOOST_DLL_ALIAS(manip::sim_camera::makeFrames, manip_sim_camera_frames)
