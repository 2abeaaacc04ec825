// Step 5 of the board reader: the squares it cannot see (board_reader.hpp). An empty square is
// only empty when the reader saw its table: a square covered by the arm, a hand, a glare that
// washes the colour out or a blob the reader cannot explain may hide a piece, and a robot that
// believes it empty puts a second piece on top of it. Such a square is `unknown`.
#include <algorithm>
#include <cmath>

#include "manip/vision/board_reader.hpp"
#include "reader_detail.hpp"

namespace manip::vision {
namespace {

using detail::apply;
using detail::format;

constexpr int kSamples = 10;  // per side of a square: 100 points of its table each

bool inside(const HsvRange& range, const cv::Vec3b& hsv) {
  const bool hue = range.low[0] <= range.high[0]
                       ? hsv[0] >= range.low[0] && hsv[0] <= range.high[0]
                       : hsv[0] >= range.low[0] || hsv[0] <= range.high[0];
  return hue && hsv[1] >= range.low[1] && hsv[1] <= range.high[1] && hsv[2] >= range.low[2] &&
         hsv[2] <= range.high[2];
}

// The table's colour in this frame: each channel's median over the samples that are no mark's.
cv::Vec3d medianColour(std::vector<cv::Vec3b> pixels) {
  cv::Vec3d out(0, 0, 0);
  if (pixels.empty()) return out;
  for (int c = 0; c < 3; ++c) {
    std::vector<int> channel;
    for (const cv::Vec3b& p : pixels) channel.push_back(p[c]);
    std::nth_element(channel.begin(), channel.begin() + channel.size() / 2, channel.end());
    out[c] = channel[channel.size() / 2];
  }
  return out;
}

// The table as lit here: about its colour (chromaticity within 0.08, summed over the channels),
// up to a fifth brighter. A glare that lifts the table a fifth has taken a piece's colour below
// the reader's (a blue piece under a glare of 0.8 towards white keeps a saturation of 35, under
// the 45 that reads blue). Darker than 0.45 of it, a shadow keeps the table's colour closely
// (within 0.035: light is taken away from each channel alike), a dark grey arm over a pale
// table does not quite (0.05); darker than a quarter, nothing is told apart.
bool tableLike(const cv::Vec3b& bgr, const cv::Vec3d& table) {
  const double sum = bgr[0] + bgr[1] + bgr[2] + 1e-9, table_sum = table[0] + table[1] + table[2];
  const double brightness = sum / std::max(1.0, table_sum);
  if (brightness < 0.25 || brightness > 1.2) return false;
  double chroma = 0;
  for (int c = 0; c < 3; ++c) chroma += std::abs(bgr[c] / sum - table[c] / table_sum);
  return chroma < (brightness < 0.45 ? 0.035 : 0.08);
}

}  // namespace

cv::Point2d BoardReader::distort(const cv::Point2d& pixel) const {
  if (!distorted_) return pixel;
  const double x = (pixel.x - intrinsics_(0, 2)) / intrinsics_(0, 0),
               y = (pixel.y - intrinsics_(1, 2)) / intrinsics_(1, 1);
  const double r2 = x * x + y * y, k1 = distortion_[0], k2 = distortion_[1], p1 = distortion_[2],
               p2 = distortion_[3], k3 = distortion_[4];
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
               yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
  return {xd * intrinsics_(0, 0) + intrinsics_(0, 2), yd * intrinsics_(1, 1) + intrinsics_(1, 2)};
}

void BoardReader::markUnseenSquares(const cv::Mat& bgr, const cv::Mat& hsv,
                                    const cv::Matx33d& correction, BoardReading& reading) const {
  const BoardMarks& b = calibration_.board;
  const cv::Matx33d board_to_image = table_to_image_ * correction.inv();
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  // Samples inset from the lines, which are drawn marks, not the square's table.
  const double inset = (b.line_width / 2 + 0.003) / b.pitch;
  std::array<std::vector<cv::Point>, 9> samples;
  std::array<int, 9> out_of_view{};
  std::vector<cv::Vec3b> plain;
  for (int square = 0; square < 9; ++square)
    for (int i = 0; i < kSamples; ++i)
      for (int j = 0; j < kSamples; ++j) {
        const double u = -0.5 + inset + (1 - 2 * inset) * (i + 0.5) / kSamples,
                     v = -0.5 + inset + (1 - 2 * inset) * (j + 0.5) / kSamples;
        const Eigen::Vector2d table =
            b.square(square) + b.pitch * (u * b.column_direction + v * b.row_direction);
        const cv::Point2d pixel = distort(apply(board_to_image, {table.x(), table.y()}));
        const cv::Point at(cvRound(pixel.x), cvRound(pixel.y));
        if (!frame.contains(at)) {
          ++out_of_view[square];
          continue;
        }
        samples[square].push_back(at);
        const cv::Vec3b h = hsv.at<cv::Vec3b>(at);
        if (!inside(calibration_.lines, h) && !inside(calibration_.blue, h) &&
            !inside(calibration_.green, h))
          plain.push_back(bgr.at<cv::Vec3b>(at));
      }
  const cv::Vec3d table = medianColour(std::move(plain));
  // A piece's colour is explained near a piece read, anywhere its top or side can show.
  const double piece_reach = 2.2 * calibration_.piece_radius * pixels_per_metre_;
  auto nearPiece = [&](const cv::Point& at) {
    return std::any_of(reading.pieces.begin(), reading.pieces.end(), [&](const PieceReading& p) {
      return cv::norm(cv::Point2d(at) - p.pixel) < piece_reach;
    });
  };
  for (int square = 0; square < 9; ++square) {
    if (reading.squares[square] != PieceColour::none) continue;
    const bool cut = reading.unseen[square] >= 1.0;  // a blob on it cut by the image's edge
    int unexplained = cut ? kSamples * kSamples : out_of_view[square];
    for (const cv::Point& at : samples[square]) {
      const cv::Vec3b h = hsv.at<cv::Vec3b>(at);
      if (inside(calibration_.lines, h)) continue;
      if (inside(calibration_.blue, h) || inside(calibration_.green, h)) {
        unexplained += !nearPiece(at);
        continue;
      }
      unexplained += !tableLike(bgr.at<cv::Vec3b>(at), table);
    }
    const double share = std::min(1.0, static_cast<double>(unexplained) / (kSamples * kSamples));
    reading.unseen[square] = share;
    // A whole piece covers a fifth of its square; a piece 70% hidden is no longer found.
    if (share > kUnseenShare) {
      reading.squares[square] = PieceColour::unknown;
      reading.notes.push_back("square " + std::to_string(square) +
                              format(" unknown: %.0f%% of it is hidden or unlike the table "
                                     "(the arm, a hand, glare?)",
                                     100 * share));
    }
  }
}

}  // namespace manip::vision
