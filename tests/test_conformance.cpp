// The role conformance kit (framework/include/manip/testing/) run against the first-party
// plugins, and shown to reject deliberately wrong implementations: each toy below breaks one
// promise, and the check for that promise must fail on it (while the suites stay green).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "manip/testing/collision_world_suite.hpp"
#include "manip/testing/ik_solver_suite.hpp"
#include "manip/testing/motion_constraint_suite.hpp"
#include "manip/testing/planner_suite.hpp"
#include "test_support.hpp"

namespace {

using manip::Plugin;
using manip::Robot;
using manip::testing::Setup;
using manip::testing::SetupName;
using ::testing::HasSubstr;

std::string config(const std::string& relative) {
  return (manip::test::sourceDir() / relative).string();
}
const std::string kSim = config("config/handeye_sim.yaml");                 // sat2d, rrt_connect
const std::string kBulletOmpl = config("config/handeye_bullet_ompl.yaml");  // bullet, ompl
const std::string kBulletRrt = config("tests/config/handeye_bullet_rrt.yaml");  // bullet, rrt
const std::string kLongArm = config("tests/config/long_arm.yaml");              // another 3R arm
const std::string kFclRrt = config("tests/config/handeye_fcl_rrt.yaml");        // fcl, rrt

// A collision world wrapping a real one, with one promise broken on request.
class ToyWorld : public manip::CollisionWorld {
 public:
  enum class Flaw {
    none,
    shared_clone,        // clones share their objects
    no_explain,          // explain never finds a contact
    accepts_anything,    // invalid objects are silently dropped
    attach_ignored,      // attached objects are ignored instead
    attach_as_obstacle,  // attached objects stay put as obstacles
    ignore_as_obstacle,  // ignored objects stay obstacles
    no_padding,          // padding is dropped
    quiet_unknown,       // unknown names are silently passed over
    touches_itself,      // always a (made-up) self-collision
    half_segments,       // checkSegment checks the first half of a motion only
  };
  ToyWorld(std::shared_ptr<manip::CollisionWorld> inner, Flaw flaw)
      : inner_(std::move(inner)), flaw_(flaw) {}

  void addObject(const manip::ObjectSpec& object) override {
    if (flaw_ == Flaw::no_padding) {
      manip::ObjectSpec unpadded = object;
      unpadded.padding = 0.0;
      return inner_->addObject(unpadded);
    }
    if (flaw_ == Flaw::accepts_anything) {
      try {
        inner_->addObject(object);
      } catch (const manip::Error&) {  // silently dropped
      }
      return;
    }
    inner_->addObject(object);
  }
  void moveObject(const std::string& name, const manip::PlanarPose& pose) override {
    quietly([&] { inner_->moveObject(name, pose); });
  }
  void removeObject(const std::string& name) override {
    quietly([&] { inner_->removeObject(name); });
  }
  void setObjectMode(const std::string& name, manip::ObjectMode mode,
                     const manip::JointVector& q) override {
    if (flaw_ == Flaw::attach_ignored && mode == manip::ObjectMode::attached)
      mode = manip::ObjectMode::ignored;
    if ((flaw_ == Flaw::attach_as_obstacle && mode == manip::ObjectMode::attached) ||
        (flaw_ == Flaw::ignore_as_obstacle && mode == manip::ObjectMode::ignored))
      mode = manip::ObjectMode::obstacle;
    quietly([&] { inner_->setObjectMode(name, mode, q); });
  }
  manip::PlanarPose objectPose(const std::string& name,
                               const manip::JointVector& q) const override {
    manip::PlanarPose pose;
    quietly([&] { pose = inner_->objectPose(name, q); });
    return pose;
  }
  bool inCollision(const manip::JointVector& q) const override {
    return flaw_ == Flaw::touches_itself || inner_->inCollision(q);
  }
  std::optional<manip::Contact> explain(const manip::JointVector& q) const override {
    if (flaw_ == Flaw::no_explain) return std::nullopt;
    if (flaw_ == Flaw::touches_itself) return manip::Contact{"base", "hand"};
    return inner_->explain(q);
  }
  SegmentCheck checkSegment(const manip::JointVector& from, const manip::JointVector& to,
                            int steps) const override {
    if (flaw_ != Flaw::half_segments || steps < 2) return inner_->checkSegment(from, to, steps);
    const int half = steps / 2;
    SegmentCheck check = inner_->checkSegment(from, from + (to - from) * half / steps, half);
    if (!check.collides) check.checked = steps;  // and claims to have checked them all
    return check;
  }
  std::unique_ptr<manip::CollisionWorld> clone() const override {
    if (flaw_ == Flaw::shared_clone) return std::make_unique<ToyWorld>(inner_, flaw_);
    return std::make_unique<ToyWorld>(std::shared_ptr(inner_->clone()), flaw_);
  }

