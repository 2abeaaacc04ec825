// `manip calibrate-camera`: a camera calibration file from images
// (docs/formats.md#making-one-manip-calibrate-camera). The options are read and every input
// file checked first, so that bad input is reported before the slow steps; then the lens, the
// table's homography, the check of its residual, and the file, loaded back before it is kept.
#include <boost/program_options.hpp>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>

#include "calibrate_camera.hpp"
#include "cli.hpp"
#include "manip/types.hpp"
#include "tools.hpp"

namespace manip::vision_tools {
namespace calibrate {
namespace {

namespace po = boost::program_options;

// Above this, the line ends are not where the board's marks say (another board, lines found
// wrongly, ends given out of order): a homography that far off misreads the board.
constexpr double kMaxBoardRms = 3.0;  // pixels
// Above this, a chessboard calibration has a problem worth a warning (blur, a board not flat).
constexpr double kHighChessboardRms = 1.0;  // pixels

const char* const kAbout = R"(manip calibrate-camera: a camera calibration file from images
(docs/formats.md#camera-calibration-files).

usage: manip calibrate-camera
         (--chessboard IMAGE|FOLDER... --pattern COLSxROWS --square METRES | --intrinsics FILE)
         --board-image IMAGE [--line-ends U,V,...] [--template FILE] --output FILE

The lens (image size, intrinsics, distortion k1 k2 p1 p2 k3) comes from chessboard images by
OpenCV's calibrateCamera (at least 3 with the chessboard found, all of one size), or is copied
from an existing calibration file (--intrinsics). table_to_image comes from one image of the
table with the board's lines, from the lines' ends: found in the template's line colour, or
given (--line-ends). The board marks, piece size and colours are copied from --template (a
calibration file such as config/handeye_camera.yaml); without it, from the --intrinsics file.

Line ends are pixels of the image as taken (distorted), u,v each, comma-separated: 8 points,
both ends of each line (line 0 first end, line 0 second end, line 1 first, ... line 3 second),
or 4 points, each line's first end. Lines 0 and 1 run along the board's column_direction,
line 0 between rows 0 and 1, line 1 between rows 1 and 2; lines 2 and 3 run along
row_direction, line 2 between columns 0 and 1, line 3 between columns 1 and 2. A line's first
end is at its column 0 end (lines 0, 1) or row 0 end (lines 2, 3): square 0 is the corner
between the first ends of lines 0 and 2. Lines found are named the way that puts the squares
nearest where the template's table_to_image puts them: give --line-ends for a camera turned
far from the template's. The homography's RMS error over the line ends must be at most 3 px.

Exit status: 0 written, 1 an image could not be used, 2 bad input.

Options)";

struct Options {
  std::vector<std::string> chessboard;
  cv::Size pattern;
  double square = 0;
  std::string intrinsics, board_image, template_file, output;
  std::vector<cv::Point2d> line_ends;
};

cv::Size parsePattern(const std::string& text) {
  int cols = 0, rows = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &cols, &x, &rows, &extra) != 3 ||
      (x != 'x' && x != 'X') || cols < 2 || rows < 2)
    badInput("--pattern: '" + text + "' is not COLSxROWS inner corners, 2 or more each (e.g. 9x6)");
  return {cols, rows};
}

std::vector<cv::Point2d> parseLineEnds(const std::string& text) {
  std::vector<double> values;
  std::string item;
  for (size_t at = 0; at <= text.size(); ++at) {
    if (at < text.size() && text[at] != ',') {
      if (!std::isspace(static_cast<unsigned char>(text[at]))) item += text[at];
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v))
      badInput("--line-ends: '" + item + "' is not a number (give u,v,u,v,... in pixels)");
    values.push_back(v);
    item.clear();
  }
  if (values.size() != 16 && values.size() != 8)
    badInput("--line-ends: " + std::to_string(values.size()) +
             " numbers; give 8 points (16 numbers: both ends of lines 0 to 3) or 4 points (8 "
             "numbers: the first end of each line), u,v each");
  std::vector<cv::Point2d> points;
  for (size_t i = 0; i < values.size(); i += 2) points.emplace_back(values[i], values[i + 1]);
  return points;
}

std::string optionText(const po::variables_map& vm, const char* name) {
  return vm.count(name) ? vm[name].as<std::string>() : std::string();
}

