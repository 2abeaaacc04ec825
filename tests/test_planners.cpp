// Every planner on a scene suite, every returned path re-checked independently
// (path_check.hpp): collisions at 10x the planner's resolution in the unpadded world, joint
// limits, and on constrained problems the c-bracket rule on every sub-step.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "manip/motion_constraint.hpp"
#include "manip/motion_validator.hpp"
#include "manip/planner.hpp"
#include "path_check.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

constexpr double kPadding = 0.002;  // the planning world's inflation; the re-check has none

struct PlannerCase {
  std::string plugin;
  std::string yaml;
  std::string label;
};

void PrintTo(const PlannerCase& c, std::ostream* out) { *out << c.label; }

class PlannerTest : public ::testing::TestWithParam<PlannerCase> {
 protected:
  void SetUp() override {
    planner =
        test::makePlugin<Planner>(GetParam().plugin, GetParam().yaml, nullptr, arm.get(), ik.get());
  }
  void addPiece(const std::string& name, double x, double y) {
    ObjectSpec piece = test::gamePiece(name, x, y);
    exact->addObject(piece);
    piece.padding = kPadding;
    padded->addObject(piece);
  }
  JointVector ikNear(double x, double y, double heading, int branch = 1) const {
    IkSolutions solutions;
    ik->solve({x, y, heading}, solutions);
    for (int s = 0; s < solutions.count; ++s)
      if (solutions.branch[s] == branch || solutions.branch[s] == 0) return solutions.q[s];
    if (solutions.count > 0) return solutions.q[0];
    ADD_FAILURE() << "no IK solution at " << x << ", " << y << ", " << heading;
    return JointVector::Zero(3);
  }
  PlanningProblem problem(const JointVector& start, std::vector<JointVector> goals,
                          bool constrained = false) const {
    PlanningProblem p;
    p.start = start;
    p.goals = std::move(goals);
    p.world = padded.get();
    p.constraint = constrained ? constraint.get() : nullptr;
    p.parameters.check_resolution = 0.005;
    p.parameters.step_size = 0.1;
    p.parameters.time_limit = 10.0;
    p.parameters.max_iterations = 20000;
    return p;
  }
  // Solves and re-checks; returns the path.
  Path solveAndCheck(const PlanningProblem& p) {
    const PlanningResult result = planner->plan(p);
    EXPECT_EQ(result.status, PlanStatus::solved)
        << toString(result.status) << ": " << result.message;
    if (!result.solved()) return {};
    EXPECT_TRUE((result.path.front() - p.start).norm() < 1e-12);
    bool ends_at_goal = false;
    for (const auto& goal : p.goals) ends_at_goal |= (result.path.back() - goal).norm() < 1e-12;
    EXPECT_TRUE(ends_at_goal);
    std::optional<test::BracketRule> rule;
    if (p.constraint) rule = test::BracketRule{};
    const auto problem_found =
        test::recheckPath(*arm, *exact, result.path, p.parameters.check_resolution / 10, rule);
    EXPECT_FALSE(problem_found.has_value()) << *problem_found;
    return result.path;
  }
  // The hand inside a ring of pieces, the forearm through a gap narrower than the bracket's
  // back plate: the goal is valid but cannot be reached.
  void cage(const JointVector& goal) {
    const Eigen::Vector3d centre = arm->toolFrame(goal) * Eigen::Vector3d(-0.035, 0, 0);
    int n = 0;
    for (int k = 0; k < 24; ++k) {
      const double a = k * 2 * M_PI / 24;
      const double x = centre.x() + 0.085 * std::cos(a), y = centre.y() + 0.085 * std::sin(a);
      auto probe = test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, arm.get());
      ObjectSpec piece = test::gamePiece("probe", x, y);
      piece.padding = kPadding;
      probe->addObject(piece);
      if (!probe->inCollision(goal)) addPiece("cage" + std::to_string(n++), x, y);
    }
    ASSERT_FALSE(padded->inCollision(goal));
  }
  bool directMotionValid(const JointVector& a, const JointVector& b,
                         bool constrained = false) const {
    return MotionValidator(*arm, *padded, constrained ? constraint.get() : nullptr, 0.005)
        .motionValid(a, b);
  }

  std::unique_ptr<ArmModel> arm = test::loadArm();
  std::unique_ptr<IkSolver> ik =
      test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  std::unique_ptr<MotionConstraint> constraint =
      test::makePlugin<MotionConstraint>("cbracket", "{}", nullptr, arm.get(), ik.get());
  std::unique_ptr<CollisionWorld> exact =
      test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, arm.get());
  std::unique_ptr<CollisionWorld> padded =
      test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, arm.get());
  std::unique_ptr<Planner> planner;
};

