// The camera calibration file (docs/formats.md#camera-calibration-files). Every value is checked
// here, where its line is known, so a camera plugin or the board reader never meets a
// calibration it cannot use.
#include <Eigen/LU>
#include <cmath>

#include "config/yaml_reader.hpp"
#include "manip/camera.hpp"

namespace manip {
namespace {

HsvRange readRange(const YamlReader& r, const YAML::Node& node, const std::string& what) {
  r.rejectUnknownKeys(node, {"low", "high"}, what);
  HsvRange range;
  const auto low = r.numbers(r.required(node, "low", what), what + " 'low'", 3);
  const auto high = r.numbers(r.required(node, "high", what), what + " 'high'", 3);
  const int limits[3] = {179, 255, 255};
  for (int c = 0; c < 3; ++c) {
    range.low[c] = static_cast<int>(low[c]);
    range.high[c] = static_cast<int>(high[c]);
    if (low[c] != range.low[c] || high[c] != range.high[c] || range.low[c] < 0 ||
        range.high[c] < 0 || range.low[c] > limits[c] || range.high[c] > limits[c])
      r.fail(node, what + ": hue must be whole numbers in 0..179, saturation and value in 0..255");
    // Only hue wraps round (reds); an empty saturation or value range matches nothing.
    if (c > 0 && range.low[c] > range.high[c])
      r.fail(node, what + ": 'low' is above 'high' in saturation or value");
  }
  return range;
}

Eigen::Vector2d readDirection(const YamlReader& r, const YAML::Node& board,
                              const std::string& key) {
  const YAML::Node node = r.required(board, key, "board");
  const auto v = r.numbers(node, "board '" + key + "'", 2);
  const Eigen::Vector2d direction(v[0], v[1]);
  if (direction.norm() < 1e-9) r.fail(node, "board '" + key + "' must not be zero");
  return direction.normalized();
}

void readBoard(const YamlReader& r, const YAML::Node& board, BoardMarks& marks) {
  r.rejectUnknownKeys(board, {"centre", "pitch", "column_direction", "row_direction", "line_width"},
                      "board");
  const auto centre = r.numbers(r.required(board, "centre", "board"), "board 'centre'", 2);
  marks.centre = {centre[0], centre[1]};
  marks.pitch = r.positive(r.required(board, "pitch", "board"), "board 'pitch'");
  marks.column_direction = readDirection(r, board, "column_direction");
  marks.row_direction = readDirection(r, board, "row_direction");
  if (std::abs(marks.column_direction.dot(marks.row_direction)) > std::sin(M_PI / 180.0))
    r.fail(board["row_direction"],
           "board 'row_direction' must be perpendicular to "
           "'column_direction' (within 1 deg)");
  marks.line_width = r.positive(r.required(board, "line_width", "board"), "board 'line_width'");
  if (marks.line_width >= marks.pitch / 2)
    r.fail(board["line_width"], "board 'line_width' must be under half the pitch");
}

Eigen::Matrix3d readMatrix(const YamlReader& r, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 3) r.fail(node, what + " must be 3 rows of 3 numbers");
  Eigen::Matrix3d m;
  for (int row = 0; row < 3; ++row) {
    const auto values = r.numbers(node[row], what + " row " + std::to_string(row + 1), 3);
    for (int col = 0; col < 3; ++col) m(row, col) = values[col];
  }
  return m;
}

}  // namespace

CameraCalibration CameraCalibration::load(const std::string& file) {
  const YamlReader r(file);
  const YAML::Node root = r.load();
  if (!root || root.IsNull()) throw ConfigError(file, 1, 1, "the calibration file is empty");
  r.rejectUnknownKeys(
      root, {"image", "intrinsics", "distortion", "table_to_image", "board", "pieces", "colours"},
      "the calibration file");
  CameraCalibration c;
  c.file = file;

  const YAML::Node image = r.required(root, "image", "the calibration file");
  r.rejectUnknownKeys(image, {"width", "height"}, "image");
  c.width = r.integer(r.required(image, "width", "image"), "image 'width'");
  c.height = r.integer(r.required(image, "height", "image"), "image 'height'");
  if (c.width < 16 || c.height < 16 || c.width > 8192 || c.height > 8192)
    r.fail(image, "image size must be 16 to 8192 pixels each way");

  const YAML::Node k = r.required(root, "intrinsics", "the calibration file");
  r.rejectUnknownKeys(k, {"fx", "fy", "cx", "cy"}, "intrinsics");
  c.intrinsics << r.positive(r.required(k, "fx", "intrinsics"), "intrinsics 'fx'"), 0,
      r.number(r.required(k, "cx", "intrinsics"), "intrinsics 'cx'"), 0,
      r.positive(r.required(k, "fy", "intrinsics"), "intrinsics 'fy'"),
      r.number(r.required(k, "cy", "intrinsics"), "intrinsics 'cy'"), 0, 0, 1;

  if (const YAML::Node d = root["distortion"]) {
    const auto values = r.numbers(d, "'distortion' (k1 k2 p1 p2 k3)", 5);
    std::copy(values.begin(), values.end(), c.distortion.begin());
  }

  const YAML::Node h = r.required(root, "table_to_image", "the calibration file");
  c.table_to_image = readMatrix(r, h, "'table_to_image'");
  if (std::abs(c.table_to_image.determinant()) < 1e-12 * std::pow(c.table_to_image.norm(), 3))
    r.fail(h, "'table_to_image' is singular: it does not map the table plane to the image");
  // A homography is defined up to its scale, the sign included: make points in front positive.
  if ((c.table_to_image * c.board.centre.homogeneous()).z() < 0) c.table_to_image *= -1.0;

  readBoard(r, r.required(root, "board", "the calibration file"), c.board);
  if (const YAML::Node pieces = root["pieces"]) {
    r.rejectUnknownKeys(pieces, {"radius", "height"}, "pieces");
    c.piece_radius = r.positive(r.required(pieces, "radius", "pieces"), "pieces 'radius'");
    c.piece_height = r.positive(r.required(pieces, "height", "pieces"), "pieces 'height'");
  }

  const YAML::Node colours = r.required(root, "colours", "the calibration file");
  r.rejectUnknownKeys(colours, {"lines", "blue", "green"}, "colours");
  c.lines = readRange(r, r.required(colours, "lines", "colours"), "colours 'lines'");
  c.blue = readRange(r, r.required(colours, "blue", "colours"), "colours 'blue'");
  c.green = readRange(r, r.required(colours, "green", "colours"), "colours 'green'");

  // The board's corners must land in the image, or the homography is for another table.
  for (const Eigen::Vector2d& corner :
       {c.board.square(0), c.board.square(2), c.board.square(6), c.board.square(8)}) {
    const Eigen::Vector3d p = c.table_to_image * corner.homogeneous();
    if (p.z() <= 1e-12 || p.x() / p.z() < 0 || p.y() / p.z() < 0 || p.x() / p.z() >= c.width ||
        p.y() / p.z() >= c.height)
      r.fail(h, "'table_to_image' puts the board's corner square at (" +
                    std::to_string(corner.x()) + ", " + std::to_string(corner.y()) +
                    ") outside the " + std::to_string(c.width) + " x " + std::to_string(c.height) +
                    " image");
  }
  return c;
}

}  // namespace manip
