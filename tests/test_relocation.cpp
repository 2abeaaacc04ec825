// Moves that are only possible by first pushing another piece out of the way (relocate: aside)
// and back (restore), on config/scenes/blocked_centre.yaml: every square taken but the centre.
// Every phase is re-checked independently (exact push rule, collisions among the objects where
// they are at that moment); the simulator shows where the pieces really end.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "manip/grasper.hpp"
#include "result_check.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;
using ::testing::Not;

namespace manip {
namespace {

class Relocating : public ::testing::Test {
 protected:
  void SetUp() override {
    robot = Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
    scene = Scene::load((test::sourceDir() / "config/scenes/blocked_centre.yaml").string());
    request = *scene.request;
  }
  static double distance(const PlanarPose& pose, const Eigen::Vector2d& to) {
    return std::hypot(pose.x - to.x(), pose.y - to.y());
  }
  // The moved piece on the target, every other piece back where it was (within 10 mm).
  void expectEveryPieceWhereItBelongs(const GraspResult& ran) const {
    expectEveryPieceWhereItBelongs(scene, request, ran);
  }
  static void expectEveryPieceWhereItBelongs(const Scene& scene, const Request& request,
                                             const GraspResult& ran) {
    ASSERT_EQ(ran.objects.size(), scene.objects.size());
    for (const ObjectState& seen : ran.objects) {
      const SceneObject* before = scene.find(seen.name);
      ASSERT_NE(before, nullptr);
      const Eigen::Vector2d belongs =
          seen.name == request.object ? *request.target
                                      : Eigen::Vector2d(before->spec.pose.x, before->spec.pose.y);
      EXPECT_LT(distance(seen.pose, belongs), 0.010) << seen.name;
    }
  }
  static Scene sampleScene(const std::string& file) {
    return Scene::load((test::sourceDir() / "config/scenes" / file).string());
  }
  // The scene's own request planned with the config's Grasper options, `change`d.
  GraspResult planWith(const Scene& table,
                       const std::function<void(RelocationOptions&)>& change) const {
    GrasperOptions options = GrasperOptions::fromConfig(robot->config());
    change(options.relocation);
    return Grasper(*robot, options).plan(table, *table.request);
  }
  // Without what `change` turns off, the scene's request fails as `kind`, saying each of
  // `says` and not `never`.
  void expectFailsWithout(const Scene& table, const std::function<void(RelocationOptions&)>& change,
                          ErrorKind kind, const std::vector<std::string>& says,
                          const std::string& never) const {
    const GraspResult failed = planWith(table, change);
    ASSERT_FALSE(failed.ok);
    EXPECT_EQ(failed.error, kind) << failed.message;
    for (const std::string& text : says) EXPECT_THAT(failed.message, HasSubstr(text));
    EXPECT_THAT(failed.message, Not(HasSubstr(never)));
  }
  std::unique_ptr<Robot> robot;
  Scene scene;
  Request request;
};

TEST_F(Relocating, BlockedCentreFailsWithoutAndSucceedsAside) {
  request.relocate = Relocate::never;
  const GraspResult direct = Grasper(*robot).plan(scene, request);
  ASSERT_FALSE(direct.ok);
  EXPECT_EQ(direct.error, ErrorKind::no_deliver_state) << direct.message;

  request.relocate = Relocate::aside;
  const GraspResult planned = Grasper(*robot).plan(scene, request);
  ASSERT_TRUE(planned.ok) << toString(planned.error) << ": " << planned.message;
  ASSERT_EQ(planned.relocations.size(), 1u);
  const Relocation& pushed = planned.relocations[0];
  EXPECT_NE(pushed.object, request.object);
  EXPECT_FALSE(pushed.restored);
  EXPECT_THAT(planned.message, HasSubstr("pushing " + pushed.object));
  // Aside first (grasp, deliver, disengage of the blocker), then the move itself.
  ASSERT_EQ(planned.phases.size(), 6u);
  for (size_t k = 0; k < 6; ++k)
    EXPECT_EQ(planned.phases[k].object, k < 3 ? pushed.object : request.object) << k;
  // Where it went is free: clear of every other piece, on the table.
  for (const auto& other : scene.objects) {
    if (other.spec.name == pushed.object) continue;
    EXPECT_GT(distance(other.spec.pose, {pushed.to.x, pushed.to.y}), 0.037) << other.spec.name;
  }
  EXPECT_GT(distance(pushed.to, *request.target), 0.037);
  test::recheckResult(*robot, scene, request, planned);
}

// The blocker is pushed aside, the piece in, the blocker back; the simulator executes each
// sub-move and every piece ends where it belongs.
TEST_F(Relocating, RestorePutsTheBlockerBackInTheSimulator) {
  request.relocate = Relocate::restore;
  request.time_limit = 300.0;
  // Each sub-move may take its time: the push back needs seconds of search, more on a busy
  // machine, and this test is about where the pieces end, not how fast.
  GrasperOptions options;
  options.relocation.max_attempt_time = 300.0;
  resetSimulation(*robot, scene);
  const GraspResult ran = Grasper(*robot, options).run(scene, request);
  ASSERT_TRUE(ran.ok) << toString(ran.error) << ": " << ran.message;
  ASSERT_EQ(ran.relocations.size(), 1u);
  EXPECT_TRUE(ran.relocations[0].restored);
  ASSERT_EQ(ran.phases.size(), 9u);
  EXPECT_EQ(ran.phases[8].object, ran.relocations[0].object);
  if (ran.replans == 0) test::recheckResult(*robot, scene, request, ran);
  expectEveryPieceWhereItBelongs(ran);
}

// The same blocked centre on the Bullet + OMPL setup, pushing the blocker aside: planned,
// re-checked and run in the simulator.
TEST_F(Relocating, BlockedCentreAsideRunsWithBulletAndOmpl) {
  robot = Robot::load((test::sourceDir() / "config/handeye_bullet_ompl.yaml").string());
  request.relocate = Relocate::aside;
  request.time_limit = 300.0;
  Grasper grasper(*robot);
  const GraspResult planned = grasper.plan(scene, request);
  ASSERT_TRUE(planned.ok) << toString(planned.error) << ": " << planned.message;
  ASSERT_EQ(planned.relocations.size(), 1u);
  test::recheckResult(*robot, scene, request, planned);
  // The plan as made, one object's move at a time.
  resetSimulation(*robot, scene);
  const GraspResult ran = grasper.execute(scene, request, planned);
  ASSERT_TRUE(ran.ok) << toString(ran.error) << ": " << ran.message;
  bool seen = false;
  for (const ObjectState& object : ran.objects)
    if (object.name == request.object) {
      seen = true;
      EXPECT_LT(distance(object.pose, *request.target), 0.010);
    }
  EXPECT_TRUE(seen);
}

// And the scene's own request, restore, on Bullet + OMPL: the push back into the blocker's
// walled square needs the fingers up to 25 deg off the direction of travel (a push along them
// would take the wrist past its limits), which OMPL's plane search now has. Planned, re-checked
// phase by phase, run in the simulator, every piece where it belongs.
TEST_F(Relocating, RestorePutsTheBlockerBackWithBulletAndOmpl) {
  robot = Robot::load((test::sourceDir() / "config/handeye_bullet_ompl.yaml").string());
  request.relocate = Relocate::restore;
  request.time_limit = 300.0;
  // The config's iteration cap ends each search, not the clock, unless the machine is several
  // times slower than this one (a branch's first round has a tenth of the time).
  GrasperOptions options = GrasperOptions::fromConfig(robot->config());
  options.relocation.max_attempt_time = 300.0;
  Grasper grasper(*robot, options);
  const GraspResult planned = grasper.plan(scene, request);
  ASSERT_TRUE(planned.ok) << toString(planned.error) << ": " << planned.message;
  ASSERT_EQ(planned.relocations.size(), 1u);
  EXPECT_TRUE(planned.relocations[0].restored);
  ASSERT_EQ(planned.phases.size(), 9u);
  test::recheckResult(*robot, scene, request, planned);
  resetSimulation(*robot, scene);
  const GraspResult ran = grasper.execute(scene, request, planned);
  ASSERT_TRUE(ran.ok) << toString(ran.error) << ": " << ran.message;
  expectEveryPieceWhereItBelongs(ran);
}

TEST_F(Relocating, NothingMovableKeepsTheDirectMovesError) {
  for (auto& object : scene.objects)
    if (object.spec.name != request.object) object.movable = false;
  request.relocate = Relocate::aside;
  const GraspResult planned = Grasper(*robot).plan(scene, request);
  ASSERT_FALSE(planned.ok);
  EXPECT_EQ(planned.error, ErrorKind::no_deliver_state);
  EXPECT_THAT(planned.message, HasSubstr("no movable object near the move to push aside"));
  EXPECT_TRUE(planned.phases.empty());
  EXPECT_TRUE(planned.relocations.empty());
}

TEST_F(Relocating, NoFreeSpotIsNamed) {
  GrasperOptions options;
  options.relocation.spot_distances = {};  // nowhere to put anything
  request.relocate = Relocate::aside;
  const GraspResult planned = Grasper(*robot, options).plan(scene, request);
  ASSERT_FALSE(planned.ok);
  EXPECT_EQ(planned.error, ErrorKind::no_deliver_state);
  EXPECT_THAT(planned.message, HasSubstr("no free spot to push "));
  EXPECT_THAT(planned.message, Not(HasSubstr("pushing objects aside did not help")));
}

// config/scenes/walled_in_edge.yaml: game 27's board, every square taken but the middle of the
// far edge. Each hold there touches a neighbour, and none of those can be held to be pushed
// aside: the error says so and names them.
TEST_F(Relocating, TheWalledInEdgeNamesTheNeighboursThatCannotBeMoved) {
  const Scene edge = sampleScene("walled_in_edge.yaml");
  const GraspResult planned = Grasper(*robot).plan(edge, *edge.request);
  ASSERT_FALSE(planned.ok);
  EXPECT_EQ(planned.error, ErrorKind::no_deliver_state) << planned.message;
  EXPECT_THAT(planned.message, HasSubstr("no collision-free way to hold 'next' at the target"));
  // The piece on square 0 could be held, and pushing it aside did not help; the centre's has
  // nowhere to go. Then the nudges near the base, which do not open the far edge either.
  EXPECT_THAT(planned.message, HasSubstr("pushing objects aside did not help (tried blue0 to "));
  EXPECT_THAT(planned.message, ::testing::ContainsRegex("no free spot to push [a-z0-9, ]*green4"));
  EXPECT_THAT(planned.message, HasSubstr("nudging objects outwards did not help"));
  EXPECT_TRUE(planned.phases.empty());
}

TEST_F(Relocating, ABadRequestIsNotRelocatedAround) {
  request.relocate = Relocate::aside;
  request.target = Eigen::Vector2d(5.0, 0.0);
  const GraspResult planned = Grasper(*robot).plan(scene, request);
  EXPECT_EQ(planned.error, ErrorKind::invalid_request) << planned.message;
  EXPECT_THAT(planned.message, Not(HasSubstr("push")));
}

TEST_F(Relocating, AMissingTargetIsAnInvalidRequest) {
  request.relocate = Relocate::restore;
  request.target.reset();
  const GraspResult planned = Grasper(*robot).plan(scene, request);
  EXPECT_EQ(planned.error, ErrorKind::invalid_request) << planned.message;
  EXPECT_THAT(planned.message, HasSubstr("needs 'target'"));
}

// config/scenes/last_corner.yaml: every square taken but the far corner. No blocker can be
// pushed aside, and no carry on the IK branch the piece is taken on from the spawn gets there;
// set down beside the board and taken again from another side, it does. The centre piece can
// also be pushed in, which is how the game filled the corner before (test_tictactoe).
TEST_F(Relocating, TheLastCornerIsReachedBySettingThePieceDownOnTheWay) {
  const Scene corner = sampleScene("last_corner.yaml");
  const Request& corner_request = *corner.request;
  // Without the set-down, as before: no blocker can be pushed aside, and the carry on the
  // branch the piece is taken on from the spawn cannot get there.
  expectFailsWithout(
      corner, [](RelocationOptions& o) { o.max_staging_spots = 0; }, ErrorKind::no_deliver_path,
      {"cannot be carried there", "pushing objects aside did not help (tried "}, "down on the way");

  // With it: set down beside the board, taken again from another side (the IK branch changes
  // there) and pushed in; the way home retraces the way in. Re-checked phase by phase.
  Grasper grasper(*robot);
  const GraspResult planned = grasper.plan(corner, corner_request);
  ASSERT_TRUE(planned.ok) << toString(planned.error) << ": " << planned.message;
  ASSERT_EQ(planned.relocations.size(), 1u);
  const Relocation& staged = planned.relocations[0];
  EXPECT_EQ(staged.object, corner_request.object);
  EXPECT_FALSE(staged.restored);
  EXPECT_THAT(planned.message, HasSubstr("taken again from another side"));
  std::vector<std::string> names;
  for (const Phase& phase : planned.phases) {
    names.push_back(toString(phase.kind));
    EXPECT_EQ(phase.object, corner_request.object);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"grasp", "deliver", "grasp", "deliver", "disengage"}));
  // The set-down spot is on the table, clear of every piece.
  EXPECT_TRUE(corner.onTable({staged.to.x, staged.to.y}));
  for (const auto& other : corner.objects) {
    if (other.spec.name == corner_request.object) continue;
    EXPECT_GT(distance(other.spec.pose, {staged.to.x, staged.to.y}), 0.037) << other.spec.name;
  }
  // The hold is taken again on the other IK branch (the elbow's sign), which a carry cannot
  // change: the reason the set-down is needed.
  const double elbow_first = planned.phases[1].path.back()[1];
  const double elbow_second = planned.phases[3].path.back()[1];
  EXPECT_LT(elbow_first * elbow_second, 0.0) << elbow_first << " then " << elbow_second;
  // The way home from the corner is the way in, back: through where the piece was taken again
  // and on to the arm's start, the rest pose.
  const Path& home = planned.phases[4].path;
  const auto passes = [&](const JointVector& q) {
    return std::any_of(home.begin(), home.end(),
                       [&](const JointVector& p) { return (p - q).cwiseAbs().maxCoeff() < 1e-9; });
  };
  EXPECT_TRUE(passes(planned.phases[2].path.front()));
  EXPECT_TRUE(passes(planned.phases[1].path.front()));
  EXPECT_LT((home.back() - planned.phases[0].path.front()).cwiseAbs().maxCoeff(), 1e-9);
  test::recheckResult(*robot, corner, corner_request, planned);

