// `manip-vision-bench`: how well and how fast the board reader reads seeded random boards.
// Each frame is a random board (every square empty, blue or green; pieces up to 10 mm off their
// squares' centres; pieces and clutter elsewhere on the table) rendered with random lighting,
// glare, blur, noise and camera pose error, then read. The truth is how the board was made.
#include <boost/program_options.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli.hpp"
#include "manip/vision/random_board.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace manip::vision;
using manip::cli::percentile;

namespace {

fs::path dataDir() {  // the source tree for the build tree's program, else the installed data
  const fs::path program_dir = fs::canonical("/proc/self/exe").parent_path();
  std::error_code ignored;
  if (fs::equivalent(program_dir, fs::path(MANIP_BINARY_DIR) / "bin", ignored))
    return MANIP_SOURCE_DIR;
  return (program_dir / MANIP_DATA_FROM_BINDIR).lexically_normal();
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("manip-vision-bench: the board reader on seeded random boards");
  options.add_options()("help,h", "this help")("frames", po::value<int>()->default_value(500),
                                               "frames to render and read")(
      "seed", po::value<unsigned>()->default_value(1), "random seed")(
      "calibration",
      po::value<std::string>()->default_value((dataDir() / "config/handeye_camera.yaml").string()),
      "camera calibration file")("save-failures", po::value<std::string>(),
                                 "write each frame read wrongly, annotated, into this folder")(
      "json", "print the figures as JSON");
  try {
    po::variables_map vm;
    if (!manip::cli::parseCommandLine(argc, argv, options, vm)) return 0;
    const int frames = vm["frames"].as<int>();
    if (frames < 1) throw manip::Error("--frames must be at least 1");
    const manip::CameraCalibration calibration =
        manip::CameraCalibration::load(vm["calibration"].as<std::string>());
    const TableRenderer renderer(calibration);
    const BoardReader reader(calibration);
    std::mt19937 rng(vm["seed"].as<unsigned>());
    const VariationLimits limits;
    const std::string failures_dir =
        vm.count("save-failures") ? vm["save-failures"].as<std::string>() : "";
    if (!failures_dir.empty()) fs::create_directories(failures_dir);

    int cells_right = 0, unreadable = 0, missed = 0, spurious = 0, frames_wrong = 0;
    std::vector<double> errors_mm, read_ms, render_ms, confidence;
    for (int frame = 0; frame < frames; ++frame) {
      const RandomBoard board = randomBoard(rng, calibration);
      const Variation variation =
          randomVariation(rng, limits, calibration.width, calibration.height);
      auto start = std::chrono::steady_clock::now();
      const cv::Mat image = renderer.render(board.scene, variation);
      render_ms.push_back(millisecondsSince(start));
      start = std::chrono::steady_clock::now();
      const BoardReading reading = reader.read(image);
      read_ms.push_back(millisecondsSince(start));
      confidence.push_back(reading.confidence);
      if (!reading.ok) ++unreadable;
      int right = 0;
      for (int s = 0; s < 9; ++s) right += reading.squares[s] == board.squares[s];
      cells_right += right;
      // Each true piece against the nearest piece of its colour read (each read piece used once).
      std::vector<bool> used(reading.pieces.size());
      bool frame_wrong = right != 9;
      for (const TruePiece& truth : board.pieces) {
        int best = -1;
        double best_distance = 0.05;
        for (size_t k = 0; k < reading.pieces.size(); ++k) {
          const double d = (reading.pieces[k].position - truth.position).norm();
          if (!used[k] && reading.pieces[k].colour == truth.colour && d < best_distance) {
            best = static_cast<int>(k);
            best_distance = d;
          }
        }
        if (best < 0) {
          ++missed;
          frame_wrong = true;
          continue;
        }
        used[best] = true;
        errors_mm.push_back(best_distance * 1e3);
        frame_wrong |= best_distance > 0.005;
      }
      for (bool u : used) spurious += !u;
      frame_wrong |= std::count(used.begin(), used.end(), false) > 0;
      frames_wrong += frame_wrong;
      if (frame_wrong && !failures_dir.empty())
        cv::imwrite((fs::path(failures_dir) / ("frame" + std::to_string(frame) + ".png")).string(),
                    reader.annotate(image, reading));
    }
    const double accuracy = static_cast<double>(cells_right) / (9.0 * frames);
    if (vm.count("json")) {
      const nlohmann::json out = {
          {"frames", frames},
          {"seed", vm["seed"].as<unsigned>()},
          {"cell_accuracy", accuracy},
          {"centroid_error_mm",
           {{"p50", percentile(errors_mm, 0.5)}, {"max", percentile(errors_mm, 1.0)}}},
          {"ms_per_frame", {{"p50", percentile(read_ms, 0.5)}, {"max", percentile(read_ms, 1.0)}}},
          {"render_ms_per_frame", {{"p50", percentile(render_ms, 0.5)}}},
          {"pieces", errors_mm.size() + static_cast<size_t>(missed)},
          {"missed_pieces", missed},
          {"spurious_pieces", spurious},
          {"unreadable_frames", unreadable},
          {"frames_wrong", frames_wrong},
          {"confidence",
           {{"p5", percentile(confidence, 0.05)}, {"p50", percentile(confidence, 0.5)}}}};
      std::cout << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    } else {
      std::printf(
          "%d frames (seed %u): cells right %.2f%%, %d unreadable, %d frames with an error\n",
          frames, vm["seed"].as<unsigned>(), 100 * accuracy, unreadable, frames_wrong);
      std::printf(
          "pieces: %zu located, %d missed, %d spurious; centroid error p50 %.2f mm, max %.2f mm\n",
          errors_mm.size(), missed, spurious, percentile(errors_mm, 0.5),
          percentile(errors_mm, 1.0));
      std::printf("read time per frame p50 %.2f ms, max %.2f ms (render p50 %.2f ms)\n",
                  percentile(read_ms, 0.5), percentile(read_ms, 1.0), percentile(render_ms, 0.5));
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "manip-vision-bench: " << e.what() << "\n";
    return 2;
  }
}
