#include "render.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "geometry.hpp"
#include "shadows.hpp"

namespace manip::second_renderer {
namespace {

// The nearest surface along every pixel's ray.
struct HitBuffer {
  std::vector<float> depth;
  std::vector<std::int16_t> solid;  // -1: the table
  std::vector<Eigen::Vector3f> normal;
};

// Spheres that together hold a solid: one for each roughly cubic piece of it along its longest
// axis, so that a long bar does not claim the whole square around it.
std::vector<Eigen::Vector4f> boundingSpheres(const Solid& s) {
  int longest = 0;
  for (int k = 1; k < 3; ++k)
    if (s.half[k] > s.half[longest]) longest = k;
  float other = 0.0f;
  for (int k = 0; k < 3; ++k)
    if (k != longest) other = std::max(other, s.half[k]);
  const int pieces = std::max(1, int(std::ceil(s.half[longest] / std::max(other, 1e-4f))));
  Eigen::Vector3f half = s.half;
  half[longest] /= float(pieces);
  std::vector<Eigen::Vector4f> spheres;
  for (int i = 0; i < pieces; ++i) {
    Eigen::Vector3f local = Eigen::Vector3f::Zero();
    local[longest] = -s.half[longest] + (2 * i + 1) * half[longest];
    const Eigen::Vector3f centre = s.centre + s.axes * local;
    spheres.emplace_back(centre.x(), centre.y(), centre.z(), half.norm() * 1.001f);
  }
  return spheres;
}

// Whether a sphere reaches into a tile's cone of rays from the lens.
bool sphereInCone(const CameraModel::Tile& t, const Eigen::Vector3f& lens,
                  const Eigen::Vector4f& sphere) {
  const Eigen::Vector3f v = sphere.head<3>() - lens;
  const float d = v.norm(), r = sphere.w();
  if (d <= r) return true;
  const float sin_a = r / d, cos_a = std::sqrt(1.0f - sin_a * sin_a);
  // Within the cone's half angle plus the sphere's angular radius (together under 180 deg).
  return t.axis.dot(v) / d >= t.cos_half * cos_a - t.sin_half * sin_a;
}

// The table is where every ray ends unless a solid is nearer. Tiles of pixels whose cone of rays
// misses all of a solid's bounding spheres skip it. Normals are set only where a solid is hit.
void castRays(const CameraModel& c, const std::vector<Solid>& solids, HitBuffer& b) {
  const size_t n = size_t(c.width) * c.height;
  b.depth.assign(c.table_depth.begin(), c.table_depth.end());
  b.solid.assign(n, -1);
  b.normal.resize(n);
  const Eigen::Vector3f origin = c.centre.cast<float>();
  for (size_t k = 0; k < solids.size(); ++k) {
    const Solid& s = solids[k];
    const std::vector<Eigen::Vector4f> spheres = boundingSpheres(s);
    const Eigen::Vector3f o = s.axes.transpose() * (origin - s.centre);  // the lens, locally
    const Eigen::Matrix3f to_local = s.axes.transpose();
    for (const CameraModel::Tile& t : c.tiles) {
      if (std::none_of(spheres.begin(), spheres.end(),
                       [&](const Eigen::Vector4f& b) { return sphereInCone(t, origin, b); }))
        continue;
      for (int y = t.y0; y < t.y1; ++y)
        for (int x = t.x0; x < t.x1; ++x) {
          const size_t i = size_t(y) * c.width + x;
          float depth;
          Eigen::Vector3f n;
          if (intersectLocal(s, o, to_local * c.rays[i], b.depth[i], depth, n)) {
            b.depth[i] = depth;
            b.solid[i] = std::int16_t(k);
            b.normal[i] = s.axes * n;
          }
        }
    }
  }
}

// What one pixel's surface is and how the lamp reaches it, before the shadows are softened.
struct Texel {
  Eigen::Vector3f albedo = Eigen::Vector3f::Zero();
  float direct = 0.0f;  // the lamp's light on it: the cosine, less for being further away
  float lit = 0.0f;     // 1 where the lamp is seen
  float sky = 1.0f;     // the room's light reaching it
  float highlight = 0.0f;
  bool flat = false;  // table or paper: where shadows are softened
  Surface surface = Surface::table;
  std::int16_t piece = -1;
};

Texel solidTexel(const Solid& s, const Noise& noise, const Eigen::Vector3f& p,
                 const Eigen::Vector3f& n) {
  Texel x;
  x.albedo = s.albedo;
  if (s.printed) {
    const Eigen::Vector3f local = s.axes.transpose() * (p - s.centre);
    x.albedo *= printFactor(noise, local.x(), local.y(), s.half.head<2>());
  }
  x.surface = s.surface;
  if (s.piece >= 0) x.surface = n.z() > 0.5f ? Surface::piece_top : Surface::piece_side;
  x.flat = s.surface == Surface::paper;
  x.piece = std::int16_t(s.piece);
  return x;
}

Texel shadeInputs(const CameraModel& c, const Scene& scene, const TableImage& table,
                  const Noise& noise, const ShadowCaster& shadows, const HitBuffer& b, size_t i) {
  const Eigen::Vector3f& dir = c.rays[i];
  const float t = b.depth[i];
  if (!std::isfinite(t))
    return Texel{{0.05f, 0.05f, 0.05f}, 0, 0, 1, 0, false, Surface::outside, -1};
  const Eigen::Vector3f p = c.centre.cast<float>() + t * dir;
  const int id = b.solid[i];
  const Eigen::Vector3f n = id >= 0 ? b.normal[i] : Eigen::Vector3f::UnitZ();
  Texel x;
  if (id >= 0) {
    x = solidTexel(scene.solids[id], noise, p, n);
  } else {
    x.albedo = table.albedo[i];
    x.surface = table.surface[i];
    x.flat = true;
  }
  if (x.surface == Surface::outside) return x;
  const Lighting& light = scene.light;
  const Eigen::Vector3f& l = light.to_light;
  const float height = light.lamp_height - p.z();
  const float falloff =
      light.lamp_distance2 / ((p.head<2>() - light.lamp_below).squaredNorm() + height * height);
  x.direct = std::max(0.0f, n.dot(l)) * falloff;
  x.lit = x.direct > 0 && shadows.lit(p, n, id) ? 1.0f : 0.0f;
  // Upright faces see half the room; the table near things standing on it sees less.
  x.sky = 0.55f + 0.45f * n.z();
  if (p.z() < 1e-3f) x.sky *= shadows.contact(p, id);
  if (id >= 0 && scene.solids[id].gloss > 0) {
    const Solid& s = scene.solids[id];
    const float nh = std::max(0.0f, n.dot((l - dir).normalized()));
    x.highlight = s.gloss * std::pow(nh, s.shininess) * falloff;
  }
  return x;
}

// A thread's buffers, kept from one frame to the next: fresh ones every frame would cost more
// in page faults than some of the drawing.
struct Scratch {
  HitBuffer hits;
  cv::Mat lit, flat, sunlit, num, den, spare;
};

// Shadows on the table and paper blurred to a penumbra, each pixel weighted by whether it is
// itself flat, so that the solids' own shading does not bleed into the table around them: the
// softened shadow is num / den on flat pixels. Two box filters in turn are close to a Gaussian
// of that sigma, at a fraction of its cost.
void softenShadows(float sigma, Scratch& m) {
  const int width = std::max(1, int(std::lround(std::sqrt(6.0f * sigma * sigma + 1.0f)))) | 1;
  const cv::Size box(width, width);
  cv::multiply(m.lit, m.flat, m.num);
  cv::blur(m.num, m.spare, box);
  cv::blur(m.spare, m.num, box);
  cv::blur(m.flat, m.spare, box);
  cv::blur(m.spare, m.den, box);
}

}  // namespace

TableImage tableImage(const CameraModel& c, const TableLook& look, const manip::BoardMarks& board,
                      const Noise& noise) {
  const size_t n = c.rays.size();
  TableImage table{std::vector<Eigen::Vector3f>(n, Eigen::Vector3f::Constant(0.05f)),
                   std::vector<Surface>(n, Surface::outside)};
  const Eigen::Vector3f lens = c.centre.cast<float>();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& dir = c.rays[i];
    if (dir.z() >= 0) continue;
    const float t = -lens.z() / dir.z();
    const Eigen::Vector3f p = lens + t * dir;
    if (std::abs(p.x()) > 1.0f || std::abs(p.y()) > 1.0f) continue;  // past the 2 x 2 m table
    Eigen::Vector3f albedo = woodAlbedo(look, noise, p.x(), p.y());
    // A pixel's size on the table, for drawing the lines' edges smooth.
    const float footprint = t / float(c.intrinsics(0, 0)) / std::max(0.3f, -dir.z());
    const InkCover ink = inkCover(board, look, noise, p.x(), p.y(), footprint);
    if (ink.cover > 0) albedo += ink.cover * ink.density * (look.ink - albedo);
    table.albedo[i] = albedo;
    table.surface[i] = ink.cover > 0.5f ? Surface::ink : Surface::table;
  }
  return table;
}

