// What the reader saw, drawn on the image it read: for the game's record and for a person
// checking a camera set-up.
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "manip/vision/board_reader.hpp"

namespace manip::vision {

cv::Mat BoardReader::annotate(const cv::Mat& image, const BoardReading& reading) const {
  cv::Mat out = image.clone();
  const cv::Scalar yellow(0, 230, 255), red(0, 0, 255), white(255, 255, 255), black(0, 0, 0);
  auto project = [&](const Eigen::Vector2d& table) {
    const cv::Vec3d p = table_to_image_ * cv::Vec3d(table.x(), table.y(), 1.0);
    return cv::Point2d(p[0] / p[2], p[1] / p[2]);
  };
  auto text = [&](const std::string& words, cv::Point at, const cv::Scalar& colour) {
    cv::putText(out, words, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 3, cv::LINE_AA);
    cv::putText(out, words, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
  };
  if (reading.lines_found == 4)
    for (int k = 0; k < 4; ++k) cv::circle(out, reading.corners[k], 4, yellow, 2, cv::LINE_AA);
  for (int square = 0; square < 9; ++square) {
    const cv::Point2d centre = project(calibration_.board.square(square));
    const PieceColour seen = reading.squares[square];
    const char* mark = seen == PieceColour::blue      ? "B"
                       : seen == PieceColour::green   ? "G"
                       : seen == PieceColour::unknown ? "?"
                                                      : "";
    text(std::to_string(square) + mark, cv::Point(cvRound(centre.x) - 8, cvRound(centre.y) + 5),
         yellow);
  }
  for (const PieceReading& piece : reading.pieces) {
    const double r = calibration_.piece_radius * pixels_per_metre_;
    cv::circle(out, piece.pixel, cvRound(r), piece.colour == PieceColour::blue ? white : red, 1,
               cv::LINE_AA);
    cv::drawMarker(out, piece.pixel, white, cv::MARKER_CROSS, 8, 1);
  }
  char summary[80];
  std::snprintf(summary, sizeof summary, "confidence %.2f, %d of 4 lines, %zu pieces",
                reading.confidence, reading.lines_found, reading.pieces.size());
  text(reading.ok ? summary : "unreadable: " + reading.failure, {8, 18}, reading.ok ? white : red);
  int y = 36;
  for (const std::string& note : reading.notes) {
    if (y > out.rows - 10) break;
    text(note, {8, y}, yellow);
    y += 16;
  }
  return out;
}

}  // namespace manip::vision