TEST_P(PlannerTest, FreeSpace) {
  const JointVector start = JointVector::Zero(3);
  const Path path = solveAndCheck(problem(start, {ikNear(0.25, 0.25, 1.0)}));
  EXPECT_GE(path.size(), 2u);
}

TEST_P(PlannerTest, ReachAroundAPlacedPiece) {  // the seed's figure 4
  addPiece("placed", test::kSquareX[4], test::kSquareY[4]);
  const JointVector start = ikNear(test::kSpawnX, test::kSpawnY, 0.0);
  const JointVector goal = ikNear(test::kSquareX[8], test::kSquareY[8], -M_PI / 2, -1);
  ASSERT_FALSE(directMotionValid(start, goal)) << "the scene should need planning";
  solveAndCheck(problem(start, {goal}));
}

TEST_P(PlannerTest, NarrowPassageUnderAWall) {
  // A wall of pieces along +x from 26 cm outwards: to swing from one side to the other the arm
  // must fold its forearm and hand back past the elbow, which clears the wall by millimetres.
  for (int k = 0; k < 7; ++k) addPiece("wall" + std::to_string(k), 0.26 + 0.04 * k, 0.0);
  const JointVector start = (JointVector(3) << 1.2, 0.0, 0.0).finished();
  const JointVector goal = (JointVector(3) << -1.2, 0.0, 0.0).finished();
  ASSERT_FALSE(directMotionValid(start, goal));
  solveAndCheck(problem(start, {goal}));
}

TEST_P(PlannerTest, GoalSetAnyGoalWillDo) {
  addPiece("placed", test::kSquareX[4], test::kSquareY[4]);
  const JointVector start = JointVector::Zero(3);
  std::vector<JointVector> goals;
  for (int k = 0; k < 72; ++k) {
    IkSolutions solutions;
    ik->solve({test::kSquareX[0], test::kSquareY[0], -M_PI + k * 5 * M_PI / 180}, solutions);
    for (int s = 0; s < solutions.count; ++s)
      if (!exact->inCollision(solutions.q[s])) goals.push_back(solutions.q[s]);
  }
  goals.push_back(JointVector::Constant(3, 0.5));  // a goal in collision is skipped, not fatal
  addPiece("blocker", arm->toolFrame(goals.back()).translation().x(),
           arm->toolFrame(goals.back()).translation().y());
  ASSERT_GT(goals.size(), 4u);
  solveAndCheck(problem(start, goals));
}

TEST_P(PlannerTest, ConstrainedDeliveryObeysTheBracketRule) {
  // From the spawn point to the centre square, fingers first: the goal set holds every heading.
  const JointVector start = ikNear(test::kSpawnX, test::kSpawnY, -M_PI / 2);
  std::vector<JointVector> goals;
  for (int k = 0; k < 72; ++k) {
    IkSolutions solutions;
    ik->solve({test::kSquareX[4], test::kSquareY[4], -M_PI + k * 5 * M_PI / 180}, solutions);
    for (int s = 0; s < solutions.count; ++s) goals.push_back(solutions.q[s]);
  }
  solveAndCheck(problem(start, goals, true));
}

