// The Grasper end to end in the simulator, with both shipped configs: pieces placed on every
// square around earlier ones, the sweep, every error kind, and why the constraint exists.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "manip/grasper.hpp"
#include "path_check.hpp"
#include "result_check.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

SceneObject piece(const std::string& name, double x, double y) {
  return {test::gamePiece(name, x, y), true};
}

void recheck(const Robot& robot, const Scene& scene, const Request& request,
             const GraspResult& result) {
  test::recheckResult(robot, scene, request, result);
}

class GrasperTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    robot = Robot::load((test::sourceDir() / "config" / GetParam()).string());
  }
  void resetSim(const Scene& scene) { resetSimulation(*robot, scene); }
  std::unique_ptr<Robot> robot;
};

TEST_P(GrasperTest, PlacesAPieceOnEverySquareAroundTheOthers) {
  Grasper grasper(*robot);
  Scene scene;
  // Far squares first: the arm reaches the board from the base side, so near pieces placed
  // early would wall off the far squares. Later moves reach between and around placed pieces.
  const int order[9] = {1, 0, 2, 3, 5, 4, 6, 8, 7};
  int rechecked = 0;
  for (int move = 0; move < static_cast<int>(std::size(order)); ++move) {
    const int square = order[move];
    const std::string name = "piece" + std::to_string(move);
    scene.objects.push_back(piece(name, test::kSpawnX, test::kSpawnY));
    resetSim(scene);
    Request request = Request::moveTo(name, {test::kSquareX[square], test::kSquareY[square]});
    // Outcomes must not depend on how fast this machine is today (deliveries share the
    // request's time, so a loaded machine would change which branches are tried): a limit
    // far above the second or so the slowest square takes under the sanitizers.
    request.time_limit = 300.0;
    const GraspResult result = grasper.run(scene, request);
    ASSERT_TRUE(result.ok) << "square " << square << ": " << toString(result.error) << " at "
                           << result.failed_step << ": " << result.message;
    // The plan that was run, re-checked against this scene (unless a slip made the run re-plan
    // from what it saw, a scene this test does not know).
    if (result.replans == 0) {
      recheck(*robot, scene, request, result);
      ++rechecked;
    }
    for (const auto& seen : result.objects) {
      SceneObject* object = nullptr;
      for (auto& o : scene.objects)
        if (o.spec.name == seen.name) object = &o;
      ASSERT_NE(object, nullptr);
      if (seen.name == name) {
        EXPECT_LT(
            std::hypot(seen.pose.x - test::kSquareX[square], seen.pose.y - test::kSquareY[square]),
            0.010)
            << "square " << square;
      } else {
        EXPECT_LT(std::hypot(seen.pose.x - object->spec.pose.x, seen.pose.y - object->spec.pose.y),
                  0.005)
            << seen.name << " was knocked";
      }
      object->spec.pose = seen.pose;
    }
    scene.arm = robot->actuator()->jointState();
  }
  EXPECT_GE(rechecked, static_cast<int>(std::size(order)) / 2) << "most moves run as planned";
}

TEST_P(GrasperTest, SweepClearsTheBoard) {
  Scene scene;
  for (int i = 0; i < 9; ++i)
    scene.objects.push_back(piece("p" + std::to_string(i), test::kSquareX[i], test::kSquareY[i]));
  resetSim(scene);
  Request sweep = Request::sweep(M_PI / 2, -M_PI);
  sweep.time_limit = 120.0;
  const GraspResult result = Grasper(*robot).run(scene, sweep);
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_EQ(result.phases.size(), 3u);
  EXPECT_EQ(result.phases[1].kind, PhaseKind::sweep);
  // The board: a 3 x 3 grid of 75 mm squares centred at (0.23, -0.23), turned 45 degrees.
  for (const auto& seen : result.objects) {
    const double dx = seen.pose.x - 0.23, dy = seen.pose.y + 0.23;
    const double u = (dx - dy) / std::sqrt(2.0), v = (dx + dy) / std::sqrt(2.0);
    EXPECT_TRUE(std::abs(u) > 0.1125 + test::kPieceRadius ||
                std::abs(v) > 0.1125 + test::kPieceRadius)
        << seen.name << " is still on the board at " << seen.pose.x << ", " << seen.pose.y;
  }
}

