// Scenes used by tests and benchmarks: the tic-tac-toe table of the data sheet, and clutter.
#pragma once

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "manip/collision_world.hpp"

namespace manip::test {

// Board square centres in the base frame (the Hand/Eye data sheet: docs/architecture.md), metres.
inline constexpr std::array<double, 9> kSquareX = {0.336, 0.280, 0.230, 0.280, 0.230,
                                                   0.175, 0.230, 0.175, 0.124};
inline constexpr std::array<double, 9> kSquareY = {-0.230, -0.280, -0.336, -0.175, -0.230,
                                                   -0.280, -0.125, -0.175, -0.230};
inline constexpr double kPieceRadius = 0.0185, kPieceHeight = 0.030;
inline constexpr double kSpawnX = 0.200, kSpawnY = 0.200;

inline ObjectSpec gamePiece(const std::string& name, double x, double y) {
  return {name, Shape::cylinder(kPieceRadius, kPieceHeight), {x, y, 0.0}, 0.0};
}

// A full board (nine pieces) and the next piece at the spawn point.
inline std::vector<ObjectSpec> fullBoardScene() {
  std::vector<ObjectSpec> scene;
  for (int i = 0; i < 9; ++i)
    scene.push_back(gamePiece("square" + std::to_string(i), kSquareX[i], kSquareY[i]));
  scene.push_back(gamePiece("next", kSpawnX, kSpawnY));
  return scene;
}

// `count` pieces scattered over the arm's reach (they may overlap each other).
inline std::vector<ObjectSpec> clutterScene(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ObjectSpec> scene;
  for (int i = 0; i < count; ++i) {
    const double r = 0.08 + 0.42 * unit(rng), a = (2 * unit(rng) - 1) * M_PI;
    scene.push_back(gamePiece("p" + std::to_string(i), r * std::cos(a), r * std::sin(a)));
  }
  return scene;
}

}  // namespace manip::test
