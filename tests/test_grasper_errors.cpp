// Every error kind a request can produce, each from a scene built to cause it, and the
// simulator showing why the c-bracket constraint exists.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "manip/grasper.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

SceneObject piece(const std::string& name, double x, double y) {
  return {test::gamePiece(name, x, y), true};
}

struct GrasperErrors : ::testing::Test {
  std::unique_ptr<Robot> robot =
      Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
  Grasper grasper{*robot};

  GraspResult expectError(const Scene& scene, const Request& request, ErrorKind kind,
                          const std::string& message) {
    const GraspResult result = grasper.plan(scene, request);
    EXPECT_FALSE(result.ok);
    EXPECT_EQ(toString(result.error), std::string(toString(kind))) << result.message;
    EXPECT_THAT(result.message, HasSubstr(message));
    EXPECT_FALSE(result.failed_step.empty());
    return result;
  }
  // A ring of pieces around the c-bracket at configuration q, leaving out those that touch
  // the arm there: the hand is caged, the forearm leaves through a gap narrower than the
  // bracket's back plate.
  void cage(Scene& scene, const JointVector& q, const std::string& prefix) {
    auto world = test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot->arm());
    const Eigen::Vector3d centre = robot->arm().toolFrame(q) * Eigen::Vector3d(-0.035, 0, 0);
    for (int k = 0; k < 24; ++k) {
      const double a = k * 2 * M_PI / 24;
      ObjectSpec ring =
          test::gamePiece(prefix + std::to_string(k), centre.x() + 0.085 * std::cos(a),
                          centre.y() + 0.085 * std::sin(a));
      ring.padding = 0.0025;
      world->addObject(ring);
      const bool hits = world->inCollision(q);
      world->removeObject(ring.name);
      bool overlaps = false;
      for (const auto& o : scene.objects)
        overlaps |= std::hypot(o.spec.pose.x - ring.pose.x, o.spec.pose.y - ring.pose.y) < 0.04;
      if (!hits && !overlaps)
        scene.objects.push_back({test::gamePiece(ring.name, ring.pose.x, ring.pose.y), true});
    }
  }
  JointVector ik(double x, double y, double heading) const {
    IkSolutions solutions;
    robot->ik().solve({x, y, heading}, solutions);
    EXPECT_GT(solutions.count, 0);
    return solutions.q[0];
  }
};

TEST_F(GrasperErrors, InvalidRequestNamesTheField) {
  Scene scene;
  scene.objects.push_back(piece("blue1", test::kSpawnX, test::kSpawnY));
  scene.objects.push_back({{"post", Shape::box({0.02, 0.02, 0.1}), {0.3, 0.3, 0}, 0}, false});
  Request request = Request::moveTo("", {0.23, -0.23});
  expectError(scene, request, ErrorKind::invalid_request, "move_to needs 'object'");
  request.object = "blue9";
  expectError(scene, request, ErrorKind::invalid_request,
              "no object named 'blue9' in the scene (objects: blue1, post)");
  request.object = "post";
  expectError(scene, request, ErrorKind::invalid_request, "'post' is a fixed obstacle");
  request = Request::moveTo("blue1", {3.0, 0.0});
  expectError(scene, request, ErrorKind::invalid_request,
              "target: (3.000000, 0.000000) is off the table");
  request.target.reset();
  expectError(scene, request, ErrorKind::invalid_request, "move_to needs 'target'");
  scene.arm = (JointVector(3) << 3.0, 0, 0).finished();
  expectError(scene, Request::moveTo("blue1", {0.23, -0.23}), ErrorKind::invalid_request,
              "joint 'shoulder' = 3.000000 is outside its limits");
  scene.arm.reset();
  expectError(scene, Request::sweep(2.0, -4.5), ErrorKind::invalid_request,
              "the shoulder would leave its limits");
}