Rendered render(const CameraModel& c, const Scene& scene, const TableImage& table,
                const Noise& noise) {
  thread_local Scratch m;
  castRays(c, scene.solids, m.hits);
  const HitBuffer& hits = m.hits;
  const ShadowCaster shadows(scene.solids, scene.light.to_light);
  const size_t n = hits.depth.size();
  m.lit.create(c.height, c.width, CV_32F);
  m.flat.create(c.height, c.width, CV_32F);
  m.sunlit.create(c.height, c.width, CV_32FC3);  // what the lamp adds where it is not shadowed
  Rendered out{cv::Mat(c.height, c.width, CV_32FC3), cv::Mat(c.height, c.width, CV_8UC1),
               cv::Mat(c.height, c.width, CV_16SC1)};
  float *litp = m.lit.ptr<float>(), *flatp = m.flat.ptr<float>();
  auto* surface = out.surface.ptr<std::uint8_t>();
  auto* piece = out.piece_index.ptr<std::int16_t>();
  auto* linear = out.linear.ptr<cv::Vec3f>();
  auto* sun = m.sunlit.ptr<cv::Vec3f>();
  const Lighting& l = scene.light;
  for (size_t i = 0; i < n; ++i) {
    const Texel x = shadeInputs(c, scene, table, noise, shadows, hits, i);
    litp[i] = x.lit;
    flatp[i] = x.flat ? 1.0f : 0.0f;
    surface[i] = std::uint8_t(x.surface);
    piece[i] = x.piece;
    const Eigen::Vector3f room = x.albedo.cwiseProduct(l.ambient) * x.sky;
    const Eigen::Vector3f lamp = x.albedo.cwiseProduct(l.sun) * x.direct + l.sun * x.highlight;
    linear[i] = cv::Vec3f(room.z(), room.y(), room.x());
    sun[i] = cv::Vec3f(lamp.z(), lamp.y(), lamp.x());
  }
  softenShadows(l.softness, m);
  const float *num = m.num.ptr<float>(), *den = m.den.ptr<float>();
  for (size_t i = 0; i < n; ++i) linear[i] += sun[i] * (flatp[i] > 0 ? num[i] / den[i] : litp[i]);
  return out;
}

}  // namespace manip::second_renderer
