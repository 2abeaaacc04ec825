// The calibration file that `manip calibrate-camera` writes, in the documented format, checked
// by loading it back before it takes the place of the file named.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calibrate_camera.hpp"

namespace manip::vision_tools::calibrate {
namespace {

std::string number(double value) {
  if (value == 0) return "0";  // not "-0"
  std::ostringstream text;
  text.precision(10);  // far below a thousandth of a pixel
  text << value;
  return text.str();
}

std::string numbers(std::initializer_list<double> values) {
  std::string text = "[";
  for (double v : values) text += (text.size() > 1 ? ", " : "") + number(v);
  return text + "]";
}

std::string range(const HsvRange& r) {
  return "{ low: " + numbers({double(r.low[0]), double(r.low[1]), double(r.low[2])}) +
         ", high: " + numbers({double(r.high[0]), double(r.high[1]), double(r.high[2])}) + " }";
}

// `text` as comment lines of up to 100 columns, continuations indented. A newline in a file
// name must not end the comment.
void comment(std::ostream& out, std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  std::istringstream words(text);
  std::string word, line = "#";
  while (words >> word) {
    if (line.size() > 4 && line.size() + 1 + word.size() > 100) {
      out << line << "\n";
      line = "#  ";
    }
    line += " " + word;
  }
  out << line << "\n";
}

void writeYaml(std::ostream& out, const Lens& lens, const TableFit& fit,
               const CameraCalibration& marks) {
  const cv::Matx33d& k = lens.camera;
  const std::array<double, 5>& d = lens.distortion;
  const cv::Matx33d& h = fit.table_to_image;
  const BoardMarks& b = marks.board;
  out << "image: { width: " << lens.size.width << ", height: " << lens.size.height << " }\n"
      << "intrinsics: { fx: " << number(k(0, 0)) << ", fy: " << number(k(1, 1))
      << ", cx: " << number(k(0, 2)) << ", cy: " << number(k(1, 2)) << " }\n"
      << "# distortion: k1, k2, p1, p2, k3 (OpenCV)\n"
      << "distortion: " << numbers({d[0], d[1], d[2], d[3], d[4]}) << "\n"
      << "table_to_image:  # table (x, y) in metres to undistorted pixels\n";
  for (int row = 0; row < 3; ++row)
    out << "  - " << numbers({h(row, 0), h(row, 1), h(row, 2)}) << "\n";
  out << "board:\n"
      << "  centre: " << numbers({b.centre.x(), b.centre.y()}) << "\n"
      << "  pitch: " << number(b.pitch) << "\n"
      << "  column_direction: " << numbers({b.column_direction.x(), b.column_direction.y()}) << "\n"
      << "  row_direction: " << numbers({b.row_direction.x(), b.row_direction.y()}) << "\n"
      << "  line_width: " << number(b.line_width) << "\n"
      << "pieces: { radius: " << number(marks.piece_radius)
      << ", height: " << number(marks.piece_height) << " }\n"
      << "colours:  # OpenCV HSV: hue 0..179, saturation and value 0..255\n"
      << "  lines: " << range(marks.lines) << "\n"
      << "  blue: " << range(marks.blue) << "\n"
      << "  green: " << range(marks.green) << "\n";
}

}  // namespace

void writeCalibration(const std::string& file, const std::vector<std::string>& header,
                      const Lens& lens, const TableFit& fit, const CameraCalibration& marks) {
  const std::string partial = file + ".partial";
  {
    std::ofstream out(partial);
    for (const std::string& line : header) comment(out, line);
    writeYaml(out, lens, fit, marks);
    if (!out.flush()) badInput("--output: cannot write '" + partial + "'");
  }
  std::error_code ignored;
  try {
    CameraCalibration::load(partial);
  } catch (const std::exception& e) {
    std::filesystem::remove(partial, ignored);
    unusable(std::string("the calibration made is not one the board reader accepts: ") + e.what());
  }
  std::error_code error;
  std::filesystem::rename(partial, file, error);
  if (error) {
    std::filesystem::remove(partial, ignored);
    badInput("--output: cannot write '" + file + "': " + error.message());
  }
}

}  // namespace manip::vision_tools::calibrate