std::optional<Options> parseOptions(const std::vector<std::string>& args) {
  po::options_description options(kAbout);
  const auto path = [] { return po::value<std::string>()->value_name("FILE"); };
  options.add_options()("help,h", "this help")(
      "chessboard",
      po::value<std::vector<std::string>>()->multitoken()->value_name("IMAGE|FOLDER..."),
      "chessboard images, or folders of them (their .png, .jpg, .jpeg and .bmp files)")(
      "pattern", po::value<std::string>()->value_name("COLSxROWS"),
      "the chessboard's inner corners (e.g. 9x6)")(
      "square", po::value<double>()->value_name("METRES"), "the chessboard's square side")(
      "intrinsics", path(), "a calibration file to take the lens from, instead of --chessboard")(
      "board-image", po::value<std::string>()->value_name("IMAGE"),
      "an image of the table with the board's lines")(
      "line-ends", po::value<std::string>()->value_name("U,V,..."),
      "the lines' ends in --board-image, pixels (above); found when not given")(
      "template", path(), "a calibration file to copy the board marks, pieces and colours from")(
      "output", path(), "the calibration file to write");
  std::vector<const char*> argv{"manip calibrate-camera"};
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  po::variables_map vm;
  if (!cli::parseCommandLine(static_cast<int>(argv.size()), argv.data(), options, vm))
    return std::nullopt;
  Options o;
  if (vm.count("chessboard")) o.chessboard = vm["chessboard"].as<std::vector<std::string>>();
  o.intrinsics = optionText(vm, "intrinsics");
  if (o.chessboard.empty() == o.intrinsics.empty())
    badInput("give either --chessboard (with --pattern and --square) or --intrinsics");
  if (!o.chessboard.empty()) {
    if (!vm.count("pattern") || !vm.count("square"))
      badInput("--chessboard needs --pattern COLSxROWS and --square METRES");
    o.pattern = parsePattern(vm["pattern"].as<std::string>());
    o.square = vm["square"].as<double>();
    if (!(o.square > 0 && o.square < 10))
      badInput("--square: must be above 0 and under 10 (metres)");
  } else if (vm.count("pattern") || vm.count("square")) {
    badInput("--pattern and --square are for --chessboard, not --intrinsics");
  }
  o.board_image = optionText(vm, "board-image");
  if (o.board_image.empty()) badInput("--board-image IMAGE is needed (for table_to_image)");
  if (vm.count("line-ends")) o.line_ends = parseLineEnds(vm["line-ends"].as<std::string>());
  o.template_file = optionText(vm, "template");
  if (o.template_file.empty() && o.intrinsics.empty())
    badInput("--template FILE is needed with --chessboard (e.g. config/handeye_camera.yaml)");
  o.output = optionText(vm, "output");
  if (o.output.empty()) badInput("--output FILE is needed");
  return o;
}

void checkOutput(const std::string& output) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path folder = fs::path(output).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, error))
    badInput("--output: folder '" + folder.string() + "' of '" + output + "' does not exist");
  if (fs::is_directory(output, error)) badInput("--output: '" + output + "' is a folder");
}

CameraCalibration loadCalibration(const std::string& file, const std::string& option) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error))
    badInput(option + ": '" + file + "' is not a file");
  try {
    return CameraCalibration::load(file);
  } catch (const Error& e) {
    badInput(option + ": " + e.what());
  }
}

Lens lensFrom(const CameraCalibration& c) {
  Lens lens;
  lens.size = {c.width, c.height};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) lens.camera(r, k) = c.intrinsics(r, k);
  lens.distortion = c.distortion;
  lens.made_from = "copied from " + c.file;
  return lens;
}

cv::Point2d seenAt(const TableFit& fit, const Lens& lens, const Eigen::Vector2d& table) {
  const cv::Vec3d q = fit.table_to_image * cv::Vec3d(table.x(), table.y(), 1.0);
  return lens.distort({cv::Point2d(q[0] / q[2], q[1] / q[2])}).front();
}

void printLens(const Lens& lens) {
  const cv::Matx33d& k = lens.camera;
  const auto& d = lens.distortion;
  std::cout << "lens: " << lens.made_from;
  if (std::isfinite(lens.rms)) std::cout << cv::format("; RMS reprojection %.3f px", lens.rms);
  std::cout << cv::format("\n  image %d x %d, fx %.2f fy %.2f cx %.2f cy %.2f\n", lens.size.width,
                          lens.size.height, k(0, 0), k(1, 1), k(0, 2), k(1, 2))
            << cv::format("  distortion k1 %.5f k2 %.5f p1 %.5f p2 %.5f k3 %.5f\n", d[0], d[1],
                          d[2], d[3], d[4]);
  if (lens.rms > kHighChessboardRms)
    std::cerr << cv::format(
        "warning: the chessboard reprojection RMS %.2f px is high (over %.0f px): blurred "
        "images, a board that is not flat, or a wrong --pattern\n",
        lens.rms, kHighChessboardRms);
}