TEST_F(GrasperErrors, StartInCollision) {
  Scene scene;
  scene.objects.push_back(piece("blue1", test::kSpawnX, test::kSpawnY));
  scene.objects.push_back(piece("on_arm", 0.30, 0.0));
  expectError(scene, Request::moveTo("blue1", {0.23, -0.23}), ErrorKind::start_in_collision,
              "forearm touches object:on_arm");
}

TEST_F(GrasperErrors, PickupAndDropoffUnreachable) {
  Scene scene;
  scene.objects.push_back(piece("far", 0.70, 0.0));
  scene.objects.push_back(piece("blue1", test::kSpawnX, test::kSpawnY));
  expectError(scene, Request::moveTo("far", {0.23, -0.23}), ErrorKind::pickup_unreachable,
              "out of the arm's reach");
  expectError(scene, Request::moveTo("blue1", {0.75, 0.1}), ErrorKind::dropoff_unreachable,
              "out of the arm's reach");
}

TEST_F(GrasperErrors, NoGraspStateWhenThePieceIsHemmedIn) {
  Scene scene;
  scene.objects.push_back(piece("blue1", 0.30, 0.10));
  for (int k = 0; k < 6; ++k)  // touching neighbours all round: no room for a finger
    scene.objects.push_back(piece("n" + std::to_string(k), 0.30 + 0.0375 * std::cos(k * M_PI / 3),
                                  0.10 + 0.0375 * std::sin(k * M_PI / 3)));
  expectError(scene, Request::moveTo("blue1", {0.23, -0.23}), ErrorKind::no_grasp_state,
              "no collision-free way to hold 'blue1'");
}

TEST_F(GrasperErrors, NoDeliverStateWhenTheTargetIsTaken) {
  Scene scene;
  scene.objects.push_back(piece("blue1", test::kSpawnX, test::kSpawnY));
  scene.objects.push_back(piece("green1", 0.23, -0.23));
  expectError(scene, Request::moveTo("blue1", {0.23, -0.23}), ErrorKind::no_deliver_state,
              "object:green1");
}

TEST_F(GrasperErrors, NoGraspPathWhenTheHandStartsCaged) {
  Scene scene;
  scene.arm = ik(0.30, -0.10, -0.3);
  cage(scene, *scene.arm, "cage");
  scene.objects.push_back(piece("blue1", test::kSpawnX, test::kSpawnY));
  GrasperOptions options;
  options.planning.max_iterations = 3000;
  Grasper quick(*robot, options);
  const GraspResult result = quick.plan(scene, Request::moveTo("blue1", {0.23, -0.23}));
  EXPECT_EQ(toString(result.error), std::string("no_grasp_path")) << result.message;
}

TEST_F(GrasperErrors, NoDeliverPathIntoACage) {
  // The only way to hold the piece at the target is with the hand inside a cage it cannot enter.
  Scene scene;
  const Eigen::Vector2d target(0.30, -0.10);
  scene.arm = (JointVector(3) << 1.5, 0.0, 0.0).finished();
  scene.objects.push_back(piece("blue1", test::kSpawnX, test::kSpawnY));
  cage(scene, ik(target.x(), target.y(), -0.3), "cage");
  GrasperOptions options;
  options.planning.max_iterations = 3000;
  Grasper quick(*robot, options);
  Request request = Request::moveTo("blue1", target);
  request.rest = RestType::stay;
  const GraspResult result = quick.plan(scene, request);
  EXPECT_EQ(toString(result.error), std::string("no_deliver_path")) << result.message;
}

TEST_F(GrasperErrors, NoRestPathWhenTheRestStateIsBlocked) {
  Scene scene;
  scene.objects.push_back(piece("blue1", test::kSpawnX, test::kSpawnY));
  Request request = Request::moveTo("blue1", {0.23, -0.23});
  request.rest_state = (JointVector(3) << 0.0, 0.0, 0.0).finished();
  scene.objects.push_back(piece("at_rest", 0.45, 0.0));  // where the resting hand would be
  scene.arm = (JointVector(3) << 1.0, 0.0, 0.0).finished();
  expectError(scene, request, ErrorKind::no_rest_path, "no disengage path");
}