// A constraint that judges and steers but describes no moves of a hand (carrying() is null):
// a planner holds none of its own, so it plans in joint space along the steered motions, and
// the path keeps the rule all the same.
class JudgeOnly : public MotionConstraint {
 public:
  explicit JudgeOnly(const MotionConstraint& inner) : inner_(inner) {}
  bool admissible(const JointVector& a, const JointVector& b) const override {
    return inner_.admissible(a, b);
  }
  bool steer(const JointVector& a, const JointVector& b, Motion m, Path& out) const override {
    return inner_.steer(a, b, m, out);
  }
  bool steerToward(const JointVector& a, const JointVector& b, Motion m, Path& out) const override {
    return inner_.steerToward(a, b, m, out);
  }
  std::unique_ptr<MotionConstraint> clone() const override {
    return std::make_unique<JudgeOnly>(inner_);
  }

 private:
  const MotionConstraint& inner_;
};

TEST_P(PlannerTest, AConstraintWithoutAHandModelIsPlannedInJointSpace) {
  ASSERT_NE(constraint->carrying(), nullptr);
  const JudgeOnly judge(*constraint);
  ASSERT_EQ(judge.carrying(), nullptr);
  // 4 cm on from the spawn point, the fingers any way.
  const JointVector start = ikNear(test::kSpawnX, test::kSpawnY, -M_PI / 2);
  std::vector<JointVector> goals;
  for (int k = 0; k < 72; ++k) {
    IkSolutions solutions;
    ik->solve({test::kSpawnX, test::kSpawnY - 0.04, -M_PI + k * 5 * M_PI / 180}, solutions);
    for (int s = 0; s < solutions.count; ++s) goals.push_back(solutions.q[s]);
  }
  PlanningProblem p = problem(start, goals, true);
  p.constraint = &judge;
  solveAndCheck(p);
}

TEST_P(PlannerTest, ImpossibleProblemsReportTheirStatus) {
  addPiece("on_goal", 0.30, 0.0);
  const JointVector in_collision = JointVector::Zero(3);
  EXPECT_EQ(planner->plan(problem(in_collision, {ikNear(0.2, 0.2, 0)})).status,
            PlanStatus::start_invalid);
  EXPECT_EQ(planner->plan(problem(ikNear(0.2, 0.2, 0), {in_collision})).status,
            PlanStatus::goals_invalid);
  JointVector beyond = ikNear(0.2, 0.2, 0);
  beyond[0] = 3.0;  // outside the shoulder's limits
  EXPECT_EQ(planner->plan(problem(ikNear(0.2, 0.25, 0), {beyond})).status,
            PlanStatus::goals_invalid);
}

TEST_P(PlannerTest, UnreachableGoalRunsOutOfIterationsAndTime) {
  const JointVector goal = ikNear(0.30, -0.10, -0.3);
  cage(goal);
  PlanningProblem p = problem(JointVector::Zero(3), {goal});
  p.start << 1.5, 0, 0;
  p.parameters.max_iterations = 3000;
  const PlanningResult by_iterations = planner->plan(p);
  EXPECT_EQ(by_iterations.status, PlanStatus::iteration_limit) << by_iterations.message;
  if (GetParam().plugin == "rrt_connect") {
    // The free search says why: the caged goal's own tree never grew towards the start.
    EXPECT_THAT(by_iterations.message, ::testing::HasSubstr("never met"));
    EXPECT_THAT(by_iterations.message, ::testing::HasSubstr("goal 1 of 1"));
  }
  p.parameters.max_iterations = 1000000000;
  p.parameters.time_limit = 0.05;
  const PlanningResult by_time = planner->plan(p);
  EXPECT_EQ(by_time.status, PlanStatus::time_limit) << by_time.message;
  EXPECT_LT(by_time.statistics.planning_time, 1.0);
  std::atomic<bool> cancel{true};
  p.cancel = &cancel;
  EXPECT_EQ(planner->plan(p).status, PlanStatus::cancelled);
}