TEST_P(GrasperTest, PlanOnlyRequestsPlanWithoutMoving) {
  Scene scene;
  scene.objects.push_back(piece("p", test::kSpawnX, test::kSpawnY));
  resetSim(scene);
  Grasper grasper(*robot);
  Request check = Request::moveTo("p", {0.23, -0.23});
  check.time_limit = 120.0;
  check.type = RequestType::check_movable;
  const GraspResult movable = grasper.run(scene, check);
  ASSERT_TRUE(movable.ok) << movable.message;
  ASSERT_EQ(movable.phases.size(), 3u);
  EXPECT_EQ(movable.phases[0].kind, PhaseKind::grasp);
  EXPECT_EQ(movable.phases[1].kind, PhaseKind::deliver);
  EXPECT_EQ(movable.phases[2].kind, PhaseKind::disengage);
  check.type = RequestType::check_graspable;
  const GraspResult graspable = grasper.plan(scene, check);
  ASSERT_TRUE(graspable.ok);
  EXPECT_EQ(graspable.phases.size(), 1u);
  EXPECT_LT((robot->actuator()->jointState()).norm(), 1e-12)
      << "plan-only requests must not move the arm";
  // A grasp request leaves the arm holding the piece; rest brings it home.
  check.type = RequestType::grasp;
  ASSERT_TRUE(grasper.run(scene, check).ok);
  const Eigen::Vector3d tool =
      robot->arm().toolFrame(robot->actuator()->jointState()).translation();
  EXPECT_LT(std::hypot(tool.x() - test::kSpawnX, tool.y() - test::kSpawnY), 0.003);
  scene.arm = robot->actuator()->jointState();
  Request rest;
  rest.type = RequestType::rest;
  ASSERT_TRUE(grasper.run(scene, rest).ok);
  EXPECT_LT(robot->actuator()->jointState().norm(), 1e-9);
}

// Six neighbours placed (squares 0, 1, 2, 3, 5, 6) and the next piece to the centre: the 38 mm
// between neighbours is narrower than the bracket, so the only way in is the corridor past the
// empty squares 7 and 8, pushed the whole way. (It failed in 43 ms before the time limit was
// the planner's budget; the benchmark scenario is the same scene.)
// The native planner's steered growth finds it; OMPL's planners, extending along straight
// joint-space lines, do not within minutes (see docs/architecture.md), so this runs native.
TEST(GrasperCorridor, ReachesTheCentreBetweenSixNeighbours) {
  const auto robot = Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
  const Scene scene =
      Scene::load((test::sourceDir() / "benchmarks/scenarios/crowded_centre.yaml").string());
  Request request = *scene.request;
  request.time_limit = 120.0;
  const GraspResult planned = Grasper(*robot).plan(scene, request);
  ASSERT_TRUE(planned.ok) << toString(planned.error) << ": " << planned.message;
  recheck(*robot, scene, request, planned);
}

// Another planar 3R arm (other lengths, limits and names, tests/robots/long_arm.urdf), set up
// by its config alone: the plan obeys the push rule and the simulator lands the piece.
TEST(SecondArm, PlansAndPushesThroughItsConfigAlone) {
  const auto robot = Robot::load((test::sourceDir() / "tests/config/long_arm.yaml").string());
  EXPECT_EQ(robot->arm().joints()[1].name, "j_mid");
  Scene scene;
  scene.objects.push_back(piece("p", 0.30, 0.20));
  scene.objects.push_back(piece("placed", 0.36, -0.05));
  scene.arm = (JointVector(3) << -0.5, 0.0, 0.0).finished();
  Request request = Request::moveTo("p", {0.33, -0.18});
  request.time_limit = 120.0;
  Grasper grasper(*robot);
  const GraspResult planned = grasper.plan(scene, request);
  ASSERT_TRUE(planned.ok) << toString(planned.error) << ": " << planned.message;
  recheck(*robot, scene, request, planned);
  resetSimulation(*robot, scene);
  const GraspResult ran = grasper.run(scene, request);
  ASSERT_TRUE(ran.ok) << toString(ran.error) << ": " << ran.message;
  for (const auto& seen : ran.objects) {
    if (seen.name == "p") {
      EXPECT_LT(std::hypot(seen.pose.x - 0.33, seen.pose.y + 0.18), 0.010);
    }
  }
}

// p from the spawn point to the centre, q on square 0, with the default config.
class GrasperSimulation : public ::testing::Test {
 protected:
  void SetUp() override {
    robot = Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
    scene.objects.push_back(piece("p", test::kSpawnX, test::kSpawnY));
    scene.objects.push_back(piece("q", test::kSquareX[0], test::kSquareY[0]));
    request = Request::moveTo("p", {test::kSquareX[4], test::kSquareY[4]});
    request.time_limit = 120.0;
  }
  std::unique_ptr<Robot> robot;
  Scene scene;
  Request request;
};

