// The reference planner (tests/reference/), the judge of what a move_to scene asks: its answers
// on benchmark scenes pass the independent re-check, its carrying check refuses what the data
// sheet forbids, and its IK is what forward kinematics says on more than one arm.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "manip/check/path_recheck.hpp"
#include "manip/check/push_rule.hpp"
#include "manip/robot.hpp"
#include "manip/scene.hpp"
#include "reference_kinematics.hpp"
#include "reference_planner.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::unique_ptr<Robot> handEye() {
  return Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
}

// How far behind the tool at path[on] the tools of path[from..to] reach, all on the line
// along its fingers and at its heading; -1 when one is off it or in front.
double runBehind(const ArmModel& arm, const Path& path, size_t from, size_t to, size_t on) {
  const PlanarPose at = arm.toolPose(path[on]);
  const Eigen::Vector2d along(std::cos(at.heading), std::sin(at.heading));
  double run = 0.0;
  for (size_t i = from; i <= to; ++i) {
    const PlanarPose p = arm.toolPose(path[i]);
    const Eigen::Vector2d offset(p.x - at.x, p.y - at.y);
    const double across = std::abs(offset.x() * along.y() - offset.y() * along.x());
    if (across > 1e-6 || offset.dot(along) > 1e-6 ||
        std::abs(wrapAngle(p.heading - at.heading)) > 1e-6)
      return -1.0;
    run = std::max(run, -offset.dot(along));
  }
  return run;
}

class ReferenceScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceScenes, SolvesAndPassesTheRecheck) {
  const auto robot = handEye();
  const auto toolAt = [&](const Path& path, size_t i) { return robot->arm().toolPose(path[i]); };
  const auto empty =
      test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot->arm());
  const Scene scene =
      Scene::load((test::sourceDir() / "benchmarks/scenarios" / GetParam()).string());
  const Request request = *scene.request;
  const auto begun = std::chrono::steady_clock::now();
  const GraspResult result = reference::planMoveTo(robot->arm(), *empty, scene, request);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
  std::cout << GetParam() << ": " << seconds << " s, " << result.message << "\n";
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_EQ(result.phases.size(), 4u);
  EXPECT_EQ(result.phases[0].kind, PhaseKind::grasp);
  EXPECT_EQ(result.phases[1].kind, PhaseKind::deliver);
  EXPECT_EQ(result.phases[2].kind, PhaseKind::disengage);
  EXPECT_EQ(result.phases[3].kind, PhaseKind::rest);
  for (const std::string& problem :
       check::recheckResult(robot->arm(), *empty, scene, request, result, 0.002, check::PushRule{}))
    ADD_FAILURE() << problem;
  const PlanarPose placed = robot->arm().toolPose(result.phases[1].path.back());
  EXPECT_LT(std::hypot(placed.x - request.target->x(), placed.y - request.target->y()), 0.005);
  // The grasp starts at the scene's arm and ends with the tool at the piece.
  EXPECT_EQ(result.phases[0].path.front(), JointVector::Zero(3));
  const PlanarPose held = robot->arm().toolPose(result.phases[0].path.back());
  const PlanarPose piece = scene.find(request.object)->spec.pose;
  EXPECT_LT(std::hypot(held.x - piece.x, held.y - piece.y), 1e-6);
  EXPECT_TRUE(result.phases[3].path.back().isZero());
  // The grasp ends with 45 mm straight in along the fingers; the disengage is 45 mm back out.
  const Path& grasp = result.phases[0].path;
  size_t in_from = grasp.size() - 1;
  while (in_from > 0 && std::hypot(toolAt(grasp, in_from).x - held.x,
                                   toolAt(grasp, in_from).y - held.y) < 0.045 - 1e-6)
    --in_from;
  EXPECT_GT(runBehind(robot->arm(), grasp, in_from, grasp.size() - 1, grasp.size() - 1),
            0.045 - 1e-6);
  const Path& out = result.phases[2].path;
  EXPECT_NEAR(runBehind(robot->arm(), out, 0, out.size() - 1, 0), 0.045, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Benchmarks, ReferenceScenes,
                         ::testing::Values("square4.yaml", "game_move3.yaml", "game_move9.yaml",
                                           "crowded_side.yaml"));