  // Run in the simulator, one leg at a time: the piece on square 2, every other piece where
  // it was.
  Scene table = corner;
  resetSimulation(*robot, table);
  const GraspResult ran = grasper.execute(table, corner_request, planned);
  ASSERT_TRUE(ran.ok) << toString(ran.error) << ": " << ran.message;
  expectEveryPieceWhereItBelongs(corner, corner_request, ran);

  // The centre piece can still be pushed in instead (the game's shift).
  Request centre_in = corner_request;
  centre_in.object = "blue4";
  const GraspResult in = Grasper(*robot).plan(corner, centre_in);
  ASSERT_TRUE(in.ok) << in.message;
  test::recheckResult(*robot, corner, centre_in, in);
}

// config/scenes/narrow_corner.yaml: the far corner as a game left it, the piece on square 7
// 2 mm nearer the base than its square's centre, which closes the way to every set-down place.
// Nudged 5 mm outwards first (a straight push along the fingers), it opens.
TEST_F(Relocating, AFarCornerPastACrowdedRowIsReachedByNudgingAPieceOutwards) {
  const Scene corner = sampleScene("narrow_corner.yaml");
  const Request& corner_request = *corner.request;
  expectFailsWithout(
      corner, [](RelocationOptions& o) { o.max_nudges = 0; }, ErrorKind::no_deliver_path,
      {"down on the way to take it again did not help"}, "nudging");

  Grasper grasper(*robot);
  const GraspResult planned = grasper.plan(corner, corner_request);
  ASSERT_TRUE(planned.ok) << toString(planned.error) << ": " << planned.message;
  ASSERT_EQ(planned.relocations.size(), 2u);
  const Relocation& nudged = planned.relocations[0];
  EXPECT_NE(nudged.object, corner_request.object);
  EXPECT_TRUE(nudged.nudged);
  EXPECT_FALSE(nudged.restored);
  EXPECT_FALSE(planned.relocations[1].nudged);
  // Outwards, away from the base, by at most the nudge distance: within a restore's 5 mm.
  const Eigen::Vector2d from(nudged.from.x, nudged.from.y), to(nudged.to.x, nudged.to.y);
  EXPECT_GT((to - from).norm(), 0.004);
  EXPECT_LE((to - from).norm(), 0.005 + 1e-9);
  EXPECT_GT(to.norm(), from.norm());
  EXPECT_EQ(planned.relocations[1].object, corner_request.object);  // then set down
  // The nudge is one straight push along the fingers, not searched for: every waypoint's tool
  // on the line from its start to its end, at the start's heading.
  ASSERT_GE(planned.phases.size(), 3u);
  const Phase& push = planned.phases[1];
  EXPECT_EQ(planned.phases[0].object, nudged.object);
  EXPECT_EQ(push.kind, PhaseKind::deliver);
  EXPECT_EQ(push.object, nudged.object);
  EXPECT_EQ(push.planning_time, 0.0);
  const PlanarPose push_start = robot->arm().toolPose(push.path.front());
  const PlanarPose push_end = robot->arm().toolPose(push.path.back());
  const Eigen::Vector2d a(push_start.x, push_start.y), b(push_end.x, push_end.y);
  EXPECT_NEAR((b - a).norm(), (to - from).norm(), 1e-4);
  for (const JointVector& q : push.path) {
    const PlanarPose tool = robot->arm().toolPose(q);
    const Eigen::Vector2d p(tool.x, tool.y), along = (b - a).normalized();
    EXPECT_LT(std::abs(along.x() * (p - a).y() - along.y() * (p - a).x()), 1e-4);
    EXPECT_NEAR(tool.heading, push_start.heading, 1e-6);
  }
  test::recheckResult(*robot, corner, corner_request, planned);

  Scene table = corner;
  resetSimulation(*robot, table);
  const GraspResult ran = grasper.execute(table, corner_request, planned);
  ASSERT_TRUE(ran.ok) << toString(ran.error) << ": " << ran.message;
  expectEveryPieceWhereItBelongs(corner, corner_request, ran);
  // The nudge moved the piece, outwards: what the corner needed.
  for (const ObjectState& seen : ran.objects) {
    if (seen.name == nudged.object) {
      EXPECT_GT(std::hypot(seen.pose.x, seen.pose.y) - from.norm(), 0.003);
    }
  }
}

}  // namespace
}  // namespace manip
