// Joint and pose goals (move_joints, move_pose) for any arm, raised objects, and the pushing
// requests refusing an arm they cannot serve. Plans are judged by independent facts: the
// last waypoint's forward kinematics (urdf_arm's, not the IK solver's) against the goal, and
// every path re-checked at ten times the planner's resolution by the other 3-D checker.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "manip/check/path_recheck.hpp"
#include "manip/grasper.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

namespace fs = std::filesystem;

const fs::path kSixAxis = test::sourceDir() / "config/six_axis_sim.yaml";
const fs::path kSpatialSuite = test::sourceDir() / "benchmarks/scenarios/spatial";

// The robot of `config_file` with `collision` as its checker (with the parameters the config
// gives its own), for planning.
std::unique_ptr<Robot> withChecker(const fs::path& config_file, const std::string& collision) {
  RobotConfig config = RobotConfig::load(config_file.string());
  YAML::Node entry = YAML::Clone(config.roles.at("collision_world").node);
  entry["plugin"] = collision;
  config.roles["collision_world"] = RoleEntry{collision, entry, "test"};
  return Robot::create(std::move(config), RobotUse::planning);
}

std::unique_ptr<Robot> sixAxis(const std::string& collision) {
  return withChecker(kSixAxis, collision);
}

std::string other(const std::string& collision) {
  return collision == "bullet_collision" ? "fcl_collision" : "bullet_collision";
}

// Every phase re-checked by the checker the plan was not made with, unpadded, at 1/10 of the
// planner's resolution; the problems, or none.
std::vector<std::string> recheck(const Robot& robot, const std::string& checker, const Scene& scene,
                                 const Request& request, const GraspResult& result,
                                 const Grasper& grasper) {
  const auto world = test::makePlugin<CollisionWorld>(checker, "{}", nullptr, &robot.arm());
  return check::recheckResult(robot.arm(), *world, scene, request, result,
                              grasper.options().planning.check_resolution / 10, std::nullopt);
}

Scene sceneWith(const std::string& text) {
  test::TempDir dir;
  return Scene::load(dir.write("scene.yaml", text));
}

const char* kTable =
    "arm: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]\n"
    "objects:\n"
    "  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], "
    "movable: false }\n";

class SpatialSuite : public ::testing::TestWithParam<std::string> {};

// The spatial suite, every scene with both 3-D checkers: solved, the goal reached (FK), and
// every path clean under the other checker.
TEST_P(SpatialSuite, EverySceneIsSolvedAndHoldsUnderTheOtherChecker) {
  const std::string collision = GetParam();
  auto robot = sixAxis(collision);
  Grasper grasper(*robot);
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(kSpatialSuite)) {
    if (entry.path().extension() != ".yaml") continue;
    ++scenes;
    SCOPED_TRACE(entry.path().filename().string());
    const Scene scene = Scene::load(entry.path().string());
    ASSERT_TRUE(scene.request);
    const Request& request = *scene.request;
    const GraspResult result = grasper.plan(scene, request);
    ASSERT_TRUE(result.ok) << toString(result.error) << ": " << result.message;
    ASSERT_EQ(result.phases.size(), 1u);
    EXPECT_EQ(result.phases[0].kind, PhaseKind::move);
    const JointVector& end = result.phases[0].path.back();
    if (request.type == RequestType::move_joints) {
      EXPECT_LT((end - *request.joint_goal).cwiseAbs().maxCoeff(), 1e-9);
    } else {
      const Eigen::Isometry3d tool = robot->arm().toolFrame(end);
      EXPECT_LT((tool.translation() - request.pose_goal->position).norm(), 1e-6);
      if (!request.pose_goal->position_only) {
        EXPECT_LT(Eigen::Quaterniond(tool.linear()).angularDistance(request.pose_goal->orientation),
                  1e-5);
      }
    }
    for (const std::string& problem :
         recheck(*robot, other(collision), scene, request, result, grasper)) {
      ADD_FAILURE() << problem;
    }
  }
  EXPECT_GE(scenes, 8);
}

INSTANTIATE_TEST_SUITE_P(Checkers, SpatialSuite,
                         ::testing::Values("bullet_collision", "fcl_collision"));

TEST(SpatialRequests, AJointGoalInCollisionNamesTheBodies) {
  auto robot = sixAxis("fcl_collision");
  Grasper grasper(*robot);
  Scene scene = sceneWith(kTable);
  Request request;
  request.type = RequestType::move_joints;
  request.joint_goal = JointVector::Zero(6);  // stretched out: the wrist dips below the table
  request.joint_goal->operator[](1) = 0.3;    // and the upper arm points down into it
  const GraspResult result = grasper.plan(scene, request);
  EXPECT_EQ(result.error, ErrorKind::no_goal_state);
  EXPECT_EQ(result.failed_step, "move");
  EXPECT_THAT(result.message, HasSubstr("object:table"));
}

