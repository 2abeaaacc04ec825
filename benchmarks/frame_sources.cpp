#include "frame_sources.hpp"

#include <filesystem>
#include <random>

#include "manip/vision/table_renderer.hpp"

namespace manip::vision {
namespace {

namespace fs = std::filesystem;

fs::path dataDir() {  // the source tree for the build tree's program, else the installed data
  const fs::path program_dir = fs::canonical("/proc/self/exe").parent_path();
  std::error_code ignored;
  if (fs::equivalent(program_dir, fs::path(MANIP_BINARY_DIR) / "bin", ignored))
    return MANIP_SOURCE_DIR;
  return (program_dir / MANIP_DATA_FROM_BINDIR).lexically_normal();
}

// The project's renderer on randomBoard scenes, with randomVariation's light and lens.
class FirstRenderer : public FrameSource {
 public:
  FirstRenderer(const SourceOptions& options, const std::string& file)
      : calibration_(CameraCalibration::load(file)),
        renderer_(calibration_),
        rng_(options.seed),
        name_(options.calibration.empty() ? options.view : file) {
    board_options_.arm_share = options.arm_share;
  }

  BenchFrame frame(int) override {
    const RandomBoard board = randomBoard(rng_, calibration_, board_options_);
    const Variation variation =
        randomVariation(rng_, limits_, calibration_.width, calibration_.height);
    BenchFrame out{renderer_.render(board.scene, variation), board.squares, board.pieces};
    out.arm_clear = !board.arm;
    return out;
  }
  const CameraCalibration& calibration() const override { return calibration_; }
  std::string cameraName() const override { return name_; }

 private:
  CameraCalibration calibration_;
  TableRenderer renderer_;
  std::mt19937 rng_;
  RandomBoardOptions board_options_;
  VariationLimits limits_;
  std::string name_;
};

}  // namespace

std::unique_ptr<FrameSource> makeSecondRenderer(const SourceOptions& options);

std::unique_ptr<FrameSource> makeFrameSource(const SourceOptions& options) {
  if (options.view != "above" && options.view != "mast")
    throw Error("--view must be above or mast (got '" + options.view + "')");
  if (options.arm_share < 0 || options.arm_share > 1) throw Error("--arm-share must be 0..1");
  if (options.renderer == "second") {
    if (!options.calibration.empty())
      throw Error("--calibration is the first renderer's: the second calibrates its own cameras");
    return makeSecondRenderer(options);
  }
  if (options.renderer != "first")
    throw Error("--renderer must be first or second (got '" + options.renderer + "')");
  const std::string file = !options.calibration.empty() ? options.calibration
                           : options.view == "above"
                               ? (dataDir() / "config/handeye_camera.yaml").string()
                               : (dataDir() / "config/handeye_mast_camera.yaml").string();
  return std::make_unique<FirstRenderer>(options, file);
}

}  // namespace manip::vision