 private:
  template <typename Action>
  void quietly(Action&& action) const {
    try {
      action();
    } catch (const manip::Error&) {
      if (flaw_ != Flaw::quiet_unknown) throw;
    }
  }

  std::shared_ptr<manip::CollisionWorld> inner_;
  Flaw flaw_;
};

// An IK solver wrapping a real one, with one promise broken on request.
class ToyIk : public manip::IkSolver {
 public:
  enum class Flaw { none, wrist_off, ignores_limits, always_answers };
  ToyIk(const manip::IkSolver& inner, const manip::ArmModel& arm, Flaw flaw)
      : inner_(inner), arm_(arm), flaw_(flaw) {}

  void solve(const manip::PlanarPose& tool, manip::IkSolutions& out) const override {
    inner_.solve(tool, out);
    if (flaw_ == Flaw::wrist_off)  // the last joint 1 mrad off: 0.08 mm at the tool
      for (int s = 0; s < out.count; ++s) out.q[s][2] += 1e-3;
    if (flaw_ == Flaw::ignores_limits && out.count > 0 && out.count < out.kCapacity) {
      out.q[out.count] = out.q[0];  // the same pose, one turn further on joint 0
      out.q[out.count][0] += 2 * M_PI;
      out.branch[out.count] = out.branch[0];
      ++out.count;
    }
    if (flaw_ == Flaw::always_answers && out.count == 0) {  // "the closest it gets"
      out.q[0] = manip::testing::homeConfiguration(arm_);
      out.count = 1;
      out.failure = manip::IkFailure::none;
    }
  }

 private:
  const manip::IkSolver& inner_;
  const manip::ArmModel& arm_;
  Flaw flaw_;
};

// The first hello_planner: the straight line to the first goal, unchecked, always "solved".
class StraightLinePlanner : public manip::Planner {
 public:
  manip::PlanningResult plan(const manip::PlanningProblem& problem) override {
    manip::PlanningResult result;
    result.status = manip::PlanStatus::solved;
    result.path = {problem.start, problem.goals.front()};
    return result;
  }
};

// A planner that never finds anything.
class GivesUpPlanner : public manip::Planner {
 public:
  manip::PlanningResult plan(const manip::PlanningProblem&) override {
    manip::PlanningResult result;
    result.status = manip::PlanStatus::time_limit;
    result.message = "no path";
    return result;
  }
};

// A constraint wrapping a real one, with one promise broken on request.
class ToyConstraint : public manip::MotionConstraint {
 public:
  enum class Flaw { none, jumps, allows_pulling, clone_allows_pulling, needs_2_cm };
  ToyConstraint(const manip::MotionConstraint& inner, const manip::ArmModel& arm, Flaw flaw)
      : inner_(inner), arm_(arm), flaw_(flaw) {}

  bool admissible(const manip::JointVector& from, const manip::JointVector& to) const override {
    if (flaw_ == Flaw::allows_pulling) return true;
    if (flaw_ == Flaw::needs_2_cm &&  // "too short to judge": a dead band
        (arm_.toolFrame(to).translation() - arm_.toolFrame(from).translation()).norm() < 0.02)
      return false;
    return inner_.admissible(from, to);
  }
  bool steer(const manip::JointVector& from, const manip::JointVector& to, manip::Motion motion,
             manip::Path& waypoints) const override {
    if (flaw_ == Flaw::jumps) {  // straight there, whatever the constraint says
      waypoints.push_back(to);
      return true;
    }
    return inner_.steer(from, to, motion, waypoints);
  }
  bool steerToward(const manip::JointVector& from, const manip::JointVector& target,
                   manip::Motion motion, manip::Path& waypoints) const override {
    if (flaw_ == Flaw::jumps) return steer(from, target, motion, waypoints);
    return inner_.steerToward(from, target, motion, waypoints);
  }
  std::unique_ptr<manip::MotionConstraint> clone() const override {
    return std::make_unique<ToyConstraint>(
        inner_, arm_, flaw_ == Flaw::clone_allows_pulling ? Flaw::allows_pulling : flaw_);
  }

