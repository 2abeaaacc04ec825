// What the board reader's tests share: scenes whose truth is how they were made, and the
// judgement of a reading against that truth.
#pragma once

#include <gtest/gtest.h>

#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "manip/vision/random_board.hpp"
#include "test_support.hpp"

namespace manip::vision {

inline CameraCalibration handEyeCamera() {
  return CameraCalibration::load((test::sourceDir() / "config/handeye_camera.yaml").string());
}

// The square a table point is on, from the board's definition alone: -1 off the board.
inline int trueSquare(const BoardMarks& b, const Eigen::Vector2d& p) {
  for (int i = 0; i < 9; ++i) {
    const Eigen::Vector2d centre =
        b.centre + b.pitch * ((i % 3 - 1) * b.column_direction + (i / 3 - 1) * b.row_direction);
    const Eigen::Vector2d d = p - centre;
    if (std::abs(d.dot(b.column_direction)) < b.pitch / 2 &&
        std::abs(d.dot(b.row_direction)) < b.pitch / 2)
      return i;
  }
  return -1;
}

struct Scene {
  TableScene table;
  std::vector<TruePiece> pieces;
  std::array<PieceColour, 9> squares{};
};

inline Scene pieces(const CameraCalibration& c,
                    const std::vector<std::pair<PieceColour, Eigen::Vector2d>>& at) {
  Scene s;
  s.squares.fill(PieceColour::none);
  for (const auto& [colour, position] : at) {
    const int square = trueSquare(c.board, position);
    s.pieces.push_back({colour, position, square});
    if (square >= 0) s.squares[square] = colour;
    s.table.cylinders.push_back({position, c.piece_radius, c.piece_height,
                                 colour == PieceColour::blue ? palette::blue : palette::green});
  }
  s.table.boxes.push_back(handEyeMast());
  return s;
}

// Every square as made, and every piece found within `tolerance` of where it was put.
inline ::testing::AssertionResult readsAsMade(const BoardReading& reading,
                                              const std::array<PieceColour, 9>& squares,
                                              const std::vector<TruePiece>& truth,
                                              double tolerance) {
  if (!reading.ok) return ::testing::AssertionFailure() << "unreadable: " << reading.failure;
  for (int s = 0; s < 9; ++s)
    if (reading.squares[s] != squares[s])
      return ::testing::AssertionFailure()
             << "square " << s << " read " << toString(reading.squares[s]) << ", made "
             << toString(squares[s]);
  if (reading.pieces.size() != truth.size())
    return ::testing::AssertionFailure()
           << reading.pieces.size() << " pieces read, " << truth.size() << " made";
  for (const TruePiece& t : truth) {
    double nearest = 1e9;
    for (const PieceReading& p : reading.pieces)
      if (p.colour == t.colour) nearest = std::min(nearest, (p.position - t.position).norm());
    if (nearest > tolerance)
      return ::testing::AssertionFailure()
             << toString(t.colour) << " piece at (" << t.position.x() << ", " << t.position.y()
             << ") read " << nearest * 1e3 << " mm away";
  }
  return ::testing::AssertionSuccess();
}

// A failing frame, annotated, in the build tree, for a person to look at.
inline void saveForInspection(const std::string& name, const cv::Mat& annotated) {
  const auto file = test::binaryDir() / ("test_vision_" + name + ".png");
  cv::imwrite(file.string(), annotated);
  std::cerr << "annotated frame: " << file.string() << "\n";
}

}  // namespace manip::vision