// The native planner is seeded end to end, so the whole run repeats exactly. (OMPL's path
// simplifier draws from a generator OMPL seeds once per process: see test_planners.cpp.)
TEST_F(GrasperSimulation, RunsAreDeterministic) {
  Grasper grasper(*robot);
  resetSimulation(*robot, scene);
  const GraspResult first = grasper.run(scene, request);
  resetSimulation(*robot, scene);
  const GraspResult second = grasper.run(scene, request);
  ASSERT_TRUE(first.ok && second.ok);
  ASSERT_EQ(first.objects.size(), second.objects.size());
  for (size_t i = 0; i < first.objects.size(); ++i) {
    EXPECT_EQ(first.objects[i].pose.x, second.objects[i].pose.x);
    EXPECT_EQ(first.objects[i].pose.y, second.objects[i].pose.y);
    EXPECT_EQ(first.objects[i].pose.heading, second.objects[i].pose.heading);
  }
}

// A caller that planned a move to decide something (the game, choosing a square) executes that
// plan instead of planning again: the phases run are the ones planned, nothing is re-planned,
// and the piece lands. A failed plan is handed back as it is, the arm left where it was.
TEST_F(GrasperSimulation, ExecutesAPlanMadeEarlier) {
  Request check = request;
  check.type = RequestType::check_movable;
  Grasper grasper(*robot);
  resetSimulation(*robot, scene);
  const GraspResult planned = grasper.plan(scene, check);
  ASSERT_TRUE(planned.ok) << planned.message;
  EXPECT_LT(robot->actuator()->jointState().norm(), 1e-12) << "planning moved the arm";

  const GraspResult ran = grasper.execute(scene, request, planned);
  ASSERT_TRUE(ran.ok) << toString(ran.error) << ": " << ran.message;
  EXPECT_EQ(ran.request, RequestType::move_to);
  EXPECT_EQ(ran.replans, 0);
  EXPECT_EQ(ran.planning_time, planned.planning_time);
  ASSERT_EQ(ran.phases.size(), planned.phases.size());
  for (size_t i = 0; i < ran.phases.size(); ++i) {
    ASSERT_EQ(ran.phases[i].path.size(), planned.phases[i].path.size())
        << toString(ran.phases[i].kind);
    for (size_t k = 0; k < ran.phases[i].path.size(); ++k)
      EXPECT_EQ(ran.phases[i].path[k], planned.phases[i].path[k])
          << toString(ran.phases[i].kind) << " " << k;
  }
  EXPECT_THAT(ran.message, HasSubstr("moved p to"));
  bool seen = false;
  for (const auto& object : ran.objects)
    if (object.name == "p") {
      seen = true;
      EXPECT_LT(std::hypot(object.pose.x - test::kSquareX[4], object.pose.y - test::kSquareY[4]),
                0.010);
    }
  EXPECT_TRUE(seen) << "the simulator reports no p";

  // A plan-only request has nothing to execute: the plan comes back, the arm stays.
  resetSimulation(*robot, scene);
  const GraspResult checked = grasper.execute(scene, check, planned);
  EXPECT_TRUE(checked.ok);
  EXPECT_EQ(checked.request, RequestType::check_movable);
  EXPECT_TRUE(checked.objects.empty());
  EXPECT_LT(robot->actuator()->jointState().norm(), 1e-12);

  // A plan that failed (the target under q) is handed back; the arm does not move.
  resetSimulation(*robot, scene);
  Request onto_q = request;
  onto_q.target = Eigen::Vector2d(test::kSquareX[0], test::kSquareY[0]);
  onto_q.type = RequestType::check_movable;
  const GraspResult failed = grasper.plan(scene, onto_q);
  ASSERT_FALSE(failed.ok);
  onto_q.type = RequestType::move_to;
  const GraspResult not_run = grasper.execute(scene, onto_q, failed);
  EXPECT_FALSE(not_run.ok);
  EXPECT_EQ(not_run.error, failed.error);
  EXPECT_EQ(not_run.message, failed.message);
  EXPECT_LT(robot->actuator()->jointState().norm(), 1e-12);
}