TEST_F(GrasperErrors, TimeoutWhenTheTimeLimitRunsOut) {
  Scene scene;
  scene.objects.push_back(piece("blue1", test::kSpawnX, test::kSpawnY));
  Request request = Request::moveTo("blue1", {0.23, -0.23});
  request.time_limit = 1e-9;
  expectError(scene, request, ErrorKind::timeout, "time limit");
}

TEST_F(GrasperErrors, LostObjectWhenThePieceRollsAway) {
  // A ball is pushed like a piece but keeps rolling when the bracket stops.
  Scene scene;
  scene.objects.push_back(
      {{"ball", Shape::sphere(0.012), {test::kSpawnX, test::kSpawnY, 0}, 0}, true});
  resetSimulation(*robot, scene);
  const GraspResult result = grasper.run(scene, Request::moveTo("ball", {0.23, -0.23}));
  EXPECT_EQ(toString(result.error), std::string("lost_object")) << result.message;
}

// The simulator makes the constraint matter: the same piece, pulled back by the bracket,
// stays where it was; pushed along the planned, constrained path, it arrives.
TEST_F(GrasperErrors, PullingTheBracketBackLosesThePiecePushingDelivers) {
  Scene scene;
  scene.objects.push_back(piece("blue1", test::kSpawnX, test::kSpawnY));
  Request request = Request::moveTo("blue1", {0.23, -0.23});
  request.rest = RestType::stay;
  const GraspResult planned = grasper.plan(scene, request);
  ASSERT_TRUE(planned.ok) << planned.message;
  const Path& grasp = planned.phases[0].path;
  const JointVector held = grasp.back();

  // Pull: from the grasp, the bracket backs away along its axis, towards where the fingers
  // come from, which the constraint forbids.
  const Eigen::Isometry3d at_grasp = robot->arm().toolFrame(held);
  const double heading = std::atan2(at_grasp.linear()(1, 0), at_grasp.linear()(0, 0));
  Path pull{held};
  IkSolutions solutions;
  for (int k = 1; k <= 20; ++k) {
    const Eigen::Vector2d p = at_grasp.translation().head<2>() -
                              0.005 * k * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    robot->ik().solve({p.x(), p.y(), heading}, solutions);
    int best = 0;
    for (int s = 1; s < solutions.count; ++s)
      if ((solutions.q[s] - pull.back()).norm() < (solutions.q[best] - pull.back()).norm())
        best = s;
    ASSERT_GT(solutions.count, 0);
    pull.push_back(solutions.q[best]);
  }
  Actuator& sim = *robot->actuator();
  ASSERT_NE(sim.simulation(), nullptr);
  sim.simulation()->reset(JointVector::Zero(3), {scene.objects[0].spec});
  Trajectory approach, pulling;
  for (size_t k = 0; k < grasp.size(); ++k) {
    approach.points.push_back(grasp[k]);
    approach.times.push_back(0.2 * k);
  }
  for (size_t k = 0; k < pull.size(); ++k) {
    pulling.points.push_back(pull[k]);
    pulling.times.push_back(0.1 * k);
  }
  ASSERT_TRUE(sim.execute(approach).ok);
  ASSERT_TRUE(sim.execute(pulling).ok);
  const PlanarPose left = sim.observer()->observeObjects()[0].pose;
  const Eigen::Vector3d tool = robot->arm().toolFrame(pull.back()).translation();
  EXPECT_GT(std::hypot(left.x - tool.x(), left.y - tool.y()), 0.03)
      << "the piece should not follow a pulling bracket";

  resetSimulation(*robot, scene);
  const GraspResult pushed = grasper.run(scene, request);
  ASSERT_TRUE(pushed.ok) << pushed.message;
  EXPECT_LT(std::hypot(pushed.objects[0].pose.x - 0.23, pushed.objects[0].pose.y + 0.23), 0.010);
}

}  // namespace
}  // namespace manip
