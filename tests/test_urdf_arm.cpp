// The urdf_arm plugin: the Hand/Eye description read as the data sheet gives it, other chains,
// meshes through assimp, and every kind of broken description.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <memory>
#include <random>
#include <thread>

#include "manip/collision_world.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

JointVector randomWithinLimits(const ArmModel& arm, std::mt19937& rng) {
  JointVector q(arm.dof());
  for (int j = 0; j < arm.dof(); ++j)
    q[j] =
        std::uniform_real_distribution<double>(arm.joints()[j].lower, arm.joints()[j].upper)(rng);
  return q;
}

// How far a planar frame is from a 3D one projected onto the plane: position and rotation.
double frameError(const planar::Frame2& planar, const Eigen::Isometry3d& general) {
  return std::max({std::abs(planar.t.x() - general.translation().x()),
                   std::abs(planar.t.y() - general.translation().y()),
                   std::abs(planar.c - general.linear()(0, 0)),
                   std::abs(planar.s - general.linear()(1, 0))});
}

TEST(UrdfArm, HandEyeJointsAndLimitsMatchTheDataSheet) {
  const auto arm = test::loadArm();
  ASSERT_EQ(arm->dof(), 3);
  const double deg = M_PI / 180.0;
  EXPECT_EQ(arm->joints()[0].name, "shoulder");
  EXPECT_NEAR(arm->joints()[0].upper, 125 * deg, 1e-5);
  EXPECT_NEAR(arm->joints()[1].lower, -150 * deg, 1e-5);
  EXPECT_NEAR(arm->joints()[2].upper, 150 * deg, 1e-5);
  ASSERT_EQ(arm->links().size(), 4u);
  EXPECT_EQ(arm->links()[0].bodies.size(), 1u);  // mast
  EXPECT_EQ(arm->links()[3].bodies.size(), 4u);  // palm, back plate, two fingers
}

TEST(UrdfArm, ForwardKinematicsMatchesLinkLengths) {
  const auto arm = test::loadArm();
  JointVector q = JointVector::Zero(3);
  Eigen::Vector3d tool = arm->toolFrame(q).translation();
  EXPECT_NEAR(tool.x(), 0.217 + 0.186 + 0.0797, 1e-12);
  EXPECT_NEAR(tool.y(), 0.0, 1e-12);
  EXPECT_NEAR(tool.z(), 0.024 - 0.008, 1e-12);
  q << M_PI / 2, -M_PI / 2, M_PI / 2;  // up, then right, then up again
  tool = arm->toolFrame(q).translation();
  EXPECT_NEAR(tool.x(), 0.186, 1e-12);
  EXPECT_NEAR(tool.y(), 0.217 + 0.0797, 1e-12);
  std::vector<Eigen::Isometry3d> frames;
  arm->linkFrames(q, frames);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_NEAR(frames[2].translation().y(), 0.217, 1e-12);  // the elbow
  EXPECT_TRUE(frames[3].linear().isApprox(arm->toolFrame(q).linear()));
}

TEST(UrdfArm, SelfCollisionPairsAreTheNonAdjacentOnes) {
  const auto arm = test::loadArm();
  // Data sheet: link 3 (with the c-bracket) against link 1; links 2 and 3 against the mast.
  const std::vector<std::pair<int, int>> expected = {{0, 2}, {0, 3}, {1, 3}};
  EXPECT_EQ(arm->selfCollisionPairs(), expected);
  const auto relaxed = test::loadArm(test::handEyeUrdf(), "base", "gripper",
                                     "{disabled_collisions: [[forearm, base]]}");
  const std::vector<std::pair<int, int>> fewer = {{0, 3}, {1, 3}};
  EXPECT_EQ(relaxed->selfCollisionPairs(), fewer);
  // The fixed gripper link is folded into the hand, so it names the hand too.
  const auto by_folded = test::loadArm(test::handEyeUrdf(), "base", "gripper",
                                       "{disabled_collisions: [[gripper, upper_arm]]}");
  const std::vector<std::pair<int, int>> without_hand = {{0, 2}, {0, 3}};
  EXPECT_EQ(by_folded->selfCollisionPairs(), without_hand);
}