TableFit fitTable(const Options& o, const cv::Mat& image, const Lens& lens,
                  const CameraCalibration& marks) {
  if (image.size() != lens.size)
    badInput(cv::format("--board-image: '%s' is %d x %d pixels, the lens's images %d x %d",
                        o.board_image.c_str(), image.cols, image.rows, lens.size.width,
                        lens.size.height));
  for (size_t i = 0; i < o.line_ends.size(); ++i) {
    const cv::Point2d& p = o.line_ends[i];
    if (p.x < 0 || p.y < 0 || p.x > image.cols || p.y > image.rows)
      badInput(cv::format("--line-ends: point %zu (%g, %g) is outside the %d x %d image", i + 1,
                          p.x, p.y, image.cols, image.rows));
  }
  if (!o.line_ends.empty()) return fitGivenEnds(o.line_ends, marks.board, lens);
  const double width_ratio = marks.board.line_width / (3 * marks.board.pitch);
  cv::Matx33d prior;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) prior(r, k) = marks.table_to_image(r, k);
  return fitFoundLines(findBoardLines(image, marks.lines, width_ratio, lens), marks.board, lens,
                       prior, {marks.width, marks.height});
}

std::string describeFit(const Options& o, const TableFit& fit) {
  const std::string how = o.line_ends.empty() ? "found in" : "given for";
  return cv::format("the %zu line ends %s '%s'; RMS %.3f px through the homography",
                    fit.ends.size(), how.c_str(), o.board_image.c_str(), fit.rms) +
         (fit.ends.size() == 4 ? " (4 points fix it exactly: no check)" : "");
}

void printFit(const Options& o, const TableFit& fit, const Lens& lens, const BoardMarks& board) {
  std::cout << "table_to_image: " << describeFit(o, fit) << "\n  line ends (pixels): ";
  for (size_t i = 0; i < fit.ends.size(); ++i)
    std::cout << (i ? "," : "") << cv::format("%.1f,%.1f", fit.ends[i].x, fit.ends[i].y);
  const cv::Point2d first = seenAt(fit, lens, board.square(0));
  const cv::Point2d last = seenAt(fit, lens, board.square(8));
  std::cout << cv::format("\n  square 0 at pixel (%.0f, %.0f), square 8 at (%.0f, %.0f)\n", first.x,
                          first.y, last.x, last.y);
}

std::vector<std::string> header(const Options& o, const Lens& lens, const TableFit& fit,
                                const CameraCalibration& marks) {
  char date[32];
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", gmtime_r(&now, &utc));
  std::string sources;
  for (const std::string& s : o.chessboard) sources += " " + s;
  std::string lens_line = "Lens (image size, intrinsics, distortion): " + lens.made_from;
  if (!o.chessboard.empty())
    lens_line += cv::format(": %s; RMS reprojection error %.3f px", sources.c_str(), lens.rms);
  return {"Made by `manip calibrate-camera` on " + std::string(date) + ".", lens_line + ".",
          "table_to_image: from " + describeFit(o, fit) + ".",
          "Board, pieces and colours: copied from " + marks.file + "."};
}

int run(const Options& o) {
  checkOutput(o.output);
  std::optional<CameraCalibration> old;
  if (!o.intrinsics.empty()) old = loadCalibration(o.intrinsics, "--intrinsics");
  const CameraCalibration marks =
      o.template_file.empty() ? *old : loadCalibration(o.template_file, "--template");
  const cv::Mat board_image = readImage(o.board_image, "--board-image");
  const Lens lens =
      old ? lensFrom(*old)
          : calibrateLens(listImages(o.chessboard, "--chessboard"), o.pattern, o.square);
  printLens(lens);
  const TableFit fit = fitTable(o, board_image, lens, marks);
  printFit(o, fit, lens, marks.board);
  if (fit.rms > kMaxBoardRms)
    unusable(cv::format(
        "--board-image: the line ends fit the board with an RMS error of %.1f px, "
        "over the %.0f px allowed: %s",
        fit.rms, kMaxBoardRms,
        o.line_ends.empty() ? "the lines found are not the board's, or the template's board is "
                              "not this one; give --line-ends"
                            : "check the order and values of --line-ends (see --help)"));
  writeCalibration(o.output, header(o, lens, fit, marks), lens, fit, marks);
  std::cout << "wrote " << o.output << "\n";
  return 0;
}

}  // namespace
}  // namespace calibrate

int calibrateCamera(const std::vector<std::string>& args) {
  try {
    const std::optional<calibrate::Options> options = calibrate::parseOptions(args);
    return options ? calibrate::run(*options) : 0;
  } catch (const calibrate::Failure& e) {
    std::cerr << "manip calibrate-camera: " << e.what() << "\n";
    return e.status();
  } catch (const boost::program_options::error& e) {
    std::cerr << "manip calibrate-camera: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const cv::Exception& e) {
    // OpenCV refuses what it cannot compute from these images (a degenerate set of views).
    std::cerr << "manip calibrate-camera: OpenCV could not use the images: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace manip::vision_tools
