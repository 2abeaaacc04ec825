// The broad phase: armReach bounds every body of the arm in every configuration (checked by
// forward kinematics of random configurations and the bodies' own corners), and objects
// beyond it change nothing about a plan.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "manip/grasper.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

// Points on the surface of `shape` as placed by `pose`, the farthest ones among them: a box's
// corners, a cylinder's two rims, a sphere's six poles.
std::vector<Eigen::Vector3d> extremePoints(const Shape& shape, const Eigen::Isometry3d& pose) {
  std::vector<Eigen::Vector3d> points;
  if (shape.kind == Shape::Kind::box) {
    for (int corner = 0; corner < 8; ++corner)
      points.push_back(pose * Eigen::Vector3d((corner & 1 ? 0.5 : -0.5) * shape.box_size.x(),
                                              (corner & 2 ? 0.5 : -0.5) * shape.box_size.y(),
                                              (corner & 4 ? 0.5 : -0.5) * shape.box_size.z()));
  } else if (shape.kind == Shape::Kind::cylinder) {
    for (int k = 0; k < 32; ++k) {
      const double a = 2.0 * M_PI * k / 32;
      for (const double z : {-0.5 * shape.height, 0.5 * shape.height})
        points.push_back(
            pose * Eigen::Vector3d(shape.radius * std::cos(a), shape.radius * std::sin(a), z));
    }
  } else if (shape.kind == Shape::Kind::sphere) {
    for (int axis = 0; axis < 3; ++axis)
      for (const double sign : {-1.0, 1.0})
        points.push_back(pose * (sign * shape.radius * Eigen::Vector3d::Unit(axis)));
  } else {
    for (const auto& p : shape.hull_points) points.push_back(pose * p);
  }
  return points;
}

class ArmReachTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ArmReachTest, BoundsEveryBodyInRandomConfigurationsAndIsNotLoose) {
  const auto robot = Robot::load((test::sourceDir() / GetParam()).string());
  const ArmModel& arm = robot->arm();
  const double reach = armReach(arm);
  std::mt19937 rng(7);
  double farthest = 0.0;
  std::vector<Eigen::Isometry3d> frames;
  for (int sample = 0; sample < 3000; ++sample) {
    JointVector q(arm.dof());
    for (int j = 0; j < arm.dof(); ++j)
      q[j] =
          std::uniform_real_distribution<double>(arm.joints()[j].lower, arm.joints()[j].upper)(rng);
    arm.linkFrames(q, frames);
    for (std::size_t link = 0; link < frames.size(); ++link)
      for (const CollisionBody& body : arm.links()[link].bodies)
        for (const auto& point : extremePoints(body.shape, frames[link] * body.origin)) {
          ASSERT_LE(point.norm(), reach + 1e-9) << "link " << link << " at sample " << sample;
          farthest = std::max(farthest, point.norm());
        }
    ASSERT_LE(arm.toolFrame(q).translation().norm(), reach + 1e-9);
  }
  // A bound twice the arm would filter little; this one is within a few centimetres.
  EXPECT_LE(reach, farthest + 0.05) << "farthest body point seen " << farthest;
}

INSTANTIATE_TEST_SUITE_P(Arms, ArmReachTest,
                         ::testing::Values("config/handeye_sim.yaml",
                                           "tests/config/long_arm.yaml"));

// `count` small fixed posts on a ring outside the arm's reach, on the table.
void addFarPosts(Scene& scene, double radius, int count) {
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * M_PI * i / count;
    scene.objects.push_back({{"post" + std::to_string(i),
                              Shape::cylinder(0.002, 0.03),
                              {radius * std::cos(a), radius * std::sin(a), 0.0},
                              0.0},
                             false});
  }
}

