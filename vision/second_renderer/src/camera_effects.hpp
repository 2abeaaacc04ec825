// What happens between the light reaching the lens and the JPEG file: a little defocus, glare,
// vignetting, white balance and exposure, a tone curve with a soft shoulder, sRGB encoding,
// sensor noise and compression.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <opencv2/core.hpp>

#include "camera_model.hpp"
#include "scene.hpp"

namespace manip::second_renderer {

// How much glare lies over each pixel (0: none; 1 and more: the spot's white core).
cv::Mat glareMap(const Lighting& light, int width, int height);
// A linear colour under glare of strength `alpha`: veiled and brightened towards the lamp's hue.
Eigen::Vector3f withGlare(const Eigen::Vector3f& rgb, float alpha, const Lighting& light);

// Linear light to the camera's 8-bit scale (floating point, before noise), RGB.
class Tone {
 public:
  Tone(const Sensor& sensor, int width, int height);
  Eigen::Vector3f operator()(const Eigen::Vector3f& rgb, float x, float y) const {
    const float dx = x - centre_x_, dy = y - centre_y_;
    const float gain =
        sensor_.exposure * (1.0f - sensor_.vignette * (dx * dx + dy * dy) / corner2_);
    Eigen::Vector3f out;
    for (int c = 0; c < 3; ++c) {
      const float v = rgb[c] * sensor_.white_balance[c] * gain;
      out[c] = curve_[std::clamp(int(v * (kEntries / 2)), 0, kEntries - 1)];
    }
    return out;
  }

 private:
  static constexpr int kEntries = 4096;  // over 0..2 of linear light
  Sensor sensor_;
  float centre_x_, centre_y_, corner2_;
  std::array<float, kEntries> curve_;
};

// The photograph: BGR, 8 bits, after JPEG encoding and decoding.
cv::Mat photograph(const cv::Mat& linear, const Scene& scene, const CameraModel& camera);

}  // namespace manip::second_renderer
