// Step 3 of the board reader: the pieces in one colour's mask (board_reader.hpp).
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "manip/vision/board_reader.hpp"
#include "reader_detail.hpp"

namespace manip::vision {
namespace {

using detail::apply;
using detail::colourMask;
using detail::format;

// The centres of `count` touching pieces in one blob: k-means on its pixels, started from
// equal slices along the blob's long axis so that the same blob always splits the same way.
std::vector<cv::Point2d> splitBlob(const std::vector<cv::Point>& contour, const cv::Moments& m,
                                   int count) {
  const cv::Rect box = cv::boundingRect(contour);
  cv::Mat inside = cv::Mat::zeros(box.size(), CV_8U);
  cv::drawContours(inside, std::vector<std::vector<cv::Point>>{contour}, 0, 255, cv::FILLED,
                   cv::LINE_8, cv::noArray(), 0, -box.tl());
  std::vector<cv::Point> pixels;
  cv::findNonZero(inside, pixels);
  cv::Mat points(static_cast<int>(pixels.size()), 2, CV_32F);
  const double axis = 0.5 * std::atan2(2 * m.mu11, m.mu20 - m.mu02);
  std::vector<std::pair<double, int>> along;
  for (int k = 0; k < points.rows; ++k) {
    points.at<float>(k, 0) = static_cast<float>(pixels[k].x + box.x);
    points.at<float>(k, 1) = static_cast<float>(pixels[k].y + box.y);
    along.emplace_back(pixels[k].x * std::cos(axis) + pixels[k].y * std::sin(axis), k);
  }
  std::sort(along.begin(), along.end());
  cv::Mat labels(points.rows, 1, CV_32S);
  for (int k = 0; k < points.rows; ++k)
    labels.at<int>(along[k].second) = static_cast<int>(static_cast<long>(k) * count / points.rows);
  cv::Mat centres;
  cv::kmeans(points, count, labels,
             cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 30, 0.05), 1,
             cv::KMEANS_USE_INITIAL_LABELS, centres);
  std::vector<cv::Point2d> out;
  for (int c = 0; c < count; ++c)
    out.emplace_back(centres.at<float>(c, 0), centres.at<float>(c, 1));
  return out;
}

}  // namespace

std::vector<std::vector<cv::Point>> BoardReader::withoutThinParts(
    const std::vector<cv::Point>& contour) const {
  // An opening with a disc of about a piece's radius: a pen (9 mm wide) goes, a piece (37 mm)
  // stays, shrunk and grown back to nearly its shape.
  const int size = std::max(3, cvRound(calibration_.piece_radius * pixels_per_metre_) | 1);
  const cv::Rect box = cv::boundingRect(contour);
  const cv::Rect room(box.x - size, box.y - size, box.width + 2 * size, box.height + 2 * size);
  cv::Mat inside = cv::Mat::zeros(room.size(), CV_8U);
  cv::drawContours(inside, std::vector<std::vector<cv::Point>>{contour}, 0, 255, cv::FILLED,
                   cv::LINE_8, cv::noArray(), 0, -room.tl());
  cv::morphologyEx(inside, inside, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size)));
  std::vector<std::vector<cv::Point>> parts;
  cv::findContours(inside, parts, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, room.tl());
  return parts;
}

double BoardReader::pieceArea(const cv::Point2d& pixel) const {
  // A piece here shows its top and, the farther from below the camera, more of its side.
  const cv::Point2d centre = apply(image_to_piece_middle_, undistort(pixel));
  std::vector<cv::Point2f> outline;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * M_PI * k / 24;
    const cv::Point2d p =
        centre + calibration_.piece_radius * cv::Point2d(std::cos(a), std::sin(a));
    outline.push_back(apply(table_to_image_, p));
    outline.push_back(apply(piece_top_to_image_, p));
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(outline, hull);
  return cv::contourArea(hull);
}