TEST(SpatialRequests, APoseOutOfReachSaysSo) {
  auto robot = sixAxis("bullet_collision");
  Grasper grasper(*robot);
  Request request;
  request.type = RequestType::move_pose;
  request.pose_goal = PoseGoal{{1.5, 0.0, 0.3}, Eigen::Quaterniond::Identity(), true};
  const GraspResult result = grasper.plan(sceneWith(kTable), request);
  EXPECT_EQ(result.error, ErrorKind::no_goal_state);
  EXPECT_THAT(result.message, HasSubstr("no IK solution"));
}

TEST(SpatialRequests, ABadJointGoalIsAnInvalidRequest) {
  auto robot = sixAxis("bullet_collision");
  Grasper grasper(*robot);
  Request request;
  request.type = RequestType::move_joints;
  request.joint_goal = JointVector::Zero(5);
  GraspResult result = grasper.plan(sceneWith(kTable), request);
  EXPECT_EQ(result.error, ErrorKind::invalid_request);
  EXPECT_THAT(result.message, HasSubstr("needs 6 joint angles"));
  request.joint_goal = JointVector::Constant(6, 4.0);
  result = grasper.plan(sceneWith(kTable), request);
  EXPECT_EQ(result.error, ErrorKind::invalid_request);
  EXPECT_THAT(result.message, HasSubstr("outside its limits"));
}

// A pushing request for a spatial arm says what the arm takes instead of failing somewhere
// inside the holds.
TEST(SpatialRequests, PushingRequestsRefuseASpatialArm) {
  auto robot = sixAxis("bullet_collision");
  Grasper grasper(*robot);
  const Scene scene = sceneWith(std::string(kTable) +
                                "  - { name: piece, shape: cylinder, radius: 0.02, height: 0.03, "
                                "position: [0.4, 0.1] }\n");
  for (RequestType type : {RequestType::move_to, RequestType::grasp, RequestType::sweep,
                           RequestType::check_movable, RequestType::check_graspable}) {
    Request request = Request::moveTo("piece", {0.4, -0.1});
    request.type = type;
    const GraspResult result = grasper.plan(scene, request);
    EXPECT_EQ(result.error, ErrorKind::invalid_request) << toString(type);
    EXPECT_THAT(result.message, HasSubstr("needs a planar arm")) << toString(type);
    EXPECT_THAT(result.message, HasSubstr("move_joints, move_pose or rest"));
  }
  // Through the relocation planner too, which plans sub-moves of its own.
  Request aside = Request::moveTo("piece", {0.4, -0.1});
  aside.relocate = Relocate::aside;
  const GraspResult result = grasper.plan(scene, aside);
  EXPECT_EQ(result.error, ErrorKind::invalid_request);
  EXPECT_THAT(result.message, HasSubstr("needs a planar arm"));
}

// A piece raised off the table cannot be pushed, whatever the checker takes.
TEST(SpatialRequests, ARaisedPieceIsNotPushed) {
  auto robot = withChecker(test::sourceDir() / "config/handeye_sim.yaml", "bullet_collision");
  Grasper grasper(*robot);
  const Scene scene = sceneWith(
      "objects:\n"
      "  - { name: piece, shape: cylinder, radius: 0.0185, height: 0.03, position: [0.2, 0.2, "
      "0.5] }\n");
  const GraspResult result = grasper.plan(scene, Request::moveTo("piece", {0.23, -0.23}));
  EXPECT_EQ(result.error, ErrorKind::invalid_request);
  EXPECT_THAT(result.message, HasSubstr("'piece' is raised"));
}

TEST(SpatialRequests, AnOrientationThatIsNoRotationIsAnInvalidRequest) {
  auto robot = sixAxis("fcl_collision");
  Grasper grasper(*robot);
  Request request;
  request.type = RequestType::move_pose;
  request.pose_goal = PoseGoal{{0.4, 0.1, 0.3}, Eigen::Quaterniond(0, 0, 0, 0), false};
  const GraspResult result = grasper.plan(sceneWith(kTable), request);
  EXPECT_EQ(result.error, ErrorKind::invalid_request);
  EXPECT_THAT(result.message, HasSubstr("unit quaternion"));
}

