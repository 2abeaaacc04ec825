#include "manip/second_renderer/second_renderer.hpp"

#include <memory>
#include <mutex>
#include <optional>
#include <random>

#include "camera_effects.hpp"
#include "camera_model.hpp"
#include "render.hpp"
#include "scene.hpp"
#include "textures.hpp"
#include "truth.hpp"

namespace manip::second_renderer {
namespace {

// The data sheet's board: centre (230, -230) mm, 75 mm pitch, turned 45 deg, 6 mm lines.
manip::BoardMarks dataSheetBoard() {
  manip::BoardMarks b;
  b.centre = {0.230, -0.230};
  b.pitch = 0.075;
  b.column_direction = {-M_SQRT1_2, -M_SQRT1_2};
  b.row_direction = {-M_SQRT1_2, M_SQRT1_2};
  b.line_width = 0.006;
  return b;
}

// The HSV ranges a user would pick from this camera's frames, measured over 40 frames of five
// tables in varied light (MANIP_SECOND_RENDERER_DUMP in tests/test_second_renderer.cpp prints
// the spread): the lines' hue 140-172 between the 1st and 99th percentile (below that, pixels
// under glare), saturation mostly 70-150; blue hue 110-116, saturation from about 70; green hue
// 56-66, saturation from about 45 under warm light; the bare wood hue 10-20. Each range is that
// spread with a margin, dark pixels left out.
void colourRanges(manip::CameraCalibration& c) {
  c.lines = {{135, 40, 40}, {175, 255, 255}};
  c.blue = {{100, 50, 40}, {125, 255, 255}};
  c.green = {{45, 35, 35}, {78, 255, 255}};
}

manip::CameraCalibration makeCalibration(View view, const CameraModel& m) {
  manip::CameraCalibration c;
  c.file = view == View::above ? "second renderer: above" : "second renderer: mast";
  c.width = m.width;
  c.height = m.height;
  c.intrinsics = m.intrinsics;
  c.distortion = m.distortion;
  c.table_to_image = m.tableToImage();
  c.board = dataSheetBoard();
  c.piece_radius = 0.0185;
  c.piece_height = 0.030;
  colourRanges(c);
  return c;
}

}  // namespace

struct SecondRenderer::Impl {
  View view;
  CameraModel camera;
  manip::CameraCalibration calibration;
  Noise noise;
  // The last table drawn: frames of one seed share it.
  mutable std::mutex mutex;
  mutable std::optional<unsigned> table_seed;
  mutable std::shared_ptr<const TableImage> table;

  std::shared_ptr<const TableImage> tableFor(unsigned seed, const TableLook& look) const {
    const std::lock_guard<std::mutex> lock(mutex);
    if (table_seed != seed) {
      table =
          std::make_shared<const TableImage>(tableImage(camera, look, calibration.board, noise));
      table_seed = seed;
    }
    return table;
  }
};

SecondRenderer::SecondRenderer(View view) {
  auto impl = std::make_unique<Impl>();
  impl->view = view;
  impl->camera = makeCameraModel(view);
  impl->calibration = makeCalibration(view, impl->camera);
  impl_ = std::move(impl);
}

SecondRenderer::~SecondRenderer() = default;
SecondRenderer::SecondRenderer(SecondRenderer&&) noexcept = default;
SecondRenderer& SecondRenderer::operator=(SecondRenderer&&) noexcept = default;

View SecondRenderer::view() const { return impl_->view; }

const manip::CameraCalibration& SecondRenderer::calibration() const { return impl_->calibration; }

Frame SecondRenderer::frame(unsigned seed, int index) const {
  const CameraModel& camera = impl_->camera;
  const manip::BoardMarks& board = impl_->calibration.board;
  std::seed_seq sequence{seed, unsigned(index), impl_->view == View::above ? 1u : 2u};
  std::mt19937 rng(sequence);
  Scene scene;
  scene.table = tableLook(seed);
  // In this order: the clutter and the spare pieces keep clear of the board, the mast and each
  // other.
  placeArmAndMast(board, impl_->view == View::above, rng, scene);
  placePieces(board, rng, scene);
  placeClutter(camera, board, rng, scene);
  chooseLook(camera, board, rng, scene);

  const Rendered rendered =
      render(camera, scene, *impl_->tableFor(seed, scene.table), impl_->noise);
  Frame frame;
  fillTruth(camera, scene, board, rendered, frame);
  frame.bgr = photograph(rendered.linear, scene, camera);
  frame.surface = rendered.surface;
  frame.piece_index = rendered.piece_index;
  frame.arm_joints = scene.arm_joints;
  frame.arm_height = scene.arm_height;
  frame.arm_parked = scene.arm_parked;
  frame.to_light = scene.light.to_light.cast<double>();
  frame.jpeg_quality = scene.sensor.jpeg_quality;
  return frame;
}

}  // namespace manip::second_renderer
