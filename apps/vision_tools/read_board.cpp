// `manip read-board IMAGE|FOLDER... --calibration FILE [--json] [--annotate DIR]`: the board
// reader on any image: a photo of a table, a folder of a camera's frames, a game's recording.
#include <algorithm>
#include <boost/program_options.hpp>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "cli.hpp"
#include "manip/vision/board_reader.hpp"
#include "manip/vision/image_files.hpp"
#include "manip/vision/reading_json.hpp"
#include "tools.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace manip::vision_tools {
namespace {

constexpr int kRead = 0, kUnreadable = 1, kBadInput = 2, kOutputLost = 3;

// The images named: files as given, folders' image files in name order. Throws Error for a
// path that is not there and for a folder without images.
std::vector<std::string> imagesNamed(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& path : paths) {
    std::error_code error;
    if (fs::is_directory(path, error)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::directory_iterator(path))
        if (entry.is_regular_file() && vision::isImageFile(entry.path()))
          found.push_back(entry.path().string());
      if (found.empty()) throw Error(path + ": the folder has no image files (.png, .jpg, ...)");
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::exists(path, error)) {
      out.push_back(path);
    } else {
      throw Error(path + ": no such file or folder");
    }
  }
  return out;
}

// Three rows of the board, "B" blue, "G" green, "?" unknown, "." empty.
std::string boardText(const vision::BoardReading& reading) {
  std::string text;
  for (int square = 0; square < 9; ++square) {
    const vision::PieceColour c = reading.squares[square];
    text += c == vision::PieceColour::blue      ? 'B'
            : c == vision::PieceColour::green   ? 'G'
            : c == vision::PieceColour::unknown ? '?'
                                                : '.';
    text += square % 3 == 2 ? (square == 8 ? "" : " / ") : " ";
  }
  return text;
}

// The image's pixels as the reader takes them; an empty Mat and `why` when they cannot be had.
cv::Mat loadImage(const std::string& file, std::string& why) {
  std::error_code error;
  if (fs::file_size(file, error) == 0 && !error) {
    why = "the file is empty";
    return {};
  }
  cv::Mat image = cv::imread(file, cv::IMREAD_COLOR);
  if (image.empty()) why = "not an image OpenCV can decode (PNG, JPEG, BMP, PPM, TIFF, WebP)";
  return image;
}

// The reading of one image, printed; false when its annotated copy cannot be written.
bool readOne(const vision::BoardReader& reader, const std::string& file, bool json,
             const std::string& annotate, int& status) {
  std::string why;
  const cv::Mat image = loadImage(file, why);
  vision::BoardReading reading;
  if (image.empty())
    reading.failure = why;
  else
    reading = reader.read(image);
  if (!reading.ok) status = kUnreadable;
  if (json)
    std::cout << vision::readingJson(file, reading) << "\n";
  else if (reading.ok)
    std::cout << file << ": " << boardText(reading) << "  confidence "
              << cv::format("%.2f", reading.confidence) << "\n";
  else
    std::cout << file << ": unreadable: " << reading.failure << "\n";
  if (annotate.empty() || image.empty()) return true;
  // The whole name: a.png and a.jpg, read together, do not overwrite each other.
  const fs::path out = fs::path(annotate) / (fs::path(file).filename().string() + ".read.png");
  if (cv::imwrite(out.string(), reader.annotate(image, reading))) return true;
  std::cerr << "manip read-board: cannot write " << out.string() << "\n";
  return false;
}

}  // namespace

int readBoard(const std::vector<std::string>& args) {
  po::options_description options(
      "manip read-board IMAGE|FOLDER... --calibration FILE: read the board in each image");
  options.add_options()("help,h", "this help")("calibration", po::value<std::string>(),
                                               "the camera's calibration file (required)")(
      "json", "one JSON object a line, one line per image, in the order given")(
      "annotate", po::value<std::string>(),
      "write each image with what was read drawn on it into this folder, as NAME.EXT.read.png")(
      "images", po::value<std::vector<std::string>>(), "images or folders of images");
  po::positional_options_description positional;
  positional.add("images", -1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "manip read-board: " << e.what() << "\n" << options;
    return kBadInput;
  }
  if (vm.count("help")) {
    std::cout << options;
    return kRead;
  }
  if (!vm.count("calibration") || !vm.count("images")) {
    std::cerr << "manip read-board: needs one or more images and --calibration FILE\n" << options;
    return kBadInput;
  }
  std::vector<std::string> images;
  std::unique_ptr<vision::BoardReader> reader;
  try {
    images = imagesNamed(vm["images"].as<std::vector<std::string>>());
    reader = std::make_unique<vision::BoardReader>(
        CameraCalibration::load(vm["calibration"].as<std::string>()));
  } catch (const Error& e) {
    std::cerr << "manip read-board: " << e.what() << "\n";
    return kBadInput;
  }
  const std::string annotate = vm.count("annotate") ? vm["annotate"].as<std::string>() : "";
  std::error_code error;
  if (!annotate.empty() && !fs::is_directory(annotate, error)) {
    std::cerr << "manip read-board: --annotate " << annotate << ": no such folder\n";
    return kBadInput;
  }
  int status = kRead;
  for (const std::string& file : images)
    if (!readOne(*reader, file, vm.count("json") > 0, annotate, status)) return kOutputLost;
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "manip read-board: cannot write to standard output\n";
    return kOutputLost;
  }
  return status;
}

}  // namespace manip::vision_tools