TEST_P(PlannerTest, SameSeedSamePath) {
  addPiece("placed", test::kSquareX[4], test::kSquareY[4]);
  PlanningProblem p = problem(ikNear(test::kSpawnX, test::kSpawnY, 0.0),
                              {ikNear(test::kSquareX[8], test::kSquareY[8], -M_PI / 2, -1)});
  // OMPL's path simplifier draws from a generator of its own that cannot be reseeded per
  // query; the search itself is seeded, so compare unsimplified paths there.
  if (GetParam().plugin == "ompl") p.parameters.smooth = false;
  const PlanningResult first = planner->plan(p);
  const PlanningResult second = planner->plan(p);
  ASSERT_TRUE(first.solved() && second.solved());
  ASSERT_EQ(first.path.size(), second.path.size());
  for (size_t k = 0; k < first.path.size(); ++k) EXPECT_EQ(first.path[k], second.path[k]);
}

INSTANTIATE_TEST_SUITE_P(
    Planners, PlannerTest,
    ::testing::Values(PlannerCase{"rrt_connect", "{}", "native"},
                      // The native planner's carrying search in joint space, as it was before
                      // the search over the plane pose.
                      PlannerCase{"rrt_connect", "{constrained_search: rrt}", "nativeJointRrt"},
                      PlannerCase{"ompl", "{planner: RRTConnect}", "OmplRRTConnect"},
                      // OMPL's carrying in joint space, as it was before its plane search.
                      PlannerCase{"ompl", "{planner: RRTConnect, carrying: joint_space}",
                                  "OmplJointSpace"}),
    [](const auto& info) { return info.param.label; });

// The carrying searches over the tool's plane pose: the native planner's (plugins/rrt_connect)
// and OMPL's (plugins/ompl/src/plane_carry.hpp).
class PlaneSearchTest : public PlannerTest {};

// A goal caged in by pieces: the states traced back from it are soon spent, and the native
// search says so with a status of its own instead of running out of time. OMPL's search only
// takes goals on the carried piece's IK branch, and this one is on the other.
TEST_P(PlaneSearchTest, ACagedGoalIsReportedUnreachable) {
  const JointVector goal = ikNear(0.30, -0.10, -0.3);
  cage(goal);
  const PlanningResult result =
      planner->plan(problem(ikNear(test::kSpawnX, test::kSpawnY, -M_PI / 2), {goal}, true));
  if (GetParam().plugin == "ompl") {
    EXPECT_EQ(result.status, PlanStatus::goals_invalid) << result.message;
    EXPECT_THAT(result.message, ::testing::HasSubstr("on the IK branch the piece is carried on"));
    return;
  }
  EXPECT_EQ(result.status, PlanStatus::iteration_limit) << result.message;
  EXPECT_THAT(result.message, ::testing::HasSubstr("from which a goal can still be pushed into"));
  EXPECT_THAT(result.message, ::testing::HasSubstr("never meet"));
}

// Goals every 5 deg around a square that the bracket reaches only from behind another piece:
// the path found ends in one of them, obeys the push rule and is collision-free (solveAndCheck
// re-checks it), for pushes into the square from either side.
TEST_P(PlaneSearchTest, DeliversPastAPlacedPiece) {
  addPiece("placed", test::kSquareX[7], test::kSquareY[7]);
  for (const int square : {4, 8, 5}) {
    SCOPED_TRACE(square);
    std::vector<JointVector> goals;
    for (int k = 0; k < 72; ++k) {
      IkSolutions solutions;
      ik->solve({test::kSquareX[square], test::kSquareY[square], -M_PI + k * 5 * M_PI / 180},
                solutions);
      for (int s = 0; s < solutions.count; ++s) goals.push_back(solutions.q[s]);
    }
    solveAndCheck(problem(ikNear(test::kSpawnX, test::kSpawnY, -M_PI / 2), goals, true));
  }
}

// No direct connection first: every path comes from the search.
INSTANTIATE_TEST_SUITE_P(Planners, PlaneSearchTest,
                         ::testing::Values(PlannerCase{"rrt_connect", "{direct_attempts: 0}",
                                                       "native"},
                                           PlannerCase{"ompl", "{}", "ompl"}),
                         [](const auto& info) { return info.param.label; });

