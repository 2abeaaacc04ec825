// The ranges the table renderer's seeded frame-to-frame variation is drawn from. Apart from
// table_renderer.hpp and free of OpenCV, so that a camera plugin can read and check them
// without loading the image library (sim_camera loads its renderer at the first frame).
#pragma once

#include <cmath>

namespace manip::vision {

// Each uniform in +-limit, or 0..limit.
struct VariationLimits {
  double gain = 0.3;  // gain in 1 +- gain
  double cast = 0.06;
  double gradient = 0.25;
  int glare_spots = 1;  // 0..glare_spots
  double glare_strength = 0.5;
  double blur_sigma = 1.0;   // 0.3 .. blur_sigma
  double noise_sigma = 6.0;  // 1 .. noise_sigma
  double camera_turn = 0.25 * M_PI / 180.0;
  double camera_shift = 0.003;
};

}  // namespace manip::vision