TEST(ReferencePlanner, IsDeterministicForASeed) {
  const auto robot = handEye();
  const auto empty =
      test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot->arm());
  const Scene scene =
      Scene::load((test::sourceDir() / "benchmarks/scenarios/square4.yaml").string());
  reference::ReferenceOptions options;
  options.seed = 7;
  const GraspResult a = reference::planMoveTo(robot->arm(), *empty, scene, *scene.request, options);
  const GraspResult b = reference::planMoveTo(robot->arm(), *empty, scene, *scene.request, options);
  ASSERT_TRUE(a.ok && b.ok);
  ASSERT_EQ(a.phases.size(), b.phases.size());
  for (size_t i = 0; i < a.phases.size(); ++i) EXPECT_EQ(a.phases[i].path, b.phases[i].path);
}

TEST(ReferencePlanner, EndsAtARequestedHeadingAndMayStay) {
  const auto robot = handEye();
  const auto empty =
      test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot->arm());
  const Scene scene =
      Scene::load((test::sourceDir() / "benchmarks/scenarios/square4.yaml").string());
  Request request = *scene.request;
  request.target_heading = -M_PI / 4;  // the fingers pointing away from the base
  request.rest = RestType::stay;
  const GraspResult result = reference::planMoveTo(robot->arm(), *empty, scene, request);
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_EQ(result.phases.size(), 3u);  // no way to rest
  const PlanarPose placed = robot->arm().toolPose(result.phases[1].path.back());
  EXPECT_NEAR(wrapAngle(placed.heading - *request.target_heading), 0.0, 1e-6);
  EXPECT_NEAR(placed.x, request.target->x(), 1e-6);
  EXPECT_NEAR(placed.y, request.target->y(), 1e-6);
  for (const std::string& problem :
       check::recheckResult(robot->arm(), *empty, scene, request, result, 0.002, check::PushRule{}))
    ADD_FAILURE() << problem;
}

TEST(ReferencePlanner, RefusesWhatIsNotAMove) {
  const auto robot = handEye();
  const auto empty =
      test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot->arm());
  const Scene scene =
      Scene::load((test::sourceDir() / "benchmarks/scenarios/square4.yaml").string());
  const GraspResult result =
      reference::planMoveTo(robot->arm(), *empty, scene, Request::moveTo("nothing", {0.2, -0.2}));
  EXPECT_FALSE(result.ok);
  EXPECT_EQ(result.error, ErrorKind::invalid_request);
}

// Hand-made carried paths: the tool from `from` in straight lines and turns in place, IK
// points 0.5 mm / 0.5 deg apart on one branch.
class CarryPath {
 public:
  CarryPath(const ArmModel& arm, const PlanarPose& from) : ik_(arm), pose_(from) { add(pose_); }
  CarryPath& push(double off_fingers, double length) {
    const int steps = static_cast<int>(std::ceil(length / 0.0005));
    const PlanarPose from = pose_;
    for (int i = 1; i <= steps; ++i) {
      const double s = length * i / steps;
      add({from.x + s * std::cos(from.heading + off_fingers),
           from.y + s * std::sin(from.heading + off_fingers), from.heading});
    }
    return *this;
  }
  CarryPath& turn(double angle) {
    const int steps = static_cast<int>(std::ceil(std::abs(angle) / (0.5 * kDeg)));
    const PlanarPose from = pose_;
    for (int i = 1; i <= steps; ++i) add({from.x, from.y, from.heading + angle * i / steps});
    return *this;
  }
  const Path& path() const { return path_; }

 private:
  void add(const PlanarPose& pose) {
    const auto q = ik_.solve(pose, 1);
    ASSERT_TRUE(q) << pose.x << ", " << pose.y;
    path_.push_back(*q);
    pose_ = pose;
  }
  reference::Planar3Ik ik_;
  PlanarPose pose_;
  Path path_;
};

struct CarryCase {
  const char* name;
  double first_angle, first_length, turn, second_angle, second_length;
  bool keeps;
};