void BoardReader::findPieces(const cv::Mat& hsv, const HsvRange& range, PieceColour colour,
                             const cv::Matx33d& correction, BoardReading& reading) const {
  cv::Mat& mask = scratch_.pieces;
  colourMask(hsv, range, mask);
  static const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3));
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<bool> recovered(contours.size(), false);
  for (size_t c = 0; c < contours.size(); ++c) {
    const std::vector<cv::Point> contour = contours[c];
    const cv::Moments m = cv::moments(contour);
    if (m.m00 < 0.25 * piece_area_px_) continue;  // speckle
    // A blob the image's edge cuts cannot be located: its enclosing circle is the cut's, up to
    // 17 mm off on the mast camera (manip-vision-bench --view mast). Better unseen than wrong.
    const cv::Rect bounds = cv::boundingRect(contour);
    if (bounds.x <= 1 || bounds.y <= 1 || bounds.br().x >= mask.cols - 1 ||
        bounds.br().y >= mask.rows - 1) {
      reading.notes.push_back(std::string("a ") + toString(colour) +
                              format(" blob cut by the image's edge at (%.0f, %.0f): not located",
                                     bounds.x + bounds.width / 2.0,
                                     bounds.y + bounds.height / 2.0));
      // On a square, it may be that square's piece: the square is not seen (step 5).
      double margin = 0.0;
      const int square = squareOf(
          toTable(image_to_piece_middle_, correction, {m.m10 / m.m00, m.m01 / m.m00}), &margin);
      if (square >= 0) reading.unseen[square] = 1.0;
      continue;
    }
    const double visible = m.m00 / pieceArea({m.m10 / m.m00, m.m01 / m.m00});
    if (visible < 0.3 || visible > 3.5) continue;  // speckle, or a sheet of that colour
    // What is left of a long blob after the opening is a piece only if nearly a whole one: the
    // rounded end of a pen is not (manip-vision-bench seed 2, frame 33).
    if (recovered[c] && visible < 0.7) continue;
    // Pieces pushed together (a sweep does) make one blob of two or three pieces' area.
    const int count = visible > 1.6 ? std::min(3, static_cast<int>(std::lround(visible))) : 1;
    const cv::RotatedRect box = cv::minAreaRect(contour);
    const double elongation = std::max(box.size.width, box.size.height) /
                              std::max(1.0f, std::min(box.size.width, box.size.height));
    if (elongation > (count == 1 ? 2.2 : count + 0.6)) {  // a pen, or a piece touching one
      if (!recovered[c])
        for (auto& part : withoutThinParts(contour)) {
          contours.push_back(std::move(part));
          recovered.push_back(true);
        }
      continue;
    }
    std::vector<cv::Point2d> centres;
    if (count > 1) {
      centres = splitBlob(contour, m, count);
    } else if (visible >= 0.85) {
      centres.emplace_back(m.m10 / m.m00, m.m01 / m.m00);
    } else {  // partly hidden: the visible part's enclosing circle is the whole piece's outline
      cv::Point2f centre;
      float radius;
      cv::minEnclosingCircle(contour, centre, radius);
      centres.emplace_back(centre);
    }
    for (const cv::Point2d& centre : centres) {
      PieceReading piece;
      piece.colour = colour;
      piece.visible = visible / count;
      piece.pixel = centre;
      piece.position = toTable(image_to_piece_middle_, correction, piece.pixel);
      double margin = 0.0;
      piece.square = squareOf(piece.position, &margin);
      const std::string where = toString(colour) + format(" piece at (%.3f, %.3f)",
                                                          piece.position.x(), piece.position.y());
      if (recovered[c]) {
        reading.notes.push_back(where + " touches something long of its colour (a pen?)");
        reading.confidence = std::min(reading.confidence, 0.7);
      }
      if (count > 1) {
        reading.notes.push_back(where +
                                format(" touches %.0f other piece(s): blob split", count - 1));
        reading.confidence = std::min(reading.confidence, 0.5);
      } else if (visible < 0.85) {
        reading.notes.push_back(where + format(" is %.0f%% hidden", 100 * (1 - visible)));
        reading.confidence = std::min(reading.confidence, std::max(0.3, visible));
      }
      if (margin < 0.12) {  // within 9 mm of a cell's border: which square is a guess
        reading.notes.push_back(where + (piece.square >= 0 ? " is on a line between squares"
                                                           : " is at the board's edge"));
        reading.confidence = std::min(reading.confidence, 0.5);
      }
      reading.pieces.push_back(piece);
    }
  }
}

}  // namespace manip::vision