TEST(FarObjects, ChangeNothingAboutAPlan) {
  const auto robot = Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
  const Scene near =
      Scene::load((test::sourceDir() / "config/scenes/move_to_centre.yaml").string());
  Scene far = near;
  addFarPosts(far, armReach(robot->arm()) + 0.15, 5000);
  Grasper grasper(*robot);
  const GraspResult without = grasper.plan(near, *near.request);
  const GraspResult with = grasper.plan(far, *far.request);
  ASSERT_TRUE(without.ok) << without.message;
  ASSERT_TRUE(with.ok) << with.message;
  ASSERT_EQ(with.phases.size(), without.phases.size());
  for (std::size_t i = 0; i < with.phases.size(); ++i) {
    ASSERT_EQ(with.phases[i].path.size(), without.phases[i].path.size())
        << toString(with.phases[i].kind);
    for (std::size_t k = 0; k < with.phases[i].path.size(); ++k)
      EXPECT_TRUE(with.phases[i].path[k].isApprox(without.phases[i].path[k]));
  }
}

TEST(FarObjects, AreLeftOutOfThePlanningSceneAndWhatTheArmOrACarriedPieceTouchesStays) {
  const double reach = 0.5, padding = 0.001;
  Scene scene;
  scene.objects.push_back({{"piece", Shape::cylinder(0.02, 0.03), {0.2, 0.0, 0.0}, 0.0}, true});
  addFarPosts(scene, reach + 0.035, 8);  // within the 40 mm a carried piece adds
  addFarPosts(scene, reach + 0.1, 8);
  scene.objects[1].spec.name = "near_post";
  scene.objects.back().spec.name = "wanted";
  scene.objects.back().movable = true;
  const Scene near = objectsWithinReach(scene, reach, padding, "wanted");
  std::vector<std::string> kept;
  for (const auto& object : near.objects) kept.push_back(object.spec.name);
  EXPECT_THAT(kept, ::testing::Contains("piece"));
  EXPECT_THAT(kept, ::testing::Contains("near_post"));
  EXPECT_THAT(kept, ::testing::Contains("wanted")) << "the request's object stays";
  EXPECT_EQ(kept.size(), 1u + 8u + 1u) << "the outer ring is left out, but for 'wanted'";
  // Without a movable piece to carry, the inner ring is beyond what the arm itself touches.
  Scene fixed_only = scene;
  for (auto& object : fixed_only.objects) object.movable = false;
  EXPECT_EQ(objectsWithinReach(fixed_only, reach, padding, "").objects.size(), 1u);
}

// A post within reach is still an obstacle: the filter keeps what the arm can touch. A post
// on the forearm, half-way between the elbow and the wrist at the start, puts the start in
// collision.
TEST(FarObjects, AnObjectTheArmTouchesIsKept) {
  const auto robot = Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
  Scene scene = Scene::load((test::sourceDir() / "config/scenes/move_to_centre.yaml").string());
  std::vector<Eigen::Isometry3d> frames;
  robot->arm().linkFrames(JointVector::Zero(3), frames);
  ASSERT_GE(frames.size(), 3u);
  const Eigen::Vector3d forearm =
      0.5 * (frames[frames.size() - 2].translation() + frames.back().translation());
  scene.objects.push_back(
      {{"post", Shape::cylinder(0.01, 0.03), {forearm.x(), forearm.y(), 0.0}, 0.0}, false});
  const GraspResult planned = Grasper(*robot).plan(scene, *scene.request);
  EXPECT_EQ(planned.error, ErrorKind::start_in_collision) << planned.message;
}

TEST(FarObjects, ARequestForAnObjectOutOfReachFailsWithItsReason) {
  const auto robot = Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
  Scene scene = Scene::load((test::sourceDir() / "config/scenes/move_to_centre.yaml").string());
  Request request = *scene.request;
  request.object = "far";
  scene.objects.push_back({{"far", Shape::cylinder(0.0185, 0.03), {0.9, 0.0, 0.0}, 0.0}, true});
  const GraspResult planned = Grasper(*robot).plan(scene, request);
  EXPECT_FALSE(planned.ok);
  EXPECT_NE(planned.error, ErrorKind::invalid_request) << planned.message;
  EXPECT_THAT(planned.message, ::testing::HasSubstr("far"));
}

}  // namespace
}  // namespace manip