TEST(ReferenceCarryCheck, AgreesWithTheDataSheetOnHandMadePaths) {
  const auto robot = handEye();
  const ArmModel& arm = robot->arm();
  const CarryCase cases[] = {
      {"push along the fingers", 0, 0.02, 0, 0, 0, true},
      {"push 30 deg off", 30 * kDeg, 0.02, 0, 0, 0, true},
      {"push 50 deg off", 50 * kDeg, 0.02, 0, 0, 0, false},
      {"pull", M_PI, 0.01, 0, 0, 0, false},
      {"sideways", 90 * kDeg, 0.005, 0, 0, 0, false},
      {"turn 90 in place, then push", 0, 0.0, 90 * kDeg, 0, 0.01, true},
      {"push, turn 60, push", 0, 0.01, 60 * kDeg, 0, 0.01, true},
      // A push of 0.6 mm is never judged; the turn after it is then not in place for the rule
      // (0.6 mm from the anchor), and the first chord after it mixes the creep with the push.
      {"creep, turn 150, push", 0, 0.0006, 150 * kDeg, 0, 0.01, false},
      // Unless the push comes back over the anchor: there the turn is in place after all.
      {"creep, turn 180, push back", 0, 0.0006, M_PI, 0, 0.01, true},
  };
  for (const CarryCase& c : cases) {
    SCOPED_TRACE(c.name);
    CarryPath carried(arm, {0.30, 0.0, -0.75});
    carried.push(c.first_angle, c.first_length).turn(c.turn).push(c.second_angle, c.second_length);
    EXPECT_EQ(reference::keepsCarryRule(arm, carried.path(), 40 * kDeg), c.keeps);
    check::PushRule exact;
    exact.slack = 0.0;
    EXPECT_EQ(check::checkPushRule(carried.path(), check::toolPoseOf(arm), exact).ok(), c.keeps);
  }
}

void expectIkMatchesForwardKinematics(const ArmModel& arm) {
  const reference::Planar3Ik ik(arm);
  std::mt19937 rng(3);
  int solved_other_branch = 0;
  for (int trial = 0; trial < 500; ++trial) {
    JointVector q(3);
    for (int j = 0; j < 3; ++j)
      q[j] =
          std::uniform_real_distribution<double>(arm.joints()[j].lower, arm.joints()[j].upper)(rng);
    const PlanarPose pose = reference::toolOf(arm, q);
    const auto same = ik.solve(pose, ik.branchOf(q));
    ASSERT_TRUE(same);
    EXPECT_LT((*same - q).cwiseAbs().maxCoeff(), 1e-9);
    if (const auto other = ik.solve(pose, -ik.branchOf(q))) {
      const PlanarPose got = reference::toolOf(arm, *other);
      EXPECT_LT(std::hypot(got.x - pose.x, got.y - pose.y), 1e-9);
      EXPECT_LT(std::abs(wrapAngle(got.heading - pose.heading)), 1e-9);
      EXPECT_EQ(ik.branchOf(*other), -ik.branchOf(q));
      ++solved_other_branch;
    }
  }
  EXPECT_GT(solved_other_branch, 50);
  // Beyond the reach there is no answer on either branch.
  EXPECT_FALSE(ik.solve({ik.reach() + 0.01, 0, 0}, 1));
  EXPECT_FALSE(ik.solve({ik.reach() + 0.01, 0, 0}, -1));
}

TEST(ReferenceIk, MatchesForwardKinematicsOnTheHandEyeArm) {
  const auto robot = handEye();
  const reference::Planar3Ik ik(robot->arm());
  // The data sheet's lengths, measured from forward kinematics.
  EXPECT_NEAR(ik.length(0), 0.217, 1e-9);
  EXPECT_NEAR(ik.length(1), 0.186, 1e-9);
  EXPECT_NEAR(ik.length(2), 0.0797, 1e-9);
  expectIkMatchesForwardKinematics(robot->arm());
}

TEST(ReferenceIk, MatchesForwardKinematicsOnTheLongArm) {
  const auto robot = Robot::load((test::sourceDir() / "tests/config/long_arm.yaml").string());
  expectIkMatchesForwardKinematics(robot->arm());
}

}  // namespace
}  // namespace manip