 private:
  const manip::MotionConstraint& inner_;
  const manip::ArmModel& arm_;
  Flaw flaw_;
};

std::function<std::unique_ptr<Plugin>(Robot&)> toyWorld(ToyWorld::Flaw flaw) {
  return [flaw](Robot& robot) {
    return std::make_unique<ToyWorld>(std::shared_ptr(robot.world().clone()), flaw);
  };
}

}  // namespace

// The first-party plugins, through their configs; and factories, through Setup::make. The
// prefix is in lower case so that `ctest -R conformance` selects these tests.
using manip::testing::CollisionWorldConformance;
INSTANTIATE_TEST_SUITE_P(
    conformance, CollisionWorldConformance,
    ::testing::Values(Setup{"sat2d", kSim}, Setup{"bullet", kBulletOmpl},
                      Setup{"sat2d_long_arm", kLongArm},
                      Setup{"bullet_long_arm", kLongArm,
                            [](Robot& robot) {
                              return manip::test::makePlugin<manip::CollisionWorld>(
                                  "bullet_collision", "{}", nullptr, &robot.arm());
                            }},
                      Setup{"fcl", kFclRrt},
                      Setup{"fcl_long_arm", kLongArm,
                            [](Robot& robot) {
                              return manip::test::makePlugin<manip::CollisionWorld>(
                                  "fcl_collision", "{}", nullptr, &robot.arm());
                            }},
                      Setup{"honest_toy_world", kBulletOmpl, toyWorld(ToyWorld::Flaw::none)}),
    SetupName());

using manip::testing::IkSolverConformance;
INSTANTIATE_TEST_SUITE_P(conformance, IkSolverConformance,
                         ::testing::Values(Setup{"planar3", kSim},
                                           Setup{"planar3_long_arm", kLongArm},
                                           Setup{"honest_toy_ik", kSim,
                                                 [](Robot& robot) {
                                                   return std::make_unique<ToyIk>(
                                                       robot.ik(), robot.arm(), ToyIk::Flaw::none);
                                                 }}),
                         SetupName());

using manip::testing::PlannerConformance;
INSTANTIATE_TEST_SUITE_P(conformance, PlannerConformance,
                         ::testing::Values(Setup{"rrt_connect_sat2d", kSim},
                                           Setup{"rrt_connect_bullet", kBulletRrt},
                                           Setup{"rrt_connect_fcl", kFclRrt},
                                           // OMPL's simplifier seeds itself once per process.
                                           Setup{"ompl_bullet", kBulletOmpl, nullptr, false},
                                           Setup{"rrt_connect_no_restarts", kSim,
                                                 [](Robot& robot) {
                                                   return manip::test::makePlugin<manip::Planner>(
                                                       "rrt_connect", "{restart_after: 1000000}",
                                                       nullptr, &robot.arm(), &robot.ik());
                                                 }}),
                         SetupName());

using manip::testing::MotionConstraintConformance;
INSTANTIATE_TEST_SUITE_P(
    conformance, MotionConstraintConformance,
    ::testing::Values(Setup{"cbracket", kSim}, Setup{"cbracket_defaults", kBulletOmpl},
                      Setup{"cbracket_long_arm", kLongArm},
                      Setup{"cbracket_wide_turns", kSim,
                            [](Robot& robot) {
                              return manip::test::makePlugin<manip::MotionConstraint>(
                                  "cbracket", "{turn_radius: 0.012}", nullptr, &robot.arm(),
                                  &robot.ik());
                            }}),
    SetupName());

namespace manip::testing {
namespace {

// Each toy breaks one promise; the check for it fails, with the reason in its message.
// Named in lower case, like the instantiations, so that `ctest -R conformance` selects them.
class conformance_kit : public ::testing::Test {
 protected:
  std::unique_ptr<Robot> robot = Robot::load(kSim);
  const ArmModel& arm = robot->arm();
  std::shared_ptr<CollisionWorld> fresh() { return robot->world().clone(); }
};

TEST_F(conformance_kit, RejectsAWorldWhoseClonesShareState) {
  ToyWorld world(fresh(), ToyWorld::Flaw::shared_clone);
  EXPECT_TRUE(checkObjectOnLinks(world, arm));  // fine as a world on its own
  ToyWorld other(fresh(), ToyWorld::Flaw::shared_clone);
  const ::testing::AssertionResult result = checkCloneIndependent(other, arm);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("the original, after its clone removed the object"));
}

TEST_F(conformance_kit, RejectsAWorldThatNeverExplains) {
  ToyWorld world(fresh(), ToyWorld::Flaw::no_explain);
  const ::testing::AssertionResult result = checkObjectOnLinks(world, arm);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("explain finds no contact"));
  ToyWorld other(fresh(), ToyWorld::Flaw::no_explain);
  EXPECT_FALSE(checkExplainAgrees(other, arm));
}

