// The Hand/Eye arm as grey bars and the mast as a grey box, from the data sheet: three planar
// links (217, 186 and 79.7 mm) turning about z at the base, their collision boxes for bodies,
// the AX-12 servos dark at the elbow and wrist. Half the frames park the arm clear of the board,
// the rest send its c-bracket somewhere, over the board more often than not.
#include <Eigen/Geometry>
#include <cmath>

#include "scene.hpp"

namespace manip::second_renderer {
namespace {

constexpr double kL1 = 0.217, kL2 = 0.186;
constexpr std::array<double, 3> kLimits{2.18166, 2.61799, 2.61799};

struct ArmBox {
  int link;                // 0 upper arm, 1 forearm, 2 wrist (c-bracket)
  Eigen::Vector2d offset;  // centre in the link's frame
  Eigen::Vector3d size;
  bool servo;
};

// The data sheet's collision boxes, and a servo at the elbow and the wrist.
const std::vector<ArmBox>& armBoxes() {
  static const std::vector<ArmBox> boxes{{0, {0.1095, 0.0}, {0.219, 0.040, 0.048}, false},
                                         {1, {0.094, 0.0}, {0.188, 0.040, 0.048}, false},
                                         {1, {0.0, 0.0}, {0.036, 0.032, 0.050}, true},
                                         {2, {0.0, 0.0}, {0.036, 0.032, 0.050}, true},
                                         {2, {0.0265, 0.0}, {0.053, 0.030, 0.048}, false},
                                         {2, {0.0565, 0.0}, {0.007, 0.050, 0.048}, false},
                                         {2, {0.0775, 0.0225}, {0.035, 0.0025, 0.048}, false},
                                         {2, {0.0775, -0.0225}, {0.035, 0.0025, 0.048}, false}};
  return boxes;
}

struct LinkFrame {
  Eigen::Vector2d origin;
  double heading;
};

std::array<LinkFrame, 3> linkFrames(const std::array<double, 3>& q) {
  const double a1 = q[0], a2 = q[0] + q[1], a3 = a2 + q[2];
  const Eigen::Vector2d elbow = kL1 * Eigen::Vector2d(std::cos(a1), std::sin(a1));
  const Eigen::Vector2d wrist = elbow + kL2 * Eigen::Vector2d(std::cos(a2), std::sin(a2));
  return {LinkFrame{{0.0, 0.0}, a1}, LinkFrame{elbow, a2}, LinkFrame{wrist, a3}};
}

Eigen::Vector2d toTable(const LinkFrame& f, const Eigen::Vector2d& local) {
  return f.origin + Eigen::Rotation2Dd(f.heading) * local;
}

// Points along the forearm and c-bracket, and along the upper arm, for the pose checks.
std::vector<Eigen::Vector2d> linkPoints(const std::array<LinkFrame, 3>& f, int link) {
  const double length = link == 0 ? kL1 : link == 1 ? kL2 : 0.095;
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= 10; ++i) points.push_back(toTable(f[link], {length * i / 10.0, 0.0}));
  return points;
}

// A pose the real arm could hold: within limits, the forearm and bracket clear of the mast,
// the bracket clear of the upper arm (the data sheet's self-collision pairs).
bool poseAllowed(const std::array<double, 3>& q) {
  for (int j = 0; j < 3; ++j)
    if (std::abs(q[j]) > kLimits[j]) return false;
  const auto f = linkFrames(q);
  const Eigen::Vector2d shoulder_end = toTable(f[0], {kL1, 0.0});
  for (int link = 1; link < 3; ++link)
    for (const Eigen::Vector2d& p : linkPoints(f, link)) {
      if (link == 1 && (p - f[1].origin).norm() < 0.02) continue;  // the elbow joint itself
      if (std::abs(p.x() + 0.030) < 0.0415 + 0.03 && std::abs(p.y()) < 0.016 + 0.03) return false;
      if (link == 2) {
        const double s = std::clamp(p.dot(shoulder_end) / (kL1 * kL1), 0.0, 1.0);
        if ((p - s * shoulder_end).norm() < 0.05) return false;
      }
    }
  return true;
}

// How far the arm keeps off the board's squares: its bars' edges at least `margin` away.
bool clearOfBoard(const std::array<double, 3>& q, const manip::BoardMarks& board, double margin) {
  const auto f = linkFrames(q);
  const double reach = 1.5 * board.pitch + margin + 0.028;  // 0.028: half a bar, a finger's end
  for (int link = 0; link < 3; ++link)
    for (const Eigen::Vector2d& p : linkPoints(f, link)) {
      const Eigen::Vector2d b = boardCoordinates(board, p);
      if (std::abs(b.x()) < reach && std::abs(b.y()) < reach) return false;
    }
  return true;
}

double uniformIn(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

std::array<double, 3> parkedPose(const manip::BoardMarks& board, std::mt19937& rng) {
  for (;;) {
    const std::array<double, 3> q{uniformIn(rng, 0.2, 2.1), uniformIn(rng, -kLimits[1], kLimits[1]),
                                  uniformIn(rng, -kLimits[2], kLimits[2])};
    if (poseAllowed(q) && clearOfBoard(q, board, 0.03)) return q;
  }
}

// The bracket's centre sent over a square (or anywhere in reach) at a random heading, by the
// planar arm's inverse kinematics; none when 200 tries find no allowed pose.
std::optional<std::array<double, 3>> reachingPose(const manip::BoardMarks& board,
                                                  std::mt19937& rng) {
  std::normal_distribution<double> jitter(0.0, 0.02);
  for (int attempt = 0; attempt < 200; ++attempt) {
    Eigen::Vector2d target;
    if (rng() % 20 < 13) {
      target = board.square(int(rng() % 9)) + Eigen::Vector2d(jitter(rng), jitter(rng));
    } else {
      const double r = uniformIn(rng, 0.15, 0.45), a = uniformIn(rng, -2.0, 2.0);
      target = r * Eigen::Vector2d(std::cos(a), std::sin(a));
    }
    const double phi = uniformIn(rng, -kPi, kPi);
    const Eigen::Vector2d wrist = target - 0.0797 * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    const double c2 = (wrist.squaredNorm() - kL1 * kL1 - kL2 * kL2) / (2 * kL1 * kL2);
    if (std::abs(c2) > 1.0) continue;
    const double q2 = (rng() % 2 ? 1.0 : -1.0) * std::acos(c2);
    const double q1 =
        std::atan2(wrist.y(), wrist.x()) - std::atan2(kL2 * std::sin(q2), kL1 + kL2 * std::cos(q2));
    const double q3 = std::remainder(phi - q1 - q2, 2 * kPi);
    const std::array<double, 3> q{std::remainder(q1, 2 * kPi), q2, q3};
    if (poseAllowed(q)) return q;
  }
  return std::nullopt;
}

void addArm(const std::array<double, 3>& q, double height, Scene& scene) {
  const auto frames = linkFrames(q);
  for (const ArmBox& b : armBoxes()) {
    const LinkFrame& f = frames[b.link];
    const Eigen::Vector2d c = toTable(f, b.offset);
    // The c-bracket hangs 8 mm below the links (the gripper frame is 8 mm lower).
    const double z = b.link == 2 && !b.servo ? height - 0.008 : height;
    Solid s = uprightSolid(Shape::box, {c.x(), c.y(), z}, b.size / 2, f.heading);
    s.surface = Surface::arm;
    s.albedo = b.servo       ? Eigen::Vector3f(0.035f, 0.035f, 0.04f)
               : b.link == 2 ? Eigen::Vector3f(0.30f, 0.30f, 0.31f)
                             : Eigen::Vector3f(0.42f, 0.42f, 0.44f);
    s.gloss = b.servo ? 0.3f : 0.25f;
    s.shininess = 15.0f;
    scene.solids.push_back(s);
  }
}

void addMast(bool with_webcam, Scene& scene) {
  Solid mast = uprightSolid(Shape::box, {-0.030, 0.0, 0.28325}, {0.0415, 0.016, 0.28325}, 0.0);
  mast.surface = Surface::mast;
  mast.albedo = {0.32f, 0.32f, 0.34f};
  mast.gloss = 0.2f;
  mast.on_table = true;
  scene.solids.push_back(mast);
  if (!with_webcam) return;  // the camera does not see itself
  // Seen from above: the pan-tilt head and the webcam on top of the mast.
  Solid head = uprightSolid(Shape::box, {-0.025, -0.006, 0.579}, {0.015, 0.015, 0.0125}, 0.0);
  Solid webcam = uprightSolid(Shape::box, {-0.018, -0.010, 0.605}, {0.014, 0.035, 0.015}, -0.7);
  for (Solid* s : {&head, &webcam}) {
    s->surface = Surface::mast;
    s->albedo = {0.03f, 0.03f, 0.035f};
    s->gloss = 0.3f;
    scene.solids.push_back(*s);
  }
}

}  // namespace

void placeArmAndMast(const manip::BoardMarks& board, bool with_webcam, std::mt19937& rng,
                     Scene& scene) {
  addMast(with_webcam, scene);
  std::optional<std::array<double, 3>> q;
  scene.arm_parked = rng() % 2 == 0;
  if (!scene.arm_parked) q = reachingPose(board, rng);
  if (!q) {
    scene.arm_parked = true;
    q = parkedPose(board, rng);
  }
  // Carried 5-10 cm above the table: over the pieces (30 mm), with the bracket 8 mm lower.
  scene.arm_height = uniformIn(rng, 0.065, 0.10);
  scene.arm_joints = *q;
  addArm(*q, scene.arm_height, scene);
}

}  // namespace manip::second_renderer
