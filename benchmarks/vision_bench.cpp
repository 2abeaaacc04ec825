// `manip-vision-bench`: how well and how fast the board reader reads seeded random boards.
// Each frame is a random board (every square empty, blue or green; pieces up to 10 mm off their
// squares' centres; pieces and clutter elsewhere on the table; the arm in view in half the
// frames) rendered with random lighting, glare, blur, noise and camera pose error, then read.
// The truth is how the board was made. Two renderers draw the frames: the project's own
// (`first`, vision's TableRenderer) and one written separately without sight of the first or of
// the reader (`second`, vision/second_renderer), from above and from the mast.
#include <boost/program_options.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli.hpp"
#include "frame_sources.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace manip::vision;
using manip::cli::percentile;

namespace {

std::string format(const char* pattern, int frame, int square, const char* read, const char* made,
                   double confidence) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, frame, square, read, made, confidence);
  return text;
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// What the reader got right and wrong over the frames.
struct Score {
  int frames = 0, squares_right = 0, squares_unknown = 0, squares_wrong = 0;
  int confident_wrong = 0;                       // wrong squares in readings of confidence >= 0.9
  int far_pieces = 0, confident_far_pieces = 0;  // on the board, read more than 5 mm off
  int unknown_in_view = 0;  // unknown squares the renderer shows in view (the second's truth)
  // Frames with the arm clear of the board, as the game reads it (at rest): their squares and
  // those read unknown.
  int arm_clear_squares = 0, arm_clear_unknown = 0;
  std::vector<std::string> wrong_squares;  // each in words, for --save-failures
  int unreadable = 0, frames_wrong = 0, missed = 0, excused = 0, spurious = 0;
  std::vector<double> errors_mm, read_ms, render_ms, confidence;
  double worst_confident = 0.0;  // the highest confidence of a reading with a wrong square

  // Judges one reading; true when the frame was read wrongly (a wrong square, a piece on a
  // seen square missed or more than 5 mm off, a spurious piece).
  bool judge(const BenchFrame& truth, const BoardReading& reading) {
    ++frames;
    confidence.push_back(reading.confidence);
    if (!reading.ok) {  // no squares read: none right, none wrong
      ++unreadable;
      ++frames_wrong;
      return true;
    }
    int wrong = 0;
    for (int s = 0; s < 9; ++s) {
      if (reading.squares[s] == PieceColour::unknown) {
        ++squares_unknown;
        // Where the renderer knows what was in view: an unknown square that showed 90% of
        // itself (or of its piece) and was not washed out could have been read.
        unknown_in_view += truth.visible[s] >= 0.9 && !truth.washed_out[s];
        arm_clear_unknown += truth.arm_clear;
      } else if (reading.squares[s] == truth.squares[s]) {
        ++squares_right;
      } else {
        ++wrong;
        wrong_squares.push_back(format("frame %d square %d: read %s, made %s (confidence %.2f)",
                                       frames - 1, s, toString(reading.squares[s]),
                                       toString(truth.squares[s]), reading.confidence));
      }
    }
    squares_wrong += wrong;
    arm_clear_squares += truth.arm_clear ? 9 : 0;
    if (wrong > 0 && reading.confidence >= 0.9) confident_wrong += wrong;
    if (wrong > 0) worst_confident = std::max(worst_confident, reading.confidence);
    bool frame_wrong = wrong > 0;
    // Each piece on the board against the nearest piece of its colour read (each used once). A
    // piece on a square read `unknown` is excused: the reader said it could not see it.
    std::vector<bool> used(reading.pieces.size());
    for (const TruePiece& piece : truth.pieces) {
      int best = -1;
      double best_distance = 0.05;
      for (size_t k = 0; k < reading.pieces.size(); ++k) {
        const double d = (reading.pieces[k].position - piece.position).norm();
        if (!used[k] && reading.pieces[k].colour == piece.colour && d < best_distance) {
          best = static_cast<int>(k);
          best_distance = d;
        }
      }
      const bool on_board = piece.square >= 0;
      if (best < 0) {
        const bool unseen = !on_board || reading.squares[piece.square] == PieceColour::unknown;
        (unseen ? excused : missed) += 1;
        frame_wrong |= !unseen;
        continue;
      }
      used[best] = true;
      errors_mm.push_back(best_distance * 1e3);
      if (on_board && best_distance > 0.005) {
        frame_wrong = true;
        ++far_pieces;
        confident_far_pieces += reading.confidence >= 0.9;
        char text[120];
        std::snprintf(text, sizeof text, "frame %d square %d: the %s piece read %.1f mm off",
                      frames - 1, piece.square, toString(piece.colour), best_distance * 1e3);
        wrong_squares.push_back(text);
      }
    }
    for (bool u : used) spurious += !u;
    frame_wrong |= std::count(used.begin(), used.end(), false) > 0;
    frames_wrong += frame_wrong;
    return frame_wrong;
  }

