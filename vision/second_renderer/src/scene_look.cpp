// How a frame looks: the table's wood and ink (one table per seed), and per frame the lamp's
// direction, level and colour temperature, the room's light, glare, and the camera's white
// balance, exposure, vignetting, focus, noise and JPEG quality. Kept to what a real camera over
// a real table does from one photograph to the next.
#include <cmath>

#include "scene.hpp"

namespace manip::second_renderer {
namespace {

float uniformF(std::mt19937& rng, double lo, double hi) {
  return float(std::uniform_real_distribution<double>(lo, hi)(rng));
}

Eigen::Vector3f lerp(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float t) {
  return a + t * (b - a);
}

// A lamp's colour between tungsten (about 3000 K) and overcast daylight (about 6500 K).
Eigen::Vector3f lampColour(float t) { return lerp({1.0f, 0.80f, 0.58f}, {0.93f, 0.98f, 1.07f}, t); }

std::vector<Glare> glares(const CameraModel& c, const manip::BoardMarks& board, std::mt19937& rng) {
  const unsigned roll = rng() % 10;
  const int count = roll < 4 ? 0 : roll < 8 ? 1 : 2;
  std::vector<Glare> out;
  for (int i = 0; i < count; ++i) {
    Glare g;
    g.pixel = {uniformF(rng, 0, c.width), uniformF(rng, 0, c.height)};
    // Half of them on the board, where they matter: the reflection of a lamp on the varnish
    // and the pieces' plastic.
    if (rng() % 2) {
      const Eigen::Vector2d s = board.square(int(rng() % 9));
      if (const auto p = c.project({s.x(), s.y(), 0.03}))
        g.pixel =
            p->cast<float>() + Eigen::Vector2f(uniformF(rng, -25, 25), uniformF(rng, -25, 25));
    }
    g.sigma = uniformF(rng, 10.0, 40.0);
    g.strength = rng() % 10 < 7 ? uniformF(rng, 0.15, 0.6) : uniformF(rng, 0.8, 1.6);
    out.push_back(g);
  }
  return out;
}

}  // namespace

TableLook tableLook(unsigned seed) {
  std::mt19937 rng(seed * 2654435761u + 97u);
  TableLook t;
  static const std::array<std::array<Eigen::Vector3f, 2>, 4> woods{{
      {Eigen::Vector3f(0.60f, 0.40f, 0.24f), Eigen::Vector3f(0.45f, 0.27f, 0.14f)},  // beech
      {Eigen::Vector3f(0.52f, 0.36f, 0.19f), Eigen::Vector3f(0.34f, 0.22f, 0.10f)},  // oak
      {Eigen::Vector3f(0.68f, 0.55f, 0.38f), Eigen::Vector3f(0.55f, 0.42f, 0.27f)},  // birch
      {Eigen::Vector3f(0.36f, 0.22f, 0.12f), Eigen::Vector3f(0.24f, 0.14f, 0.07f)},  // teak
  }};
  const auto& wood = woods[rng() % woods.size()];
  t.wood_light = wood[0];
  t.wood_dark = wood[1];
  const float grain = uniformF(rng, 0.0, kPi);
  t.grain_cos = std::cos(grain);
  t.grain_sin = std::sin(grain);
  t.grain_offset = {uniformF(rng, 0.0, 10.0), uniformF(rng, 0.0, 10.0)};
  t.ring_frequency = uniformF(rng, 35.0, 70.0);
  t.plank_width = rng() % 2 ? 0.0f : uniformF(rng, 0.09, 0.16);
  // Magenta to purple marker ink, laid down a little unevenly.
  t.ink = lerp({0.36f, 0.05f, 0.30f}, {0.26f, 0.05f, 0.38f}, uniformF(rng, 0.0, 1.0));
  t.ink_density = uniformF(rng, 0.85, 0.97);
  t.noise_shift = uniformF(rng, 0.0, 256.0);
  return t;
}

void chooseLook(const CameraModel& camera, const manip::BoardMarks& board, std::mt19937& rng,
                Scene& scene) {
  Lighting& l = scene.light;
  const float elevation = uniformF(rng, 40.0, 80.0) * float(kPi / 180);
  const float azimuth = uniformF(rng, -kPi, kPi);
  l.to_light = {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                std::sin(elevation)};
  const Eigen::Vector3f lamp = lampColour(uniformF(rng, 0.0, 1.0));
  l.sun = lamp * uniformF(rng, 0.55, 0.95);
  // The room's light: partly the lamp's, partly a window's.
  l.ambient = lerp(lamp, lampColour(uniformF(rng, 0.0, 1.0)), 0.5f) * uniformF(rng, 0.25, 0.45);
  l.softness = uniformF(rng, 1.0, 4.0);
  l.lamp_height = uniformF(rng, 0.9, 2.0);
  // Under the lamp along its direction from the workspace, as far out as its height implies.
  const float out = l.lamp_height / std::tan(elevation);
  const Eigen::Vector2f middle(0.2f, -0.1f);
  l.lamp_below = middle + out * Eigen::Vector2f(std::cos(azimuth), std::sin(azimuth));
  l.lamp_distance2 = l.lamp_height * l.lamp_height + out * out;
  l.glares = glares(camera, board, rng);

  Sensor& s = scene.sensor;
  // Automatic white balance corrects most, not all, of the light's colour.
  const Eigen::Vector3f light = l.sun + l.ambient;
  s.white_balance = light.array().pow(-0.75f).matrix();
  s.white_balance /= s.white_balance.y();
  s.exposure = uniformF(rng, 0.8, 1.25);
  const bool webcam = camera.intrinsics(0, 0) < 700;
  s.vignette = webcam ? uniformF(rng, 0.12, 0.28) : uniformF(rng, 0.05, 0.15);
  s.blur_sigma = uniformF(rng, 0.5, 1.1);
  s.noise_floor = uniformF(rng, 1.0, 2.8);
  s.noise_shot = uniformF(rng, 2.0, 5.0);
  s.jpeg_quality = 70 + int(rng() % 26);
  s.noise_seed = unsigned(rng());
}

}  // namespace manip::second_renderer