// A plan made on one table, checked on the table as seen a little later: it holds while
// nothing is in its way where the pieces now stand, and says why not otherwise.
TEST_F(GrasperSimulation, RevalidatesAPlanOnTheTableAsSeen) {
  Request check = request;
  check.type = RequestType::check_movable;
  Grasper grasper(*robot);
  const GraspResult planned = grasper.plan(scene, check);
  ASSERT_TRUE(planned.ok) << planned.message;
  EXPECT_EQ(grasper.revalidate(scene, check, planned), "");

  auto moved = [&](const std::string& name, double dx, double dy) {
    Scene seen = scene;
    for (auto& object : seen.objects)
      if (object.spec.name == name) object.spec.pose.x += dx, object.spec.pose.y += dy;
    return seen;
  };
  // q, which the plan does not touch, 2 mm off: the plan holds, and executed it puts p on the
  // square.
  Scene seen = moved("q", 0.002, -0.001);
  EXPECT_EQ(grasper.revalidate(seen, check, planned), "");
  resetSimulation(*robot, seen);
  const GraspResult ran = grasper.execute(seen, request, planned);
  ASSERT_TRUE(ran.ok) << ran.message;
  EXPECT_EQ(ran.replans, 0);
  const auto p = std::find_if(ran.objects.begin(), ran.objects.end(),
                              [](const ObjectState& object) { return object.name == "p"; });
  ASSERT_NE(p, ran.objects.end()) << "the simulator reports no p";
  EXPECT_LT(std::hypot(p->pose.x - test::kSquareX[4], p->pose.y - test::kSquareY[4]), 0.010);

  // p 8 mm off: the plan's hold runs into it.
  const std::string off = grasper.revalidate(moved("p", 0.008, 0.0), check, planned);
  EXPECT_THAT(off, HasSubstr("grasp p"));
  EXPECT_THAT(off, HasSubstr("object:p"));
  // A piece where the carry passes, halfway along it.
  const Phase* deliver = nullptr;
  for (const Phase& phase : planned.phases)
    if (phase.kind == PhaseKind::deliver) deliver = &phase;
  ASSERT_NE(deliver, nullptr);
  const PlanarPose halfway = robot->arm().toolPose(deliver->path[deliver->path.size() / 2]);
  Scene blocked = scene;
  blocked.objects.push_back(piece("r", halfway.x, halfway.y));
  const std::string why = grasper.revalidate(blocked, check, planned);
  EXPECT_THAT(why, HasSubstr(" p: the motion to waypoint"));  // the grasp may pass there too
  EXPECT_THAT(why, HasSubstr("is blocked"));
  EXPECT_THAT(why, HasSubstr("object:r"));
  // The arm somewhere else than where the plan starts.
  Scene elsewhere = scene;
  elsewhere.arm = JointVector::Constant(robot->arm().dof(), 0.2);
  EXPECT_THAT(grasper.revalidate(elsewhere, check, planned),
              HasSubstr("starts from another arm configuration"));
  // A target 7 mm from the one planned for.
  Request further = check;
  further.target = *check.target + Eigen::Vector2d(0.007, 0.0);
  EXPECT_THAT(grasper.revalidate(scene, further, planned), HasSubstr("7.0"));
  // A table without the piece the plan moves.
  Scene without_p = scene;
  std::erase_if(without_p.objects, [](const SceneObject& o) { return o.spec.name == "p"; });
  EXPECT_THAT(grasper.revalidate(without_p, check, planned), HasSubstr("no object 'p'"));
  // A plan that failed holds nowhere.
  GraspResult failed = planned;
  failed.ok = false;
  failed.message = "for the test";
  EXPECT_THAT(grasper.revalidate(scene, check, failed), HasSubstr("the plan failed"));
}

// Without an actuator there is nothing to execute on: a clear error, from run() and execute().
TEST(GrasperWithoutActuator, RunAndExecuteSaySo) {
  test::TempDir dir;
  std::string text = test::readFile(test::sourceDir() / "config/handeye_sim.yaml");
  for (const char* line : {"  actuator:", "  camera:"}) {  // the camera needs the simulator
    const auto at = text.find(line);
    ASSERT_NE(at, std::string::npos) << line;
    text.erase(at, text.find('\n', at) - at + 1);
  }
  const auto urdf = text.find("../robots");
  ASSERT_NE(urdf, std::string::npos);
  text.replace(urdf, 2, (test::sourceDir() / "config" / "..").lexically_normal().string());
  const auto robot = Robot::load(dir.write("no_actuator.yaml", text));
  ASSERT_EQ(robot->actuator(), nullptr);
  Scene scene;
  scene.objects.push_back(piece("p", test::kSpawnX, test::kSpawnY));
  Request request = Request::moveTo("p", {test::kSquareX[4], test::kSquareY[4]});
  Grasper grasper(*robot);
  GraspResult planned;
  planned.ok = true;
  for (const GraspResult& result :
       {grasper.run(scene, request), grasper.execute(scene, request, planned)}) {
    EXPECT_FALSE(result.ok);
    EXPECT_EQ(result.error, ErrorKind::invalid_request);
    EXPECT_EQ(result.failed_step, "execute");
    EXPECT_THAT(result.message, HasSubstr("no actuator"));
  }
}

INSTANTIATE_TEST_SUITE_P(Configs, GrasperTest,
                         ::testing::Values("handeye_sim.yaml", "handeye_bullet_ompl.yaml"),
                         [](const auto& info) {
                           return info.param == "handeye_sim.yaml" ? std::string("sim")
                                                                   : std::string("bullet_ompl");
                         });

}  // namespace
}  // namespace manip