  nlohmann::json json() const {
    const double squares = 9.0 * frames;
    return {
        {"frames", frames},
        {"square_accuracy", squares_right / squares},
        {"squares_wrong", squares_wrong},
        {"squares_unknown", squares_unknown},
        {"unknown_share", squares_unknown / squares},
        {"unknown_in_view", unknown_in_view},
        {"unknown_share_arm_clear",
         arm_clear_unknown / std::max(1.0, static_cast<double>(arm_clear_squares))},
        {"confident_wrong_squares", confident_wrong},
        {"worst_confidence_of_a_wrong_reading", worst_confident},
        {"centroid_error_mm",
         {{"p50", percentile(errors_mm, 0.5)}, {"max", percentile(errors_mm, 1.0)}}},
        {"ms_per_frame", {{"p50", percentile(read_ms, 0.5)}, {"max", percentile(read_ms, 1.0)}}},
        {"render_ms_per_frame", {{"p50", percentile(render_ms, 0.5)}}},
        {"pieces_found", errors_mm.size()},
        {"pieces_over_5mm_off", far_pieces},
        {"pieces_over_5mm_off_confident", confident_far_pieces},
        {"missed_pieces", missed},
        {"unseen_pieces", excused},
        {"spurious_pieces", spurious},
        {"unreadable_frames", unreadable},
        {"frames_wrong", frames_wrong},
        {"confidence",
         {{"p5", percentile(confidence, 0.05)}, {"p50", percentile(confidence, 0.5)}}}};
  }

  void print(const std::string& what) const {
    const double squares = 9.0 * frames;
    std::printf(
        "%s, %d frames: squares right %.2f%%, wrong %d (%d at confidence >= 0.9), unknown %d "
        "(%.2f%%; %.2f%% with the arm clear of the board; %d in view by the renderer's truth); "
        "%d unreadable, %d frames with an error\n",
        what.c_str(), frames, 100 * squares_right / squares, squares_wrong, confident_wrong,
        squares_unknown, 100 * squares_unknown / squares,
        100.0 * arm_clear_unknown / std::max(1, arm_clear_squares), unknown_in_view, unreadable,
        frames_wrong);
    std::printf(
        "pieces: %zu located, %d missed, %d unseen (off the board, or on a square read "
        "unknown), %d spurious; centroid error p50 %.2f mm, max %.2f mm; on the board %d more "
        "than 5 mm off (%d at confidence >= 0.9)\n",
        errors_mm.size(), missed, excused, spurious, percentile(errors_mm, 0.5),
        percentile(errors_mm, 1.0), far_pieces, confident_far_pieces);
    std::printf("read time per frame p50 %.2f ms, max %.2f ms (render p50 %.2f ms)\n",
                percentile(read_ms, 0.5), percentile(read_ms, 1.0), percentile(render_ms, 0.5));
  }
};

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("manip-vision-bench: the board reader on seeded random boards");
  options.add_options()("help,h", "this help")("frames", po::value<int>()->default_value(500),
                                               "frames to render and read")(
      "seed", po::value<unsigned>()->default_value(1), "random seed")(
      "renderer", po::value<std::string>()->default_value("first"),
      "first (the project's TableRenderer) or second (the independent one)")(
      "view", po::value<std::string>()->default_value("above"),
      "the camera: above or mast (the first renderer: the shipped calibration of that camera)")(
      "calibration", po::value<std::string>(),
      "the first renderer's camera calibration file, instead of --view's")(
      "arm-share", po::value<double>()->default_value(0.5),
      "the first renderer: share of frames with the arm in view, 0..1")(
      "save-failures", po::value<std::string>(),
      "write each frame read wrongly, annotated, into this folder")(
      "save-frames", po::value<std::string>(),
      "write every frame as rendered into this folder (frameN.png; manip read-board reads them)")(
      "json", "print the figures as JSON");
  try {
    po::variables_map vm;
    if (!manip::cli::parseCommandLine(argc, argv, options, vm)) return 0;
    const int frames = vm["frames"].as<int>();
    if (frames < 1) throw manip::Error("--frames must be at least 1");
    SourceOptions source_options;
    source_options.renderer = vm["renderer"].as<std::string>();
    source_options.view = vm["view"].as<std::string>();
    if (vm.count("calibration")) source_options.calibration = vm["calibration"].as<std::string>();
    source_options.arm_share = vm["arm-share"].as<double>();
    source_options.seed = vm["seed"].as<unsigned>();
    const std::unique_ptr<FrameSource> source = makeFrameSource(source_options);
    const BoardReader reader(source->calibration());
    const std::string failures_dir =
        vm.count("save-failures") ? vm["save-failures"].as<std::string>() : "";
    if (!failures_dir.empty()) fs::create_directories(failures_dir);
    const std::string frames_dir =
        vm.count("save-frames") ? vm["save-frames"].as<std::string>() : "";
    if (!frames_dir.empty()) fs::create_directories(frames_dir);

    Score score;
    for (int frame = 0; frame < frames; ++frame) {
      auto start = std::chrono::steady_clock::now();
      const BenchFrame truth = source->frame(frame);
      score.render_ms.push_back(millisecondsSince(start));
      start = std::chrono::steady_clock::now();
      const BoardReading reading = reader.read(truth.image);
      score.read_ms.push_back(millisecondsSince(start));
      if (!frames_dir.empty())
        if (char name[32]; std::snprintf(name, sizeof name, "frame%04d.png", frame) > 0 &&
                           !cv::imwrite((fs::path(frames_dir) / name).string(), truth.image))
          throw manip::Error("cannot write frames into " + frames_dir);
      if (score.judge(truth, reading) && !failures_dir.empty())
        cv::imwrite((fs::path(failures_dir) / ("frame" + std::to_string(frame) + ".png")).string(),
                    reader.annotate(truth.image, reading));
    }
    if (!failures_dir.empty())
      for (const std::string& line : score.wrong_squares) std::cerr << line << "\n";
    const std::string what = source_options.renderer + " renderer, " + source->cameraName();
    if (vm.count("json")) {
      nlohmann::json out = score.json();
      out["seed"] = source_options.seed;
      out["renderer"] = source_options.renderer;
      out["camera"] = source->cameraName();
      std::cout << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    } else {
      score.print(what);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "manip-vision-bench: " << e.what() << "\n";
    return 2;
  }
}
