// What one frame shows: the solids (pieces, arm, mast, clutter) with their looks, the table's
// wood and the board's ink, the light and the camera's own effects, and the truth of the board.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "camera_model.hpp"
#include "manip/camera.hpp"
#include "manip/second_renderer/second_renderer.hpp"

namespace manip::second_renderer {

constexpr double kPi = 3.14159265358979323846;

enum class Shape : std::uint8_t { box, cylinder };  // a cylinder's axis is its local z

// A convex solid: a box, or a cylinder of radius half.x and half length half.z.
struct Solid {
  Shape shape = Shape::box;
  Surface surface = Surface::clutter;
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();  // columns: the local axes in the world
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  Eigen::Vector3f half = Eigen::Vector3f::Zero();
  Eigen::Vector3f albedo{0.5f, 0.5f, 0.5f};  // linear RGB
  float gloss = 0.0f;                        // strength of its highlight
  float shininess = 20.0f;
  bool printed = false;   // a sheet with lines of text on it
  bool on_table = false;  // standing on the table: darkens the table at its foot
  int piece = -1;         // index into Scene::pieces
};

// A bright reflection of a lamp or window, seen as a soft spot in the image.
struct Glare {
  Eigen::Vector2f pixel{0.0f, 0.0f};
  float sigma = 20.0f;  // px
  float strength = 0.0f;
};

struct Lighting {
  Eigen::Vector3f to_light{0.0f, 0.0f, 1.0f};  // unit, towards the main lamp
  Eigen::Vector3f sun{0.8f, 0.8f, 0.8f};       // the lamp's light, linear RGB
  Eigen::Vector3f ambient{0.3f, 0.3f, 0.3f};   // the room's diffuse light
  float softness = 2.0f;                       // px: shadows' penumbra
  // The lamp is not infinitely far: its light falls off with the square of the distance,
  // (h^2 + d^2) at a distance d on the table from the point below it, h its height. `sun` is
  // its light at the workspace's middle.
  Eigen::Vector2f lamp_below{0.2f, 0.0f};
  float lamp_height = 1.5f;
  float lamp_distance2 = 2.25f;  // squared, from the workspace's middle
  std::vector<Glare> glares;
};

// What the camera adds on the way to a JPEG file.
struct Sensor {
  Eigen::Vector3f white_balance{1.0f, 1.0f, 1.0f};  // gains, linear RGB
  float exposure = 1.0f;
  float vignette = 0.1f;  // darkening at the corners
  float blur_sigma = 0.7f;
  float noise_floor = 1.5f;  // 8-bit levels
  float noise_shot = 3.0f;   // 8-bit levels at full scale
  int jpeg_quality = 85;
  unsigned noise_seed = 0;
};

// The table's wood and the board's ink: one table, so a function of the seed alone.
struct TableLook {
  float grain_cos = 1.0f, grain_sin = 0.0f;  // the grain's direction on the table
  Eigen::Vector2f grain_offset{0.0f, 0.0f};
  Eigen::Vector3f wood_light{0.55f, 0.36f, 0.20f};
  Eigen::Vector3f wood_dark{0.36f, 0.21f, 0.10f};
  float ring_frequency = 90.0f;  // grain lines per metre
  float plank_width = 0.0f;      // 0: one veneered top
  Eigen::Vector3f ink{0.30f, 0.05f, 0.34f};
  float ink_density = 0.92f;
  float noise_shift = 0.0f;  // where on the noise texture this table's wood and ink come from
};

struct Scene {
  std::vector<Solid> solids;
  std::vector<TruePiece> pieces;
  std::array<Colour, 9> squares{};
  TableLook table;
  Lighting light;
  Sensor sensor;
  std::array<double, 3> arm_joints{};
  double arm_height = 0.0;
  bool arm_parked = false;
};

// Layout (scene_layout.cpp): pieces on and off the board, clutter; placed where the camera sees
// the table. The arm and mast (arm_pose.cpp). The light and sensor (scene_look.cpp).
void placePieces(const manip::BoardMarks& board, std::mt19937& rng, Scene& scene);
void placeClutter(const CameraModel& camera, const manip::BoardMarks& board, std::mt19937& rng,
                  Scene& scene);
void placeArmAndMast(const manip::BoardMarks& board, bool with_webcam, std::mt19937& rng,
                     Scene& scene);
TableLook tableLook(unsigned seed);
void chooseLook(const CameraModel& camera, const manip::BoardMarks& board, std::mt19937& rng,
                Scene& scene);

// Board coordinates of a table point: along the columns and along the rows from the centre, m.
inline Eigen::Vector2d boardCoordinates(const manip::BoardMarks& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - b.centre;
  return {d.dot(b.column_direction), d.dot(b.row_direction)};
}

// A solid standing on the table with its local z up, turned by yaw.
Solid uprightSolid(Shape shape, const Eigen::Vector3d& centre, const Eigen::Vector3d& half,
                   double yaw);

}  // namespace manip::second_renderer