TEST(RrtConnectPlugin, BadCarryingSearchParametersNameTheKey) {
  const auto arm = test::loadArm();
  for (const auto& [yaml, why] : std::vector<std::pair<std::string, std::string>>{
           {"constrained_search: sideways\n", "'constrained_search' must be 'lattice' or 'rrt'"},
           {"lattice_cell: 0\n", "'lattice_cell' must be positive"},
           {"lattice_weight: 0.5\n", "'lattice_weight' must be at least 1"},
           // The moves are the constraint's: a planner has no key for them.
           {"lattice_push_offsets: [0, 0.2]\n", "unknown parameter 'lattice_push_offsets'"},
           {"lattice_turn_radius: 0.01\n", "unknown parameter 'lattice_turn_radius'"}}) {
    try {
      test::makePlugin<Planner>("rrt_connect", yaml, nullptr, arm.get());
      ADD_FAILURE() << yaml;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(why));
      EXPECT_THAT(e.what(), ::testing::HasSubstr("test.yaml:1:"));
    }
  }
}

}  // namespace
}  // namespace manip

namespace manip {
namespace {

// OMPL's other planners through the same plugin, on the reach-around scene and with Bullet.
class OmplPlannersTest : public PlannerTest {};

TEST_P(OmplPlannersTest, SolvesReachAroundWithBothCollisionPlugins) {
  for (const std::string collision : {"sat2d_collision", "bullet_collision"}) {
    exact = test::makePlugin<CollisionWorld>(collision, "{}", nullptr, arm.get());
    padded = test::makePlugin<CollisionWorld>(collision, "{}", nullptr, arm.get());
    addPiece("placed", test::kSquareX[4], test::kSquareY[4]);
    PlanningProblem p = problem(ikNear(test::kSpawnX, test::kSpawnY, 0.0),
                                {ikNear(test::kSquareX[8], test::kSquareY[8], -M_PI / 2, -1)});
    // The asymptotically optimal planner uses all the time it is given; the others stop at
    // their first solution. OMPL has no iterations, so the plugin counts termination checks.
    p.parameters.time_limit = GetParam().label == "RRTstar" ? 2.0 : 10.0;
    p.parameters.max_iterations = 100000000;
    SCOPED_TRACE(collision);
    solveAndCheck(p);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Planners, OmplPlannersTest,
    ::testing::Values(PlannerCase{"ompl", "{planner: RRT}", "RRT"},
                      PlannerCase{"ompl", "{planner: RRTstar}", "RRTstar"},
                      PlannerCase{"ompl", "{planner: BiTRRT}", "BiTRRT"},
                      PlannerCase{"ompl", "{planner: PRM}", "PRM"},
                      PlannerCase{"ompl", "{planner: KPIECE1}", "KPIECE1"},
                      PlannerCase{"ompl", "{planner: LBKPIECE1}", "LBKPIECE1"},
                      PlannerCase{"ompl", "{planner: EST}", "EST"},
                      PlannerCase{"ompl", "{planner: RRTConnect, parameters: {range: 0.05}}",
                                  "RRTConnectRange"},
                      PlannerCase{"rrt_connect", "{}", "NativeWithBullet"}),
    [](const auto& info) { return info.param.label; });

TEST(OmplPlugin, BadParametersNameTheLine) {
  const auto arm = test::loadArm();
  try {
    test::makePlugin<Planner>("ompl", "planner: RRTConect\n", nullptr, arm.get());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr(
                    "test.yaml:1:1: ompl: unknown OMPL planner 'RRTConect' (known: BKPIECE1"));
  }
  try {
    test::makePlugin<Planner>("ompl", "planner: RRTConnect\nparameters:\n  rnage: 0.1\n", nullptr,
                              arm.get());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("test.yaml:3:3: OMPL RRTConnect has no parameter 'rnage'"));
  }
  try {
    test::makePlugin<Planner>("ompl", "carrying: wheels\n", nullptr, arm.get());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("test.yaml:1:1: ompl: 'carrying' must be plane "
                                               "or joint_space, not 'wheels'"));
  }
  try {
    test::makePlugin<Planner>("ompl", "carrying_goal_bias: 2\n", nullptr, arm.get());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("test.yaml:1:1: ompl: 'carrying_goal_bias' must "
                                               "be between 0 and 1"));
  }
}

}  // namespace
}  // namespace manip