TEST(UrdfArm, UnknownLinkInDisabledCollisions) {
  try {
    test::loadArm(test::handEyeUrdf(), "base", "gripper",
                  "disabled_collisions:\n  - [forearm, elbow]\n");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("test.yaml:2:15: disabled_collisions: no link 'elbow' on the chain"));
  }
}

// A two-joint arm written for the error cases; `joint2` and `extra` are spliced in.
std::string smallUrdf(const std::string& joint2_type = "revolute", const std::string& extra = "") {
  return R"(<?xml version="1.0"?>
<robot name="small">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="l1">)" +
         extra + R"(</link>
  <joint name="j2" type=")" +
         joint2_type + R"(">
    <parent link="l1"/><child link="l2"/><origin xyz="0.1 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="l2"/>
</robot>
)";
}

std::string loadError(const std::string& urdf_text, const std::string& base = "base",
                      const std::string& tool = "l2") {
  test::TempDir dir;
  const std::string file = dir.write("arm.urdf", urdf_text);
  try {
    test::loadArm(file, base, tool);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string loadErrorOfFile(const std::string& file) {
  try {
    test::loadArm(file, "base", "l2");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// The closed form agrees with the general chain, for the Hand/Eye arm and for a bent planar
// arm whose joints turn about -z with offsets and turns in every fixed transform.
TEST(UrdfArm, PlanarClosedFormAgreesWithTheGeneralChain) {
  const std::string bent = R"(<?xml version="1.0"?>
<robot name="bent">
  <link name="base"/>
  <joint name="a" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0.01 -0.02 0.03" rpy="0 0 0.3"/>
    <axis xyz="0 0 -1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <link name="l1"/>
  <joint name="b" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.2 0.01 0" rpy="0 0 -0.5"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <link name="l2"/>
  <joint name="t" type="fixed"><parent link="l2"/><child link="tip"/>
    <origin xyz="0.15 0.02 -0.01" rpy="0 0 0.7"/></joint>
  <link name="tip"/>
</robot>
)";
  test::TempDir dir;
  const std::vector<std::unique_ptr<ArmModel>> arms = [&] {
    std::vector<std::unique_ptr<ArmModel>> all;
    all.push_back(test::loadArm());
    all.push_back(test::loadArm(dir.write("bent.urdf", bent), "base", "tip"));
    return all;
  }();
  std::mt19937 rng(11);
  for (const auto& arm : arms) {
    const PlanarChain* planar = arm->planarChain();
    ASSERT_NE(planar, nullptr);
    for (int trial = 0; trial < 10000; ++trial) {
      JointVector q(arm->dof());
      for (int j = 0; j < arm->dof(); ++j)
        q[j] = std::uniform_real_distribution<double>(arm->joints()[j].lower,
                                                      arm->joints()[j].upper)(rng);
      const Eigen::Isometry3d general = arm->toolFrame(q);
      const PlanarPose closed = planar->toolPose(q);
      ASSERT_NEAR(closed.x, general.translation().x(), 1e-12);
      ASSERT_NEAR(closed.y, general.translation().y(), 1e-12);
      ASSERT_NEAR(
          wrapAngle(closed.heading - std::atan2(general.linear()(1, 0), general.linear()(0, 0))),
          0.0, 1e-12);
      // Every link frame, and the tool frame after them.
      std::vector<Eigen::Isometry3d> links;
      arm->linkFrames(q, links);
      links.push_back(general);
      PlanarChain::Frames frames;
      planar->frames(q, frames);
      ASSERT_EQ(planar->frameCount(), static_cast<int>(links.size()));
      for (size_t i = 0; i < links.size(); ++i)
        ASSERT_LT(frameError(frames[i], links[i]), 1e-12) << "frame " << i;
    }
  }
}

// The walk along a straight joint motion gives the frames the general chain gives at each of its
// configurations, also past the steps where it re-anchors and on long walks.
TEST(UrdfArm, PlanarWalkAgreesWithTheGeneralChainAtEveryStep) {
  const auto arm = test::loadArm();
  const PlanarChain& planar = *arm->planarChain();
  std::mt19937 rng(5);
  auto random = [&] { return randomWithinLimits(*arm, rng); };
  std::vector<Eigen::Isometry3d> links;
  double worst = 0.0;
  for (const int steps : {1, 2, 7, 63, 64, 65, 200, 3000}) {
    for (int trial = 0; trial < 5; ++trial) {
      const JointVector from = random(), to = random();
      PlanarChain::Walk walk(planar, from, to, steps);
      for (int k = 0; k <= steps; ++k) {
        if (k > 0) walk.next();
        ASSERT_EQ(walk.step(), k);
        const JointVector q = from + (to - from) * (static_cast<double>(k) / steps);
        arm->linkFrames(q, links);
        links.push_back(arm->toolFrame(q));
        for (size_t i = 0; i < links.size(); ++i)
          worst = std::max(worst, frameError(walk.frames()[i], links[i]));
        ASSERT_LT(frameError(walk.tool(), links.back()), 1e-12) << "step " << k << " of " << steps;
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
}

// The coarse-to-fine visit gives, in coarseToFine() order, the frames the general chain gives at
// each step, and stops when asked.
TEST(UrdfArm, PlanarCoarseToFineVisitAgreesWithTheGeneralChain) {
  const auto arm = test::loadArm();
  const PlanarChain& planar = *arm->planarChain();
  std::mt19937 rng(8);
  auto random = [&] { return randomWithinLimits(*arm, rng); };
  for (const int steps : {1, 2, 3, 5, 64, 129, 300, 2000}) {
    const JointVector from = random(), to = random();
    std::vector<int> order;
    coarseToFine(steps, [&](int k) { return order.push_back(k), false; });
    size_t visited = 0;
    EXPECT_FALSE(planar.visitCoarseToFine(from, to, steps, [&](const PlanarChain::Frames& f) {
      const JointVector q = from + (to - from) * (static_cast<double>(order[visited]) / steps);
      EXPECT_LT(frameError(f[4], arm->toolFrame(q)), 1e-12)
          << "step " << order[visited] << " of " << steps;
      ++visited;
      return false;
    }));
    EXPECT_EQ(visited, order.size());
  }
  int visits = 0;
  EXPECT_TRUE(planar.visitCoarseToFine(random(), random(), 10,
                                       [&](const PlanarChain::Frames&) { return ++visits == 4; }));
  EXPECT_EQ(visits, 4);
}

// An arm model that offers no closed form still gets one from planarChainOf, read off its frames.
TEST(UrdfArm, PlanarChainOfReadsAnArmThatOffersNone) {
  const auto arm = test::loadArm();
  class Opaque : public ArmModel {
   public:
    explicit Opaque(const ArmModel& inner) : inner_(inner) {}
    const std::vector<JointInfo>& joints() const override { return inner_.joints(); }
    const std::vector<LinkInfo>& links() const override { return inner_.links(); }
    const std::vector<std::pair<int, int>>& selfCollisionPairs() const override {
      return inner_.selfCollisionPairs();
    }
    void linkFrames(const JointVector& q, std::vector<Eigen::Isometry3d>& f) const override {
      inner_.linkFrames(q, f);
    }
    Eigen::Isometry3d toolFrame(const JointVector& q) const override { return inner_.toolFrame(q); }
    const Eigen::Isometry3d& toolOffset() const override { return inner_.toolOffset(); }

   private:
    const ArmModel& inner_;
  } opaque(*arm);
  ASSERT_EQ(opaque.planarChain(), nullptr);
  const std::optional<PlanarChain> derived = planarChainOf(opaque);
  ASSERT_TRUE(derived.has_value());
  const JointVector q = (JointVector(3) << 0.4, -1.1, 2.0).finished();
  PlanarChain::Frames frames;
  derived->frames(q, frames);
  EXPECT_LT(frameError(frames[4], arm->toolFrame(q)), 1e-12);
}

TEST(UrdfArm, NoClosedFormForAnArmThatLeavesThePlane) {
  std::string tilted = smallUrdf();
  tilted.replace(tilted.rfind(R"(<axis xyz="0 0 1"/>)"), 19, R"(<axis xyz="0 1 0"/>)");
  test::TempDir dir;
  const auto arm = test::loadArm(dir.write("arm.urdf", tilted), "base", "l2");
  EXPECT_EQ(arm->planarChain(), nullptr);
}

TEST(UrdfArm, ReadsOtherChains) {
  test::TempDir dir;
  const auto arm = test::loadArm(dir.write("arm.urdf", smallUrdf()), "base", "l2");
  EXPECT_EQ(arm->dof(), 2);
  EXPECT_EQ(arm->joints()[1].name, "j2");
}

TEST(UrdfArm, MissingFile) {
  EXPECT_THAT(
      [] {
        try {
          test::loadArm("/nonexistent/arm.urdf");
        } catch (const Error& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("/nonexistent/arm.urdf: robot description not found"));
}
TEST(UrdfArm, NotXml) {
  EXPECT_THAT(loadError("<robot name='x'>\n<link name='a'>\n</robot>"),
              HasSubstr("arm.urdf:3: not valid XML"));
}
TEST(UrdfArm, NotARobot) {
  EXPECT_THAT(loadError("<world/>"), HasSubstr("not a URDF: the root element must be <robot>"));
}
TEST(UrdfArm, UrdfdomRejection) {
  EXPECT_THAT(
      loadError("<robot name='x'><link name='a'/><link name='b'/></robot>"),
      HasSubstr("urdfdom rejected the robot description: Failed to find root link: Two root "
                "links found"));
}

// The error of loading `urdf_text`, failing the test (instead of hanging it) when the load
// does not finish within seconds. A hung load cannot be stopped, so the process ends.
std::string loadErrorWithin(const std::string& urdf_text, const std::string& tool = "l2") {
  auto done = std::make_shared<std::promise<std::string>>();
  std::future<std::string> error = done->get_future();
  std::thread([=] { done->set_value(loadError(urdf_text, "base", tool)); }).detach();
  if (error.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
    ADD_FAILURE() << "loading the URDF hung";
    std::fflush(nullptr);
    std::_Exit(1);
  }
  return error.get();
}

// The Hand/Eye URDF with one substring replaced (which must be there).
std::string handEyeWith(const std::string& from, const std::string& to) {
  std::string text = test::readFile(test::handEyeUrdf());
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(UrdfArm, WristWhoseParentIsTheHandIsALoopNotAHang) {
  // The issue's case: the wrist joint (line 61) names its own child as its parent.
  const std::string looped = handEyeWith("<parent link=\"forearm\"/>\n    <child link=\"hand\"/>",
                                         "<parent link=\"hand\"/>\n    <child link=\"hand\"/>");
  EXPECT_THAT(loadErrorWithin(looped, "gripper"),
              HasSubstr("arm.urdf:61: joint 'wrist' makes a loop: link 'hand' is its own "
                        "ancestor (hand -> hand)"));
}
TEST(UrdfArm, LoopThroughSeveralLinks) {
  // base -> a -> b -> c -> a: every link has one parent but a, b and c.
  const std::string urdf = R"(<robot name="r">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/>
  <joint name="j0" type="fixed"><parent link="base"/><child link="a"/></joint>
  <joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="j3" type="fixed"><parent link="c"/><child link="a"/></joint>
</robot>)";
  EXPECT_THAT(loadErrorWithin(urdf, "c"),
              HasSubstr("arm.urdf:6: joint 'j3' makes a loop: link 'a' is its own ancestor "
                        "(a -> b -> c -> a)"));
  // Without a way in from the base it is a loop all the same.
  std::string island = urdf;
  const std::string j0 =
      R"(<joint name="j0" type="fixed"><parent link="base"/><child link="a"/></joint>)";
  island.replace(island.find(j0), j0.size(), "");
  EXPECT_THAT(loadErrorWithin(island, "c"), HasSubstr("arm.urdf:6: joint 'j3' makes a loop"));
}
TEST(UrdfArm, LinkWithTwoParents) {
  const std::string urdf =
      smallUrdf("revolute",
                "</link><joint name='j3' type='fixed'><parent link='base'/><child link='l2'/>"
                "</joint><link name='l3'>");
  EXPECT_THAT(loadErrorWithin(urdf),
              HasSubstr("joint 'j2': link 'l2' already has the parent joint 'j3' (line 8)"));
}
TEST(UrdfArm, MissingParentOrChildLink) {
  std::string urdf = smallUrdf();
  urdf.replace(urdf.find("<child link=\"l2\"/>"), 18, "<child link=\"l9\"/>");
  EXPECT_THAT(loadErrorWithin(urdf),
              HasSubstr("arm.urdf:10: joint 'j2': child link 'l9' is not defined"));
  urdf = smallUrdf();
  urdf.replace(urdf.find("<parent link=\"l1\"/>"), 19, "");
  EXPECT_THAT(loadErrorWithin(urdf), HasSubstr("arm.urdf:9: joint 'j2' has no <parent link="));
}
TEST(UrdfArm, NonFiniteNumbers) {
  std::string urdf = smallUrdf();
  urdf.replace(urdf.find("xyz=\"0.1 0 0\""), 13, "xyz=\"nan 0 0\"");
  EXPECT_THAT(loadErrorWithin(urdf),
              HasSubstr("arm.urdf:10: joint 'j2': <origin> xyz 'nan 0 0' has a number that is "
                        "not finite"));
  EXPECT_THAT(loadErrorWithin(smallUrdf("revolute",
                                        "<collision><origin rpy='0 1e999 0'/>"
                                        "<geometry><box size='1 1 1'/></geometry>"
                                        "</collision>")),
              HasSubstr("arm.urdf:8: link 'l1': <origin> rpy '0 1e999 0' has a number"));
  EXPECT_THAT(loadErrorWithin(smallUrdf("revolute",
                                        "<collision><geometry><cylinder radius='inf' "
                                        "length='1'/></geometry></collision>")),
              HasSubstr("link 'l1': <cylinder> radius 'inf' has a number that is not finite"));
  urdf = smallUrdf();
  urdf.replace(urdf.find("upper=\"1\""), 9, "upper=\"-inf\"");
  EXPECT_THAT(loadErrorWithin(urdf), HasSubstr("arm.urdf:6: joint 'j1': <limit> upper '-inf'"));
  urdf = smallUrdf();
  urdf.replace(urdf.find("xyz=\"0 0 1\""), 11, "xyz=\"0 zero 1\"");
  EXPECT_THAT(loadErrorWithin(urdf), HasSubstr("<axis> xyz '0 zero 1' is not a list of numbers"));
}
TEST(UrdfArm, ZeroAxis) {
  std::string urdf = smallUrdf();
  urdf.replace(urdf.rfind("xyz=\"0 0 1\""), 11, "xyz=\"0 0 0\"");
  EXPECT_THAT(loadErrorWithin(urdf), HasSubstr("arm.urdf:11: joint 'j2' has a zero-length axis"));
}
TEST(UrdfArm, DuplicateNames) {
  EXPECT_THAT(loadErrorWithin(smallUrdf("revolute", "</link><link name='base'>")),
              HasSubstr("arm.urdf:8: link 'base' is defined twice (first at line 3)"));
}
TEST(UrdfArm, NoSuchLink) {
  EXPECT_THAT(loadError(smallUrdf(), "base", "hand"),
              HasSubstr("no link named 'hand' (links: base l1 l2)"));
}
TEST(UrdfArm, ChainBroken) {
  EXPECT_THAT(loadError(smallUrdf(), "l2", "l1"),
              HasSubstr("the chain is broken: link 'l1' is not below link 'l2'"));
}
TEST(UrdfArm, ContinuousJoint) {
  EXPECT_THAT(loadError(smallUrdf("continuous")),
              HasSubstr("arm.urdf:9: joint 'j2' is continuous"));
}
TEST(UrdfArm, PrismaticJoint) {
  EXPECT_THAT(loadError(smallUrdf("prismatic")), HasSubstr("arm.urdf:9: joint 'j2' is prismatic"));
}
TEST(UrdfArm, UnreadableMesh) {
  EXPECT_THAT(loadError(smallUrdf(
                  "revolute",
                  "<collision><geometry><mesh filename='missing.stl'/></geometry></collision>")),
              HasSubstr("cannot read mesh"));
  EXPECT_THAT(loadError(smallUrdf(
                  "revolute",
                  "<collision><geometry><mesh filename='missing.stl'/></geometry></collision>")),
              HasSubstr("missing.stl"));
}
TEST(UrdfArm, PackageUriMesh) {
  EXPECT_THAT(
      loadError(smallUrdf(
          "revolute",
          "<collision><geometry><mesh filename='package://arm/m.stl'/></geometry></collision>")),
      HasSubstr("uses package://"));
}

TEST(UrdfArm, MeshBecomesHullPointsScaledAndPlaced) {
  test::TempDir dir;
  std::string cube = "";
  for (int i = 0; i < 8; ++i)
    cube += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " +
            std::to_string((i >> 2) & 1) + "\n";
  cube += "f 1 2 4 3\nf 5 6 8 7\nf 1 2 6 5\nf 3 4 8 7\nf 1 3 7 5\nf 2 4 8 6\n";
  dir.write("meshes/cube.obj", cube);
  const std::string file = dir.write(
      "arm.urdf",
      smallUrdf("revolute",
                "<collision><origin xyz='0.5 0 0'/><geometry><mesh filename='meshes/cube.obj' "
                "scale='0.1 0.2 0.3'/></geometry></collision>"));
  const auto arm = test::loadArm(file, "base", "l2");
  ASSERT_EQ(arm->links()[1].bodies.size(), 1u);
  const CollisionBody& body = arm->links()[1].bodies[0];
  ASSERT_EQ(body.shape.kind, Shape::Kind::mesh);
  ASSERT_EQ(body.shape.hull_points.size(), 8u);
  Eigen::Vector3d high = Eigen::Vector3d::Constant(-1);
  for (const auto& p : body.shape.hull_points) high = high.cwiseMax(p);
  EXPECT_TRUE(high.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_NEAR(body.origin.translation().x(), 0.5, 1e-12);
}

// Geometry no collision library should see: a vertex at infinity (Bullet's hull code spins on
// it), a mesh without faces, a box of negative size, a zero scale, a name that is not UTF-8.
TEST(UrdfArm, GeometryIsCheckedBeforeAnyLibrarySeesIt) {
  test::TempDir dir;
  std::string cube;
  for (int i = 0; i < 8; ++i)
    cube += "v " + std::string(i == 0 ? "inf" : std::to_string(i & 1)) + " " +
            std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) + "\n";
  const std::string faces = "f 1 2 4 3\nf 5 6 8 7\nf 1 2 6 5\nf 3 4 8 7\nf 1 3 7 5\nf 2 4 8 6\n";
  dir.write("inf.obj", cube + faces);
  const auto meshUrdf = [&](const std::string& mesh, const std::string& scale) {
    return dir.write("arm.urdf",
                     smallUrdf("revolute", "<collision><geometry><mesh filename='" + mesh +
                                               "' scale='" + scale + "'/></geometry></collision>"));
  };
  EXPECT_THAT(loadErrorOfFile(meshUrdf("inf.obj", "1 1 1")), HasSubstr("is not finite"));
  std::string points;
  for (int i = 0; i < 8; ++i)
    points += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " +
              std::to_string((i >> 2) & 1) + "\n";
  dir.write("points.obj", points);
  EXPECT_THAT(loadErrorOfFile(meshUrdf("points.obj", "1 1 1")), HasSubstr("has no faces"));
  dir.write("cube.obj", points + faces);
  EXPECT_THAT(loadErrorOfFile(meshUrdf("cube.obj", "1 0 1")),
              HasSubstr("mesh scale must be positive and finite (got 0.0"));
  EXPECT_THAT(loadError(smallUrdf("revolute",
                                  "<collision><geometry><box size='0.1 -0.02 0.03'/></geometry>"
                                  "</collision>")),
              HasSubstr("box size must be positive and finite (got -0.02"));
  EXPECT_THAT(loadError(smallUrdf("revolute",
                                  "<collision><geometry><sphere radius='0'/></geometry>"
                                  "</collision>")),
              HasSubstr("sphere radius must be positive"));
  std::string latin1 = smallUrdf("revolute", "");
  latin1.replace(latin1.find("name="), 5, "name='caf\xe9' x=");
  EXPECT_THAT(loadError(latin1), HasSubstr("not valid UTF-8"));
}

TEST(UrdfArm, HandEyeUrdfPassesCheckUrdf) {
  const auto result = test::runCommand("check_urdf " + test::handEyeUrdf());
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("Successfully Parsed XML"));
}

}  // namespace
}  // namespace manip
