// The common part of the role conformance kit (manip/testing/*_suite.hpp): how a suite gets the
// plugin under test, and the small helpers the suites share.
//
// Each suite is a value-parameterized GoogleTest fixture whose parameter is a Setup: a robot
// config naming the plugin in its role, loaded with manip::Robot::load, and optionally a
// factory that builds the implementation under test from the loaded robot instead (for a class
// that is not a plugin library yet, or the same plugin with other parameters).
//
// GoogleTest's INSTANTIATE_TEST_SUITE_P needs the fixture's unqualified name, so bring it into
// scope first:
//
//   #include <manip/testing/planner_suite.hpp>
//   using manip::testing::PlannerConformance;
//   INSTANTIATE_TEST_SUITE_P(Mine, PlannerConformance,
//                            ::testing::Values(manip::testing::Setup{"mine", "my_robot.yaml"}),
//                            manip::testing::SetupName());
//
// Include each suite header in one source file of a test program only: it defines the tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "manip/arm_model.hpp"
#include "manip/robot.hpp"
#include "manip/types.hpp"

// Returns from a check with the failure of `result`, if it failed.
#define MANIP_CONFORMANCE_REQUIRE(result)                \
  do {                                                   \
    if (::testing::AssertionResult r_ = (result); !r_) { \
      return r_;                                         \
    }                                                    \
  } while (false)

// EXPECT_TRUE on a check, its message (counts, what happened) kept as the test's "detail"
// property (in --gtest_output=xml) when it passes.
#define MANIP_EXPECT_CONFORMS(check)                                                            \
  do {                                                                                          \
    const ::testing::AssertionResult r_ = (check);                                              \
    if (r_ && r_.message()[0] != '\0') ::testing::Test::RecordProperty("detail", r_.message()); \
    EXPECT_TRUE(r_);                                                                            \
  } while (false)

namespace manip::testing {

struct Setup {
  std::string name;    // for test names: letters, digits and '_' (anything else becomes '_')
  std::string config;  // a robot config file, as manip::Robot::load takes it
  // Optional: builds the implementation under test from the loaded robot; without it the
  // suite tests the plugin the config names in the suite's role.
  std::function<std::unique_ptr<Plugin>(Robot&)> make = nullptr;
  // Planners only: false when smoothing draws from a generator the seed does not reach (OMPL's
  // path simplifier); the same-seed check then runs with smoothing off.
  bool repeatable_smoothing = true;
};

inline void PrintTo(const Setup& setup, std::ostream* out) {
  *out << setup.name << " (" << setup.config << (setup.make ? ", own factory)" : ")");
}

// Test names from Setup::name: pass as the last argument of INSTANTIATE_TEST_SUITE_P.
struct SetupName {
  std::string operator()(const ::testing::TestParamInfo<Setup>& info) const {
    std::string name =
        info.param.name.empty() ? "setup" + std::to_string(info.index) : info.param.name;
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
  }
};

// The implementation under test, into `found`: made by `setup.make` from the loaded robot (and
// kept in `owned`) or, without a factory, `configured` (the robot's own plugin in the role).
template <typename Role>
::testing::AssertionResult findPluginUnderTest(const Setup& setup, Robot& robot,
                                               std::unique_ptr<Plugin>& owned, Role* configured,
                                               Role*& found) {
  const char* role = std::remove_cv_t<Role>::kRole;
  if (setup.make) {
    owned = setup.make(robot);
    found = dynamic_cast<Role*>(owned.get());
    if (!found)
      return ::testing::AssertionFailure()
             << "Setup '" << setup.name << "': make() built no " << role;
  } else {
    found = configured;
    if (!found)
      return ::testing::AssertionFailure()
             << "Setup '" << setup.name << "': " << setup.config << " names no " << role;
  }
  return ::testing::AssertionSuccess();
}

// Runs one check, turning an exception the implementation throws into a failure.
template <typename Check>
::testing::AssertionResult guarded(Check&& check) {
  try {
    return check();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "unexpected exception: " << e.what();
  }
}

inline std::string describe(const JointVector& q) {
  std::ostringstream out;
  out.precision(6);
  out << "(";
  for (int j = 0; j < q.size(); ++j) out << (j ? ", " : "") << q[j];
  out << ")";
  return out.str();
}

inline std::string describe(const PlanarPose& pose) {
  std::ostringstream out;
  out.precision(6);
  out << "(x " << pose.x << ", y " << pose.y << ", heading " << pose.heading << ")";
  return out.str();
}

inline double maxNorm(const JointVector& a, const JointVector& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

inline double angleBetween(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * M_PI));
}

// The middle of every joint's range: the suites' "home", where the arm is assumed free.
inline JointVector homeConfiguration(const ArmModel& arm) {
  JointVector q(arm.dof());
  for (int j = 0; j < arm.dof(); ++j) q[j] = (arm.joints()[j].lower + arm.joints()[j].upper) / 2;
  return q;
}

inline JointVector randomConfiguration(const ArmModel& arm, std::mt19937& rng) {
  JointVector q(arm.dof());
  for (int j = 0; j < arm.dof(); ++j)
    q[j] =
        std::uniform_real_distribution<double>(arm.joints()[j].lower, arm.joints()[j].upper)(rng);
  return q;
}

