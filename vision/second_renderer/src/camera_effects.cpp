#include "camera_effects.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

namespace manip::second_renderer {

cv::Mat glareMap(const Lighting& light, int width, int height) {
  cv::Mat alpha = cv::Mat::zeros(height, width, CV_32F);
  for (const Glare& g : light.glares) {
    const float reach = 4.0f * g.sigma;
    const int x0 = std::max(0, int(g.pixel.x() - reach)),
              x1 = std::min(width, int(g.pixel.x() + reach));
    const int y0 = std::max(0, int(g.pixel.y() - reach)),
              y1 = std::min(height, int(g.pixel.y() + reach));
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const float dx = x - g.pixel.x(), dy = y - g.pixel.y();
        alpha.at<float>(y, x) +=
            g.strength * std::exp(-(dx * dx + dy * dy) / (2.0f * g.sigma * g.sigma));
      }
  }
  return alpha;
}

Eigen::Vector3f withGlare(const Eigen::Vector3f& rgb, float alpha, const Lighting& light) {
  const Eigen::Vector3f lamp = light.sun / light.sun.maxCoeff();
  return rgb * (1.0f - 0.5f * std::min(alpha, 1.0f)) + (1.2f * alpha) * lamp;
}

Tone::Tone(const Sensor& sensor, int width, int height)
    : sensor_(sensor), centre_x_(0.5f * (width - 1)), centre_y_(0.5f * (height - 1)) {
  corner2_ = centre_x_ * centre_x_ + centre_y_ * centre_y_;
  for (int i = 0; i < kEntries; ++i) {
    float v = 2.0f * float(i) / kEntries;
    if (v > 0.8f) v = 0.8f + 0.2f * (1.0f - std::exp(-(v - 0.8f) / 0.2f));  // highlights roll off
    const float encoded = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    curve_[i] = 255.0f * std::min(encoded, 1.0f);
  }
}

// Defocus, then glare (the lamp's reflection is itself blurred by the lens but far larger than
// the blur), the tone curve, noise that grows with the signal, and JPEG.
cv::Mat photograph(const cv::Mat& linear, const Scene& scene, const CameraModel& camera) {
  const Sensor& s = scene.sensor;
  cv::Mat blurred;
  cv::GaussianBlur(linear, blurred, cv::Size(), s.blur_sigma);
  const cv::Mat glare = glareMap(scene.light, camera.width, camera.height);
  // Normal deviates drawn from a fixed table by a fast generator: the image needs a million.
  static const std::array<float, 4096> normal = [] {
    std::array<float, 4096> table;
    std::mt19937 rng(7u);
    std::normal_distribution<float> unit(0.0f, 1.0f);
    for (float& v : table) v = unit(rng);
    return table;
  }();
  std::uint32_t state = s.noise_seed | 1u;
  const auto deviate = [&] {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;  // xorshift32
    return normal[state >> 20];
  };
  const Tone tone(s, camera.width, camera.height);
  std::array<float, 256> sigma;  // noise that grows with the signal (shot noise)
  for (int v = 0; v < 256; ++v)
    sigma[v] = std::sqrt(s.noise_floor * s.noise_floor + s.noise_shot * s.noise_shot * v / 255.0f);
  cv::Mat image(camera.height, camera.width, CV_8UC3);
  for (int y = 0; y < camera.height; ++y) {
    const auto* in = blurred.ptr<cv::Vec3f>(y);
    const auto* g = glare.ptr<float>(y);
    auto* out = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < camera.width; ++x) {
      Eigen::Vector3f rgb(in[x][2], in[x][1], in[x][0]);
      if (g[x] > 1e-3f) rgb = withGlare(rgb, g[x], scene.light);
      const Eigen::Vector3f v = tone(rgb, float(x), float(y));
      for (int c = 0; c < 3; ++c)
        out[x][2 - c] = cv::saturate_cast<std::uint8_t>(v[c] + sigma[int(v[c])] * deviate());
    }
  }
  std::vector<std::uint8_t> jpeg;
  cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, s.jpeg_quality});
  return cv::imdecode(jpeg, cv::IMREAD_COLOR);
}

}  // namespace manip::second_renderer