TEST_F(conformance_kit, RejectsAWorldThatSwallowsInvalidObjects) {
  ToyWorld world(fresh(), ToyWorld::Flaw::accepts_anything);
  const ::testing::AssertionResult result = checkRejectsInvalidObjects(world, arm);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("did not throw manip::Error"));
}

TEST_F(conformance_kit, RejectsAWorldThatDoesNotCarryAttachedObjects) {
  ToyWorld world(fresh(), ToyWorld::Flaw::attach_ignored);
  EXPECT_FALSE(checkAttachedFollowsTool(world, arm));
  ToyWorld other(fresh(), ToyWorld::Flaw::attach_ignored);
  EXPECT_FALSE(checkAttachedHitsObjects(other, arm));
}

TEST_F(conformance_kit, RejectsAWorldThatAlwaysTouchesItself) {
  const ToyWorld world(fresh(), ToyWorld::Flaw::touches_itself);
  EXPECT_FALSE(checkFreeWhenEmpty(world, arm));
}

TEST_F(conformance_kit, RejectsAWorldWhoseIgnoredObjectsStillCollide) {
  ToyWorld world(fresh(), ToyWorld::Flaw::ignore_as_obstacle);
  const ::testing::AssertionResult result = checkIgnoredMode(world, arm);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("an ignored object"));
}

TEST_F(conformance_kit, RejectsAWorldWhoseAttachedObjectsHitTheirHolder) {
  ToyWorld world(fresh(), ToyWorld::Flaw::attach_as_obstacle);
  const ::testing::AssertionResult result = checkAttachedMayTouchHoldingLink(world, arm);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("attached inside the tool link holding it"));
}

TEST_F(conformance_kit, RejectsAWorldWhoseSegmentChecksStopHalfway) {
  ToyWorld world(fresh(), ToyWorld::Flaw::half_segments);
  const ::testing::AssertionResult result = checkSegmentAgrees(world, arm);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("says free after"));
}

TEST_F(conformance_kit, RejectsAWorldThatPassesOverUnknownNames) {
  ToyWorld world(fresh(), ToyWorld::Flaw::quiet_unknown);
  const ::testing::AssertionResult result = checkRejectsUnknownNames(world, arm);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("moveObject('unknown') did not throw"));
}

TEST_F(conformance_kit, RejectsAWorldThatIgnoresPadding) {
  ToyWorld world(fresh(), ToyWorld::Flaw::no_padding);
  const ::testing::AssertionResult result = checkPaddingInflates(world, arm);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("padded by 6 mm: expected a collision"));
}

TEST_F(conformance_kit, RejectsAnIkSolverOffByOneMilliradian) {
  const ::testing::AssertionResult result =
      checkIkRoundTrip(ToyIk(robot->ik(), arm, ToyIk::Flaw::wrist_off), arm, 20);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("rad off"));
}

TEST_F(conformance_kit, RejectsAnIkSolverIgnoringJointLimits) {
  const ::testing::AssertionResult result =
      checkIkRoundTrip(ToyIk(robot->ik(), arm, ToyIk::Flaw::ignores_limits), arm, 20);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("outside the joint limits"));
}

TEST_F(conformance_kit, RejectsAnIkSolverThatAlwaysAnswers) {
  const ToyIk ik(robot->ik(), arm, ToyIk::Flaw::always_answers);
  EXPECT_TRUE(checkIkRoundTrip(ik, arm, 20));
  EXPECT_FALSE(checkIkUnreachable(ik, arm));
  EXPECT_FALSE(checkIkNonFinite(ik, arm));
}

TEST_F(conformance_kit, RejectsAPlannerThatReturnsTheStraightLineUnchecked) {
  StraightLinePlanner planner;
  EXPECT_TRUE(checkSolvesFreeProblems(planner, arm, *fresh()));  // right where it is free
  const ::testing::AssertionResult start = checkStartInvalid(planner, arm, *fresh());
  EXPECT_FALSE(start);
  EXPECT_THAT(start.message(), HasSubstr("outside the joint limits"));
  EXPECT_FALSE(checkGoalsInvalid(planner, arm, *fresh()));
  EXPECT_FALSE(checkSkipsInvalidGoal(planner, arm, *fresh()));
  EXPECT_FALSE(checkBlockedGoal(planner, arm, *fresh()));
  const ::testing::AssertionResult detour = checkDetour(planner, arm, *fresh());
  EXPECT_FALSE(detour);
  EXPECT_THAT(detour.message(), HasSubstr("collides"));
  EXPECT_FALSE(checkCancelled(planner, arm, *fresh()));
}