inline bool withinLimits(const ArmModel& arm, const JointVector& q) {
  if (q.size() != arm.dof()) return false;
  for (int j = 0; j < arm.dof(); ++j)
    if (!(q[j] >= arm.joints()[j].lower && q[j] <= arm.joints()[j].upper)) return false;
  return true;
}

// The tool frame projected onto the table plane.
inline PlanarPose planarToolPose(const ArmModel& arm, const JointVector& q) {
  const Eigen::Isometry3d tool = arm.toolFrame(q);
  return {tool.translation().x(), tool.translation().y(),
          std::atan2(tool.linear()(1, 0), tool.linear()(0, 0))};
}

// The pose `ahead` and `left` of the tool at q, turned by `turn`, in the base frame.
inline PlanarPose inToolFrame(const ArmModel& arm, const JointVector& q, double ahead, double left,
                              double turn) {
  const PlanarPose tool = planarToolPose(arm, q);
  const double c = std::cos(tool.heading), s = std::sin(tool.heading);
  return {tool.x + c * ahead - s * left, tool.y + s * ahead + c * left, tool.heading + turn};
}

// Where joint 0 turns, in the table plane.
inline Eigen::Vector2d firstJointAxis(const ArmModel& arm) {
  std::vector<Eigen::Isometry3d> frames;
  arm.linkFrames(homeConfiguration(arm), frames);
  return frames.size() > 1 ? Eigen::Vector2d(frames[1].translation().head<2>())
                           : Eigen::Vector2d::Zero();
}

// An upper bound of the tool's distance from the first joint axis: the lengths along the chain.
inline double reachOf(const ArmModel& arm) {
  std::vector<Eigen::Isometry3d> frames;
  const JointVector home = homeConfiguration(arm);
  arm.linkFrames(home, frames);
  double reach = 0.0;
  for (size_t i = 2; i < frames.size(); ++i)
    reach += (frames[i].translation() - frames[i - 1].translation()).head<2>().norm();
  reach += (arm.toolFrame(home).translation() - frames.back().translation()).head<2>().norm();
  return reach;
}

// The centre of a link's first collision body at q, in the base frame.
inline Eigen::Vector3d bodyCentre(const ArmModel& arm, int link, const JointVector& q) {
  std::vector<Eigen::Isometry3d> frames;
  arm.linkFrames(q, frames);
  return frames[link] * arm.links()[link].bodies.front().origin.translation();
}

// An upright cylinder resting on the table, tall enough to meet a body centred at height `z`.
inline ObjectSpec cylinderAt(const std::string& name, double x, double y, double radius,
                             double z = 0.0) {
  return {name, Shape::cylinder(radius, std::max(0.1, z + 0.1)), {x, y, 0.0}, 0.0};
}

// The links that have collision bodies, base first.
inline std::vector<int> linksWithBodies(const ArmModel& arm) {
  std::vector<int> links;
  for (size_t i = 0; i < arm.links().size(); ++i)
    if (!arm.links()[i].bodies.empty()) links.push_back(static_cast<int>(i));
  return links;
}

// A place on the table well out of the arm's reach.
inline PlanarPose farAway(const ArmModel& arm) {
  const Eigen::Vector2d axis = firstJointAxis(arm);
  return {axis.x() - 2.0 * reachOf(arm) - 1.0, axis.y(), 0.0};
}

// An upright cylinder on the centre of `link`'s first body at q, tall enough for every link.
inline ObjectSpec objectOnLink(const ArmModel& arm, const std::string& name, int link,
                               const JointVector& q, double radius = 0.01) {
  double top = 0.0;
  for (int other : linksWithBodies(arm)) top = std::max(top, bodyCentre(arm, other, q).z());
  const Eigen::Vector3d centre = bodyCentre(arm, link, q);
  return cylinderAt(name, centre.x(), centre.y(), radius, top);
}

inline bool samePose(const PlanarPose& a, const PlanarPose& b, double tolerance = 1e-9) {
  return std::hypot(a.x - b.x, a.y - b.y) <= tolerance &&
         angleBetween(a.heading, b.heading) <= tolerance;
}

inline bool names(const Contact& contact, const std::string& body) {
  return contact.first == body || contact.second == body;
}

// Success when `action` throws manip::Error.
template <typename Action>
::testing::AssertionResult throwsError(const std::string& what, Action&& action) {
  try {
    action();
  } catch (const Error&) {
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure()
           << what << " threw an exception that is not a manip::Error: " << e.what();
  }
  return ::testing::AssertionFailure() << what << " did not throw manip::Error";
}

// Fails unless the world is in collision at q exactly as `expected`, explain agreeing.
inline ::testing::AssertionResult collidesAs(const CollisionWorld& world, const JointVector& q,
                                             bool expected, const std::string& situation) {
  const bool hit = world.inCollision(q);
  const std::optional<Contact> contact = world.explain(q);
  if (hit != contact.has_value())
    return ::testing::AssertionFailure()
           << situation << ": inCollision says " << (hit ? "true" : "false") << " but explain "
           << (contact ? "reports " + contact->describe() : std::string("finds no contact"))
           << " at " << describe(q);
  if (hit != expected)
    return ::testing::AssertionFailure()
           << situation << ": expected " << (expected ? "a collision" : "no collision") << " at "
           << describe(q) << (contact ? ", got " + contact->describe() : std::string());
  return ::testing::AssertionSuccess();
}

}  // namespace manip::testing
