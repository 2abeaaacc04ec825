// Seeded random boards for the benchmark and the tests: the scene to render and its truth, known
// from how it was made (which square each piece was put on, where), never from a reader.
#pragma once

#include <random>
#include <vector>

#include "manip/vision/board_reader.hpp"
#include "manip/vision/table_renderer.hpp"

namespace manip::vision {

struct TruePiece {
  PieceColour colour = PieceColour::none;
  Eigen::Vector2d position{0.0, 0.0};
  int square = -1;  // the square it was put on, -1 off the board
};

struct RandomBoard {
  TableScene scene;
  std::array<PieceColour, 9> squares{};
  std::vector<TruePiece> pieces;
  bool arm = false;  // the arm is in view (RandomBoardOptions::arm_share)
};

struct RandomBoardOptions {
  double off_centre = 0.010;  // m: a piece on a square lies up to this far from its centre
  int max_off_board = 4;      // pieces elsewhere on the table: 0..this many
  int max_distractors = 3;
  bool mast = true;  // the Hand/Eye's mast at (-0.03, 0), 0.5665 m tall
  // The share of frames with the Hand/Eye arm in view at random joint angles within its limits,
  // touching no piece (it would have pushed it): over the board it hides squares from the camera.
  double arm_share = 0.0;
};

// Each square empty, blue or green with equal chance; pieces off the board where the camera sees
// the whole of them, clear of the board, the mast and one another.
RandomBoard randomBoard(std::mt19937& rng, const CameraCalibration& calibration,
                        const RandomBoardOptions& options = {});

// The Hand/Eye's mast as a box to draw.
Box handEyeMast();

// The Hand/Eye arm's links as boxes to draw, at joint angles `joints` (rad), from the data sheet.
std::vector<Box> handEyeArm(const std::array<double, 3>& joints);

}  // namespace manip::vision
