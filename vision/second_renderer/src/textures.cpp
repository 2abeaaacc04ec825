#include "textures.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace manip::second_renderer {
namespace {

float smooth(float t) { return t * t * (3.0f - 2.0f * t); }

std::uint32_t mixBits(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  return x ^ (x >> 16);
}

float clamp01(float x) { return std::clamp(x, 0.0f, 1.0f); }

// Anti-aliased coverage of a band whose half width is `half`, at distance `d` from its middle.
float band(float d, float half, float footprint) {
  return clamp01((half - std::abs(d)) / footprint + 0.5f);
}

}  // namespace

Noise::Noise() : texels_(size_t(kSize) * kSize, 0.0f) {
  std::mt19937 rng(20240611u);  // fixed: the texture is part of the renderer, not of a frame
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  float amplitude = 0.5f, total = 0.0f;
  for (int cells = 8; cells <= 64; cells *= 2, amplitude *= 0.5f) {
    std::vector<float> lattice(size_t(cells) * cells);
    for (float& v : lattice) v = unit(rng);
    const float step = float(cells) / kSize;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const float fx = x * step, fy = y * step;
        const int x0 = int(fx), y0 = int(fy), x1 = (x0 + 1) % cells, y1 = (y0 + 1) % cells;
        const float tx = smooth(fx - x0), ty = smooth(fy - y0);
        const float top = lattice[y0 * cells + x0] * (1 - tx) + lattice[y0 * cells + x1] * tx;
        const float bottom = lattice[y1 * cells + x0] * (1 - tx) + lattice[y1 * cells + x1] * tx;
        texels_[size_t(y) * kSize + x] += amplitude * (top * (1 - ty) + bottom * ty);
      }
    total += amplitude;
  }
  for (float& v : texels_) v /= total;
}

float Noise::at(float u, float v) const {
  const float fu = std::floor(u), fv = std::floor(v);
  const float tu = u - fu, tv = v - fv;
  const int x0 = int(std::int64_t(fu) & (kSize - 1)), y0 = int(std::int64_t(fv) & (kSize - 1));
  const int x1 = (x0 + 1) & (kSize - 1), y1 = (y0 + 1) & (kSize - 1);
  const float* row0 = &texels_[size_t(y0) * kSize];
  const float* row1 = &texels_[size_t(y1) * kSize];
  return (row0[x0] * (1 - tu) + row0[x1] * tu) * (1 - tv) +
         (row1[x0] * (1 - tu) + row1[x1] * tu) * tv;
}

// Grain lines along u, bent by slow noise, over fine fibres; planks a shade apart when the top
// is made of planks, with a dark seam between them.
Eigen::Vector3f woodAlbedo(const TableLook& look, const Noise& noise, float x, float y) {
  const float c = look.grain_cos, s = look.grain_sin;
  const float u = c * x + s * y + look.grain_offset.x();
  const float v = -s * x + c * y + look.grain_offset.y();
  float tone = 1.0f, seam = 1.0f, phase_shift = 0.0f;
  if (look.plank_width > 0) {
    const float k = std::floor(v / look.plank_width);
    const std::uint32_t h = mixBits(std::uint32_t(std::int32_t(k)) * 7919u + 13u);
    tone = 0.90f + 0.20f * float(h & 0xffff) / 65535.0f;
    phase_shift = float(h >> 16) / 6553.5f;
    const float edge = std::min(v - k * look.plank_width, (k + 1) * look.plank_width - v);
    seam = 1.0f - 0.45f * band(edge, 0.0006f, 0.0008f);
  }
  // Broad bands of colour along the grain; darker grain lines, some strong, most faint, that
  // drift across the grain; fine fibres. Each from the noise at its own stretch.
  const float band = noise.at(u * 6.0f + look.noise_shift, v * 45.0f);
  const float phase =
      v * look.ring_frequency + 10.0f * noise.at(u * 12.0f, v * 30.0f + 50.0f) + phase_shift;
  const float tri = 1.0f - std::abs(2.0f * (phase - std::floor(phase)) - 1.0f);
  const float line = tri * tri * tri * tri;
  const float strength = noise.at(u * 4.0f + 90.0f, std::floor(phase) * 9.7f);
  const float fibre = noise.at(u * 200.0f + 31.0f, v * 3000.0f + look.noise_shift);
  const float t =
      clamp01(1.6f * (band - 0.3f) + 0.9f * line * (strength - 0.2f) + 0.35f * (fibre - 0.5f));
  return (look.wood_light + t * (look.wood_dark - look.wood_light)) * (tone * seam);
}

// Four marker strokes, each 3 pitches long: edges that wander by about half a millimetre and
// ink that is thinner in places.
InkCover inkCover(const manip::BoardMarks& board, const TableLook& look, const Noise& noise,
                  float x, float y, float footprint) {
  const Eigen::Vector2d b = boardCoordinates(board, {x, y});
  const float p = float(board.pitch), half = float(board.line_width / 2);
  const float along_limit = 1.5f * p;
  float cover = 0.0f;
  for (int line = 0; line < 4; ++line) {
    const bool across_columns = line < 2;  // lines at column coordinate -p/2 and +p/2
    const float offset = (line % 2 ? 0.5f : -0.5f) * p;
    const float across = float(across_columns ? b.x() : b.y()) - offset;
    const float along = float(across_columns ? b.y() : b.x());
    if (std::abs(across) > half + 0.002f + footprint) continue;
    const float wobble =
        0.0016f * (noise.at(along * 900.0f + 41.0f * line, 17.0f * line + look.noise_shift) - 0.5f);
    cover = std::max(cover, band(across - 0.3f * wobble, half + wobble, footprint) *
                                band(along, along_limit, footprint));
  }
  if (cover <= 0.0f) return {};
  const float blotch = noise.at(float(b.x()) * 500.0f + 3.0f, float(b.y()) * 500.0f + 7.0f);
  return {cover, clamp01(look.ink_density * (0.82f + 0.28f * blotch))};
}

// Lines of text 6 mm apart inside 2 cm margins, broken into words by the noise.
float printFactor(const Noise& noise, float u, float v, const Eigen::Vector2f& half) {
  if (std::abs(u) > half.x() - 0.02f || std::abs(v) > half.y() - 0.025f) return 1.0f;
  const float line = (v + half.y()) / 0.006f;
  if (line - std::floor(line) > 0.4f) return 1.0f;
  const float word = noise.at(u * 900.0f, std::floor(line) * 13.0f);
  return word > 0.5f ? 0.4f : 1.0f;
}

}  // namespace manip::second_renderer