TEST_F(conformance_kit, RejectsAPlannerThatGivesUp) {
  GivesUpPlanner planner;
  EXPECT_TRUE(checkBlockedGoal(planner, arm, *fresh()));  // right where there is no path
  const ::testing::AssertionResult result = checkSolvesFreeProblems(planner, arm, *fresh());
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("was not solved: time_limit (no path)"));
}

TEST_F(conformance_kit, RejectsAConstraintThatSteersStraightThere) {
  const ToyConstraint constraint(*robot->constraint(), arm, ToyConstraint::Flaw::jumps);
  const ::testing::AssertionResult result = checkSteering(constraint, arm, robot->ik(), true);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("is not admissible run"));
  EXPECT_FALSE(checkSteering(constraint, arm, robot->ik(), false));
}

TEST_F(conformance_kit, RejectsAConstraintThatAllowsPulling) {
  const ToyConstraint constraint(*robot->constraint(), arm, ToyConstraint::Flaw::allows_pulling);
  const ::testing::AssertionResult result = checkPullingInadmissible(constraint, arm, robot->ik());
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("is admissible"));
}

TEST_F(conformance_kit, RejectsAConstraintWhoseCloneDiffers) {
  const ToyConstraint constraint(*robot->constraint(), arm,
                                 ToyConstraint::Flaw::clone_allows_pulling);
  EXPECT_TRUE(checkPullingInadmissible(constraint, arm, robot->ik()));
  const ::testing::AssertionResult result = checkCloneAgrees(constraint, arm, robot->ik());
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("the clone's admissible differs"));
}

TEST_F(conformance_kit, RejectsAConstraintWithADeadBand) {
  const ToyConstraint constraint(*robot->constraint(), arm, ToyConstraint::Flaw::needs_2_cm);
  const ::testing::AssertionResult result = checkPartsAdmissible(constraint, arm, robot->ik());
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("not both its parts"));
  EXPECT_FALSE(checkZeroMotion(constraint, arm));
}

TEST_F(conformance_kit, RejectsAPlannerWhoseSmoothingIsNotSeeded) {
  // rrt_connect whose every other answer differs (a waypoint repeated), as an unseeded
  // smoothing pass would make it.
  class Unseeded : public Planner {
   public:
    explicit Unseeded(Planner& inner) : inner_(inner) {}
    PlanningResult plan(const PlanningProblem& problem) override {
      PlanningResult result = inner_.plan(problem);
      if (result.solved() && result.path.size() >= 2 && calls_++ % 2)  // a different path
        result.path.insert(result.path.end() - 1, result.path.end()[-1]);
      return result;
    }

   private:
    Planner& inner_;
    int calls_ = 0;
  } planner(robot->planner());
  const ::testing::AssertionResult result = checkSameSeedSamePath(planner, arm, *fresh());
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("the same problem with the same seed"));
}

// docs/writing-a-plugin.md shows the out-of-tree example's files as they are.
TEST(conformance_kit_docs, ShowTheOutOfTreeExampleAsItIs) {
  const std::string docs = test::readFile(test::sourceDir() / "docs/writing-a-plugin.md");
  const auto folder = test::sourceDir() / "tests/out_of_tree/plugin";
  for (const char* file : {"hello_planner.cpp", "hello_planner_conformance.cpp"})
    EXPECT_NE(docs.find("```cpp\n" + test::readFile(folder / file) + "```"), std::string::npos)
        << file << " is not shown in docs/writing-a-plugin.md as it is";
  const std::string cmake = test::readFile(folder / "CMakeLists.txt");
  const std::string test_lines = cmake.substr(cmake.find("find_package(GTest REQUIRED)"));
  EXPECT_NE(docs.find("```cmake\n" + cmake.substr(0, cmake.find("\n\n") + 1) + "```"),
            std::string::npos);
  EXPECT_NE(docs.find("```cmake\n" + test_lines + "```"), std::string::npos);
}

}  // namespace
}  // namespace manip::testing
