// The table's wood grain, the board's marker lines and the print on sheets of paper, all from
// one periodic noise texture sampled at different scales.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "manip/camera.hpp"
#include "scene.hpp"

namespace manip::second_renderer {

// Smooth value noise, 256 x 256 texels, periodic, four octaves, values about 0..1.
class Noise {
 public:
  Noise();
  float at(float u, float v) const;  // u, v in texels; bilinear, wrapping

 private:
  static constexpr int kSize = 256;
  std::vector<float> texels_;
};

Eigen::Vector3f woodAlbedo(const TableLook& look, const Noise& noise, float x, float y);

// How much of a table point the board's ink covers (0..1) and how much of that is ink rather
// than wood showing through (the returned density); footprint: a pixel's size there, m.
struct InkCover {
  float cover = 0.0f;
  float density = 0.0f;
};
InkCover inkCover(const manip::BoardMarks& board, const TableLook& look, const Noise& noise,
                  float x, float y, float footprint);

// 1 on blank paper, down to about 0.35 on printed text; u, v from the sheet's centre, m.
float printFactor(const Noise& noise, float u, float v, const Eigen::Vector2f& half);

}  // namespace manip::second_renderer
