// The homography from the table to the undistorted image, from the board's line ends: their
// table coordinates follow from the board marks, their pixels are given or found.
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "calibrate_camera.hpp"

namespace manip::vision_tools::calibrate {
namespace {

cv::Point2d toPoint(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

cv::Point2d applyHomography(const cv::Matx33d& h, const cv::Point2d& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

cv::Matx33d homography(const std::vector<cv::Point2d>& table,
                       const std::vector<cv::Point2d>& pixels) {
  // Every point counts (no RANSAC): there are only four to eight, and the residual check
  // afterwards refuses a fit that one bad point spoils.
  cv::Mat h = cv::findHomography(table, pixels, 0);
  if (h.empty() || std::abs(h.at<double>(2, 2)) < 1e-12 * cv::norm(h))
    unusable("the line ends give no homography: they are degenerate (in a line, or repeated)");
  h /= h.at<double>(2, 2);
  return cv::Matx33d(h);
}

double rmsError(const cv::Matx33d& h, const std::vector<cv::Point2d>& table,
                const std::vector<cv::Point2d>& pixels) {
  double sum = 0;
  for (size_t i = 0; i < table.size(); ++i)
    sum += std::pow(cv::norm(applyHomography(h, table[i]) - pixels[i]), 2);
  return std::sqrt(sum / static_cast<double>(table.size()));
}

// Whether the homography is that of a camera above the table (z up) looking at it. H is
// K [r1 r2 t] up to scale; of the scales, the one that puts the board in front of the camera
// gives the camera's centre C = -R^T t, whose height is -r3 . t with r3 = r1 x r2. A board seen
// in a mirror, or its line ends named in mirrored order, puts the camera below it.
bool cameraAbove(const cv::Matx33d& h, const cv::Matx33d& camera, const cv::Point2d& centre) {
  const cv::Matx33d m = camera.inv() * h;
  const cv::Vec3d c1(m(0, 0), m(1, 0), m(2, 0)), c2(m(0, 1), m(1, 1), m(2, 1));
  const cv::Vec3d c3(m(0, 2), m(1, 2), m(2, 2));
  double scale = 1.0 / cv::norm(c1);
  if ((m * cv::Vec3d(centre.x, centre.y, 1.0))[2] < 0) scale = -scale;
  const cv::Vec3d r1 = c1 * scale, r2 = c2 * scale, t = c3 * scale;
  return -r1.cross(r2).dot(t) > 0;
}

// The squares' centres, where a homography puts them (pixels).
std::vector<cv::Point2d> squaresSeen(const cv::Matx33d& h, const BoardMarks& board) {
  std::vector<cv::Point2d> seen;
  for (int s = 0; s < 9; ++s) seen.push_back(applyHomography(h, toPoint(board.square(s))));
  return seen;
}

// Line `which`'s end nearer line `other`: lines 0 and 1 start beside line 2, lines 2 and 3
// beside line 0 (lineEndsOnTable).
cv::Point2d firstEnd(const FoundLine& which, const FoundLine& other) {
  const cv::Point2d n(-other.direction.y, other.direction.x);
  const double d0 = std::abs(n.dot(which.ends[0] - other.point));
  const double d1 = std::abs(n.dot(which.ends[1] - other.point));
  return d0 <= d1 ? which.ends[0] : which.ends[1];
}

// The eight line ends when the lines found are named `named` (lines 0, 1, 2, 3).
std::vector<cv::Point2d> endsInOrder(const std::array<FoundLine, 4>& named) {
  std::vector<cv::Point2d> ends;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d first = firstEnd(named[k], named[k < 2 ? 2 : 0]);
    const cv::Point2d second = first == named[k].ends[0] ? named[k].ends[1] : named[k].ends[0];
    ends.push_back(first);
    ends.push_back(second);
  }
  return ends;
}

}  // namespace

std::array<cv::Point2d, 8> lineEndsOnTable(const BoardMarks& board) {
  std::array<cv::Point2d, 8> ends;
  for (int k = 0; k < 4; ++k) {
    const double side = k % 2 == 0 ? -0.5 : 0.5;
    const Eigen::Vector2d across = k < 2 ? board.row_direction : board.column_direction;
    const Eigen::Vector2d along = k < 2 ? board.column_direction : board.row_direction;
    const Eigen::Vector2d middle = board.centre + side * board.pitch * across;
    ends[2 * k] = toPoint(middle - 1.5 * board.pitch * along);
    ends[2 * k + 1] = toPoint(middle + 1.5 * board.pitch * along);
  }
  return ends;
}

TableFit fitGivenEnds(const std::vector<cv::Point2d>& ends, const BoardMarks& board,
                      const Lens& lens) {
  const std::array<cv::Point2d, 8> all = lineEndsOnTable(board);
  std::vector<cv::Point2d> table;
  for (size_t i = 0; i < ends.size(); ++i) table.push_back(all[ends.size() == 8 ? i : 2 * i]);
  const std::vector<cv::Point2d> pixels = lens.undistort(ends);
  TableFit fit;
  fit.table_to_image = homography(table, pixels);
  fit.ends = ends;
  fit.rms = rmsError(fit.table_to_image, table, pixels);
  if (!cameraAbove(fit.table_to_image, lens.camera, toPoint(board.centre)))
    badInput(
        "--line-ends: the ends as given put the camera below the table: their order is that "
        "of the board mirrored (such as lines 0 and 1 given as lines 2 and 3); see --help for "
        "the order");
  return fit;
}

TableFit fitFoundLines(const std::array<FoundLine, 4>& lines, const BoardMarks& board,
                       const Lens& lens, const cv::Matx33d& prior, cv::Size prior_size) {
  const std::array<cv::Point2d, 8> all = lineEndsOnTable(board);
  const std::vector<cv::Point2d> table(all.begin(), all.end());
  // The prior's image scaled to this image: a template for another resolution still says
  // which way round the board is.
  const cv::Matx33d scale(static_cast<double>(lens.size.width) / prior_size.width, 0, 0, 0,
                          static_cast<double>(lens.size.height) / prior_size.height, 0, 0, 0, 1);
  const std::vector<cv::Point2d> expected = squaresSeen(scale * prior, board);
  TableFit best;
  double best_distance = std::numeric_limits<double>::infinity();
  // The '#' looks the same turned by quarter turns and mirrored: which pair is lines 0 and 1,
  // and which line of each pair comes first.
  for (int naming = 0; naming < 8; ++naming) {
    const int first_pair = naming & 1 ? 2 : 0, second_pair = 2 - first_pair;
    const int a = naming & 2 ? 1 : 0, b = naming & 4 ? 1 : 0;
    const std::array<FoundLine, 4> named{lines[first_pair + a], lines[first_pair + 1 - a],
                                         lines[second_pair + b], lines[second_pair + 1 - b]};
    const std::vector<cv::Point2d> pixels = endsInOrder(named);
    const cv::Matx33d h = homography(table, pixels);
    if (!cameraAbove(h, lens.camera, toPoint(board.centre))) continue;
    const std::vector<cv::Point2d> seen = squaresSeen(h, board);
    double distance = 0;
    for (int s = 0; s < 9; ++s) distance += cv::norm(seen[s] - expected[s]);
    if (distance >= best_distance) continue;
    best_distance = distance;
    best.table_to_image = h;
    best.ends = lens.distort(pixels);
    best.rms = rmsError(h, table, pixels);
  }
  if (!std::isfinite(best_distance))
    unusable("--board-image: no naming of the lines found puts the camera above the table");
  return best;
}

}  // namespace manip::vision_tools::calibrate
