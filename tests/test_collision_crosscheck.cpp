// Cross-check: the plane SAT plugin and the 3D Bullet plugin agree on random scenes.
//
// A case counts only when it is not within 0.5 mm of contact. That is judged with SAT itself,
// independently of Bullet: the answer must not change when every object grows or shrinks by
// 0.5 mm, nor when the joints move by 6 mrad every way (for self-collision: 0.5 mm at the
// c-bracket's 80 mm from the wrist).
#include <gtest/gtest.h>
#include <random>
#include <sstream>

#include "manip/collision_world.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

constexpr double kNear = 0.0005;

std::vector<ObjectSpec> randomScene(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ObjectSpec> scene;
  for (int i = 0; i < count; ++i) {
    const double radius = 0.06 + 0.46 * unit(rng), angle = (2 * unit(rng) - 1) * M_PI;
    ObjectSpec object{
        "o" + std::to_string(i),
        {},
        {radius * std::cos(angle), radius * std::sin(angle), (2 * unit(rng) - 1) * M_PI},
        0.0};
    const double pick = unit(rng);
    if (pick < 0.5)
      object.shape = Shape::cylinder(0.008 + 0.022 * unit(rng), 0.01 + 0.04 * unit(rng));
    else if (pick < 0.8)
      object.shape =
          Shape::box({0.008 + 0.05 * unit(rng), 0.008 + 0.05 * unit(rng), 0.01 + 0.04 * unit(rng)});
    else  // a sphere's widest slice must lie within the arm's height band (0 .. 48 mm)
      object.shape = Shape::sphere(0.008 + 0.016 * unit(rng));
    scene.push_back(object);
  }
  return scene;
}

ObjectSpec grown(ObjectSpec object, double by) {
  switch (object.shape.kind) {
    case Shape::Kind::box:
      object.shape.box_size.head<2>() += Eigen::Vector2d::Constant(2 * by);
      break;
    default:
      object.shape.radius += by;
  }
  return object;
}

std::string describe(const std::vector<ObjectSpec>& scene, const JointVector& q) {
  std::ostringstream out;
  out.precision(17);
  out << "q = [" << q[0] << ", " << q[1] << ", " << q[2] << "]\nobjects:\n";
  for (const auto& o : scene) {
    out << "  - {name: " << o.name << ", shape: " << toString(o.shape.kind);
    if (o.shape.kind == Shape::Kind::box)
      out << ", size: [" << o.shape.box_size.transpose() << "]";
    else
      out << ", radius: " << o.shape.radius << ", height: " << o.shape.height;
    out << ", position: [" << o.pose.x << ", " << o.pose.y << "], yaw: " << o.pose.heading << "}\n";
  }
  return out.str();
}

TEST(CollisionCrossCheck, SatAndBulletAgreeAwayFromContact) {
  const auto arm = test::loadArm();
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> piece_count(0, 30);
  constexpr int kMaxScenes = 400, kConfigurationsPerScene = 500, kWanted = 100000;
  int compared = 0, colliding = 0, near_contact = 0, disagreements = 0;
  for (int s = 0; s < kMaxScenes && compared < kWanted; ++s) {
    const auto scene = randomScene(rng, piece_count(rng));
    auto sat = test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, arm.get());
    auto bullet = test::makePlugin<CollisionWorld>("bullet_collision", "{}", nullptr, arm.get());
    auto sat_grown = test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, arm.get());
    auto sat_shrunk = test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, arm.get());
    for (const auto& object : scene) {
      sat->addObject(object);
      bullet->addObject(object);
      sat_grown->addObject(grown(object, kNear));
      sat_shrunk->addObject(grown(object, -kNear));
    }
    for (int c = 0; c < kConfigurationsPerScene; ++c) {
      JointVector q(3);
      for (int j = 0; j < 3; ++j)
        q[j] = std::uniform_real_distribution<double>(arm->joints()[j].lower,
                                                      arm->joints()[j].upper)(rng);
      const bool answer = sat->inCollision(q);
      bool clear = sat_grown->inCollision(q) == answer && sat_shrunk->inCollision(q) == answer;
      for (int corner = 0; clear && corner < 8; ++corner) {
        JointVector moved = q;
        for (int j = 0; j < 3; ++j) moved[j] += (corner >> j & 1) ? 6e-3 : -6e-3;
        clear = sat->inCollision(moved) == answer;
      }
      if (!clear) {
        ++near_contact;
        continue;
      }
      ++compared;
      colliding += answer;
      if (bullet->inCollision(q) != answer) {
        ++disagreements;
        const auto why = answer ? sat->explain(q) : bullet->explain(q);
        ADD_FAILURE() << "sat2d says " << answer << ", bullet says " << !answer << " ("
                      << (why ? why->describe() : "?") << ")\n"
                      << describe(scene, q);
        if (disagreements > 5) return;
      }
    }
  }
  // The comparison means something only if both answers occur often and few cases were skipped.
  EXPECT_GE(compared, kWanted);
  EXPECT_LT(near_contact, compared / 5);
  EXPECT_GT(colliding, compared / 10);
  EXPECT_GT(compared - colliding, compared / 10);
  RecordProperty("compared", compared);
  RecordProperty("colliding", colliding);
  RecordProperty("near_contact", near_contact);
  std::printf("compared %d configurations (%d colliding), skipped %d within 0.5 mm of contact\n",
              compared, colliding, near_contact);
}

}  // namespace
}  // namespace manip
