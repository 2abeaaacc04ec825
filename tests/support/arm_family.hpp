// A family of random planar 3R arms for testing what the planners were not tuned for: each arm
// from a seed, with its own link lengths, joint limits and link and joint names, written as a
// URDF and a robot config that use the shipped plugins. The benchmark suite's scenes are fitted
// to each arm's reach the way benchmarks/scenarios/generate.py lays them out: the board slides
// along its own axis (the line from the base through its centre) and the spawn point along
// its own, until both lie inside the ring the arm's wrist can reach.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "manip/scene.hpp"

namespace manip::test {

struct PlanarArmSpec {
  unsigned seed = 0;
  double upper = 0.217, fore = 0.186, tool = 0.0797;  // m: link lengths, tool length
  double shoulder_limit = 2.18166, elbow_limit = 2.61799, wrist_limit = 2.61799;  // rad, +-
  std::string names;  // a prefix, so no two arms share link or joint names

  // The ring the wrist point can reach: the elbow's limit keeps the arm from folding fully.
  double innerWristReach() const {
    const double folded = std::max(0.0, M_PI - elbow_limit);  // least angle between the links
    return std::sqrt(upper * upper + fore * fore - 2 * upper * fore * std::cos(folded));
  }
  double outerWristReach() const { return upper + fore; }
  std::string describe() const {
    std::ostringstream out;
    out.precision(3);
    out << "arm " << seed << ": links " << upper * 1000 << " / " << fore * 1000 << " / "
        << tool * 1000 << " mm, limits +-" << shoulder_limit * 180 / M_PI << " / "
        << elbow_limit * 180 / M_PI << " / " << wrist_limit * 180 / M_PI << " deg";
    return out.str();
  }
};

// The Hand/Eye board (data sheet) and spawn point, along the axes the scenes slide on.
inline constexpr double kBoardCentreX = 0.230, kBoardCentreY = -0.230;
inline constexpr double kBoardNear = 0.064, kBoardFar = 0.082;  // m, squares from the centre
inline constexpr double kFitMargin = 0.04;  // m, of the ring kept clear of the board's pieces

// The arm of `seed`: links 150-300 mm, tool 60-100 mm, each limit +-100 to 170 deg.
inline PlanarArmSpec randomPlanarArm(unsigned seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  PlanarArmSpec arm;
  arm.seed = seed;
  arm.upper = uniform(0.150, 0.300);
  arm.fore = uniform(0.150, 0.300);
  arm.tool = uniform(0.060, 0.100);
  arm.shoulder_limit = uniform(100, 170) * M_PI / 180;
  arm.elbow_limit = uniform(100, 170) * M_PI / 180;
  arm.wrist_limit = uniform(100, 170) * M_PI / 180;
  arm.names = "a" + std::to_string(seed) + "_";
  return arm;
}

// Distances of the board's centre and of the spawn point from the base that fit `arm`, or
// nullopt when the board does not fit in its ring.
struct SceneFit {
  double board = 0.0, spawn = 0.0;  // m
};
inline std::optional<SceneFit> fitScenes(const PlanarArmSpec& arm) {
  const double lo = arm.innerWristReach() + kFitMargin, hi = arm.outerWristReach() - kFitMargin;
  const double handeye_board = std::hypot(kBoardCentreX, kBoardCentreY);
  const double board_lo = lo + kBoardNear, board_hi = hi - kBoardFar;
  if (board_lo > board_hi) return std::nullopt;
  SceneFit fit;
  fit.board = std::clamp(handeye_board, board_lo, board_hi);
  fit.spawn = std::clamp(std::hypot(0.200, 0.200), lo, hi);
  return fit;
}

// The arm of `seed`, or of the next seeds, the first whose ring holds the board.
inline PlanarArmSpec fittingPlanarArm(unsigned seed) {
  for (;; ++seed)
    if (const PlanarArmSpec arm = randomPlanarArm(seed); fitScenes(arm)) return arm;
}

// `scene` moved to `fit`: objects near the board and the target slide along the board's axis,
// the object at the spawn point along the spawn's; the others (clutter) stay.
inline Scene fittedScene(Scene scene, const SceneFit& fit) {
  const Eigen::Vector2d board_centre(kBoardCentreX, kBoardCentreY), spawn(0.200, 0.200);
  const Eigen::Vector2d board_shift = board_centre.normalized() * fit.board - board_centre;
  const Eigen::Vector2d spawn_shift = spawn.normalized() * fit.spawn - spawn;
  for (SceneObject& object : scene.objects) {
    Eigen::Vector2d at(object.spec.pose.x, object.spec.pose.y);
    if ((at - board_centre).norm() < 0.2)
      at += board_shift;
    else if ((at - spawn).norm() < 0.05)
      at += spawn_shift;
    object.spec.pose.x = at.x();
    object.spec.pose.y = at.y();
  }
  if (scene.request && scene.request->target) *scene.request->target += board_shift;
  return scene;
}

inline std::string urdfBox(const char* name, double x, double y, double sx, double sy, double sz) {
  std::ostringstream out;
  out << "    <collision name=\"" << name << "\"><origin xyz=\"" << x << ' ' << y
      << " 0\"/><geometry><box size=\"" << sx << ' ' << sy << ' ' << sz
      << "\"/></geometry></collision>\n";
  return out.str();
}

inline std::string urdfJoint(const std::string& name, const std::string& parent,
                             const std::string& child, double x, double z, double limit) {
  std::ostringstream out;
  out << "  <joint name=\"" << name << "\" type=\"revolute\"><parent link=\"" << parent
      << "\"/><child link=\"" << child << "\"/><origin xyz=\"" << x << " 0 " << z
      << "\"/><axis xyz=\"0 0 1\"/><limit lower=\"" << -limit << "\" upper=\"" << limit
      << "\" effort=\"1.5\" velocity=\"5.0\"/></joint>\n";
  return out.str();
}

// The URDF of `arm`: a mast at the base as the Hand/Eye has, link boxes 40 x 48 mm, and the
// Hand/Eye's c-bracket placed so that its opening is centred on the tool point.
inline std::string planarArmUrdf(const PlanarArmSpec& arm) {
  const std::string& p = arm.names;
  const double bracket = arm.tool - 0.0797;  // the bracket's shift from the Hand/Eye's
  std::ostringstream out;
  out.precision(9);
  out << "<?xml version=\"1.0\"?>\n<robot name=\"" << p << "arm\">\n";
  out << "  <link name=\"" << p << "root\">\n"
      << urdfBox("mast", -0.030, 0, 0.083, 0.032, 0.5665) << "  </link>\n";
  out << urdfJoint(p + "turn", p + "root", p + "boom", 0, 0.024, arm.shoulder_limit);
  out << "  <link name=\"" << p << "boom\">\n"
      << urdfBox("boom", arm.upper / 2, 0, arm.upper + 0.002, 0.040, 0.048) << "  </link>\n";
  out << urdfJoint(p + "bend", p + "boom", p + "stick", arm.upper, 0, arm.elbow_limit);
  out << "  <link name=\"" << p << "stick\">\n"
      << urdfBox("stick", arm.fore / 2, 0, arm.fore + 0.002, 0.040, 0.048) << "  </link>\n";
  out << urdfJoint(p + "twist", p + "stick", p + "paw", arm.fore, 0, arm.wrist_limit);
  const double palm = 0.053 + bracket;
  out << "  <link name=\"" << p << "paw\">\n"
      << urdfBox("palm", palm / 2, 0, palm, 0.030, 0.048)
      << urdfBox("back_plate", 0.0565 + bracket, 0, 0.007, 0.050, 0.048)
      << urdfBox("finger_left", 0.0775 + bracket, 0.0225, 0.035, 0.0025, 0.048)
      << urdfBox("finger_right", 0.0775 + bracket, -0.0225, 0.035, 0.0025, 0.048) << "  </link>\n";
  out << "  <joint name=\"" << p << "tip_fixed\" type=\"fixed\"><parent link=\"" << p
      << "paw\"/><child link=\"" << p << "tip\"/><origin xyz=\"" << arm.tool
      << " 0 -0.008\"/></joint>\n  <link name=\"" << p << "tip\"/>\n</robot>\n";
  return out.str();
}

// A robot config for `arm` whose URDF is `urdf_file` (relative to the config's folder): the
// default setup's plugins, nothing tuned.
inline std::string planarArmConfig(const PlanarArmSpec& arm, const std::string& urdf_file) {
  std::ostringstream out;
  out << "# " << arm.describe() << ", generated by tests/support/arm_family.hpp\n"
      << "robot:\n  urdf: " << urdf_file << "\n  base_link: " << arm.names << "root\n"
      << "  tool_link: " << arm.names << "tip\n"
      << "plugins:\n"
      << "  arm_model:         { plugin: urdf_arm }\n"
      << "  ik_solver:         { plugin: planar3_analytic_ik }\n"
      << "  collision_world:   { plugin: sat2d_collision }\n"
      << "  planner:           { plugin: rrt_connect }\n"
      << "  motion_constraint: { plugin: cbracket }\n"
      << "  actuator:          { plugin: sim }\n";
  return out.str();
}

// Writes `dir`/arm.urdf and `dir`/robot.yaml; returns the config's path.
inline std::filesystem::path writePlanarArm(const PlanarArmSpec& arm,
                                            const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "arm.urdf") << planarArmUrdf(arm);
  std::ofstream(dir / "robot.yaml") << planarArmConfig(arm, "arm.urdf");
  return dir / "robot.yaml";
}

// A move_to scene in the scene file format (docs/formats.md), for manip-bench's folders.
inline std::string sceneText(const Scene& scene, const std::string& comment) {
  std::ostringstream out;
  out.precision(6);
  out << std::fixed << "# " << comment << "\nobjects:\n";
  for (const SceneObject& object : scene.objects)
    out << "  - { name: " << object.spec.name
        << ", shape: cylinder, radius: " << object.spec.shape.radius
        << ", height: " << object.spec.shape.height << ", position: [" << object.spec.pose.x << ", "
        << object.spec.pose.y << "] }\n";
  const Request& request = *scene.request;
  out << "request: { type: move_to, object: " << request.object << ", target: ["
      << request.target->x() << ", " << request.target->y()
      << "], rest: settle, time_limit: " << request.time_limit << " }\n";
  return out.str();
}

}  // namespace manip::test