// The planar arm takes pose goals too, through its closed form: at its tool's height and
// turned about +z only.
TEST(SpatialRequests, ThePlanarArmTakesAPoseGoalInItsPlane) {
  auto robot =
      Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string(), RobotUse::planning);
  Grasper grasper(*robot);
  const double height = robot->arm().toolFrame(JointVector::Zero(3)).translation().z();
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                                  robot->arm().toolFrame(JointVector::Zero(3)).linear());
  Request request;
  request.type = RequestType::move_pose;
  request.pose_goal = PoseGoal{{0.25, 0.15, height}, turned, false};
  Scene scene;
  const GraspResult result = grasper.plan(scene, request);
  ASSERT_TRUE(result.ok) << result.message;
  const Eigen::Isometry3d tool = robot->arm().toolFrame(result.phases.back().path.back());
  EXPECT_LT((tool.translation() - request.pose_goal->position).norm(), 1e-6);
  EXPECT_LT(Eigen::Quaterniond(tool.linear()).angularDistance(turned), 1e-6);

  request.pose_goal->position.z() += 0.05;  // above the arm's plane: no answer, and why
  const GraspResult above = grasper.plan(scene, request);
  EXPECT_EQ(above.error, ErrorKind::no_goal_state);
  EXPECT_THAT(above.message, HasSubstr("does not take this kind of goal"));
}

TEST(SpatialRequests, ThePlaneCheckerRefusesARaisedObjectByName) {
  auto robot =
      Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string(), RobotUse::planning);
  ObjectSpec shelf{"shelf", Shape::box({0.1, 0.1, 0.02}), {0.2, 0.2, 0.0}, 0.0, 0.3};
  auto world = robot->world().clone();
  try {
    world->addObject(shelf);
    ADD_FAILURE() << "a raised object was taken by the plane checker";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("'shelf' is raised"));
  }
}

// --- the scene format

TEST(SpatialScenes, GoalsAndRaisedObjectsLoad) {
  const Scene scene = sceneWith(
      "objects:\n"
      "  - { name: low, shape: box, size: [0.2, 0.2, 0.1], position: [0.5, 0.0] }\n"
      "  - { name: board, shape: box, size: [0.2, 0.2, 0.02], position: [0.5, 0.0, 0.3] }\n"
      "request: { type: move_pose, position: [0.4, 0.1, 0.2], orientation: [0, 0, 0.6, 0.8] }\n");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(scene.objects[0].spec.elevation, 0.0);
  EXPECT_DOUBLE_EQ(scene.objects[1].spec.elevation, 0.3);
  ASSERT_TRUE(scene.request && scene.request->pose_goal);
  EXPECT_FALSE(scene.request->pose_goal->position_only);
  EXPECT_DOUBLE_EQ(scene.request->pose_goal->orientation.z(), 0.6);
  EXPECT_DOUBLE_EQ(scene.request->pose_goal->orientation.w(), 0.8);
  const Scene joints = sceneWith("request: { type: move_joints, joints: [0.1, 0.2, 0.3] }\n");
  EXPECT_EQ(joints.request->joint_goal->size(), 3);
  const Scene position = sceneWith("request: { type: move_pose, position: [0.4, 0.1, 0.2] }\n");
  EXPECT_TRUE(position.request->pose_goal->position_only);
}

void expectSceneError(const std::string& text, int line, const std::string& message) {
  test::TempDir dir;
  const std::string file = dir.write("scene.yaml", text);
  try {
    Scene::load(file);
    ADD_FAILURE() << "expected an error for:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(SpatialScenes, BadGoalsAndPositionsSayWhere) {
  expectSceneError(
      "request:\n  type: move_pose\n  position: [0.4, 0.1, 0.2]\n"
      "  orientation: [0, 0, 1, 1]\n",
      4, "must be a unit quaternion");
  expectSceneError("request:\n  type: move_to\n  object: a\n  target: [0, 0]\n  joints: [1, 2]\n",
                   5, "joints does not apply to move_to");
  expectSceneError("request:\n  type: move_joints\n  position: [1, 2, 3]\n  joints: [0]\n", 3,
                   "position does not apply to move_joints");
  expectSceneError("request:\n  type: move_pose\n  position: [0.4, 0.1]\n", 3, "position");
  expectSceneError("request:\n  type: move_joints\n", 2, "joints");
  expectSceneError(
      "objects:\n  - { name: a, shape: sphere, radius: 0.1, position: [0, 0, 0, 1] }\n", 2,
      "must be [x, y] or [x, y, z]");
  expectSceneError(
      "objects:\n  - { name: a, shape: sphere, radius: 0.1, position: [0, 0, 1e300] }\n", 2,
      "at most 10 m either way");
  // Footprints that overlap at one height are still an error; one above the other is not.
  expectSceneError(
      "objects:\n"
      "  - { name: a, shape: box, size: [0.2, 0.2, 0.1], position: [0.5, 0.0] }\n"
      "  - { name: b, shape: box, size: [0.2, 0.2, 0.1], position: [0.5, 0.1, 0.05] }\n",
      3, "overlaps object 'a'");
}

}  // namespace
}  // namespace manip
