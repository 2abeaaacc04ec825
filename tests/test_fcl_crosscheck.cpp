// Cross-check: fcl_collision against bullet_collision on random scenes, on the Hand/Eye arm and
// the six-axis arm; self-collision on the six-axis arm; and a mesh link against the same box as
// a primitive.
//
// The band of contact is decided by the two plugins themselves, not by a tolerance on their
// answers: where they disagree, each is asked again with every shape, the objects' and the
// arm's, grown by 0.5 mm and shrunk by 0.5 mm. If a plugin's two answers differ, the case is
// within the band and is counted as near contact; if both plugins answer the same for grown
// and for shrunk shapes, both see the case as clear of contact, and the disagreement is a real
// one, which fails the test.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <sstream>

#include "manip/collision_world.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

constexpr double kBand = 0.0005;  // m, how far every shape grows and shrinks near contact

// Where random objects go for one arm: a ring about the base, and the heights the arm sweeps.
struct SceneSpace {
  double inner = 0.0, outer = 0.0;       // m, the ring's radii
  double smallest = 0.0, largest = 0.0;  // m, object sizes
  double highest = 0.0;                  // m, the highest elevation of a raised object
  double shelf_low = 0.0, shelf_high = 0.0;
  Eigen::Vector3d shelf_size = Eigen::Vector3d::Zero();
};

const SceneSpace kHandEyeSpace{0.06, 0.52, 0.008, 0.05, 0.06, 0.030, 0.06, {0.15, 0.30, 0.01}};
const SceneSpace kSixAxisSpace{0.15, 0.85, 0.03, 0.25, 0.60, 0.30, 0.70, {0.30, 0.60, 0.02}};

ObjectSpec randomObject(std::mt19937& rng, const SceneSpace& space, const std::string& name) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto size = [&] { return space.smallest + (space.largest - space.smallest) * unit(rng); };
  const double radius = space.inner + (space.outer - space.inner) * unit(rng);
  const double angle = (2 * unit(rng) - 1) * M_PI;
  ObjectSpec object{
      .name = name,
      .shape = {},
      .pose = {radius * std::cos(angle), radius * std::sin(angle), (2 * unit(rng) - 1) * M_PI}};
  const double pick = unit(rng);
  if (pick < 0.4)
    object.shape = Shape::box({size(), size(), size()});
  else if (pick < 0.75)
    object.shape = Shape::cylinder(size() / 2, size());
  else
    object.shape = Shape::sphere(size() / 2);
  if (unit(rng) < 0.3) object.elevation = space.highest * unit(rng);  // raised: on a stand
  if (unit(rng) < 0.2) object.padding = 0.005 * unit(rng);
  return object;
}

std::vector<ObjectSpec> randomScene(std::mt19937& rng, const SceneSpace& space, int count) {
  std::vector<ObjectSpec> scene;
  for (int i = 0; i < count; ++i)
    scene.push_back(randomObject(rng, space, "o" + std::to_string(i)));
  // A shelf: a thin board above the table, which the arm may pass under or hit.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ObjectSpec shelf = randomObject(rng, space, "shelf");
  shelf.shape = Shape::box(space.shelf_size);
  shelf.elevation = space.shelf_low + (space.shelf_high - space.shelf_low) * unit(rng);
  scene.push_back(shelf);
  return scene;
}

// A shape grown by `by` in every direction (shrunk when negative), about its centre.
Shape grownShape(Shape shape, double by) {
  switch (shape.kind) {
    case Shape::Kind::box:
      shape.box_size += Eigen::Vector3d::Constant(2 * by);
      break;
    case Shape::Kind::cylinder:
      shape.radius += by;
      shape.height += 2 * by;
      break;
    case Shape::Kind::sphere:
      shape.radius += by;
      break;
    case Shape::Kind::mesh:
      ADD_FAILURE() << "the random scenes have no meshes";
      break;
  }
  return shape;
}

// An object grown so, its bottom lowered (or raised) with it.
ObjectSpec grown(ObjectSpec object, double by) {
  object.shape = grownShape(object.shape, by);
  object.elevation -= by;
  return object;
}

// An arm whose collision bodies are another arm's grown by `by`: the same joints and frames.
class GrownArm : public ArmModel {
 public:
  GrownArm(const ArmModel& arm, double by) : arm_(arm), links_(arm.links()) {
    for (LinkInfo& link : links_)
      for (CollisionBody& body : link.bodies) body.shape = grownShape(body.shape, by);
  }
  const std::vector<JointInfo>& joints() const override { return arm_.joints(); }
  const std::vector<LinkInfo>& links() const override { return links_; }
  const std::vector<std::pair<int, int>>& selfCollisionPairs() const override {
    return arm_.selfCollisionPairs();
  }
  void linkFrames(const JointVector& q, std::vector<Eigen::Isometry3d>& frames) const override {
    arm_.linkFrames(q, frames);
  }
  Eigen::Isometry3d toolFrame(const JointVector& q) const override { return arm_.toolFrame(q); }
  const Eigen::Isometry3d& toolOffset() const override { return arm_.toolOffset(); }

 private:
  const ArmModel& arm_;
  std::vector<LinkInfo> links_;
};

using World = std::unique_ptr<CollisionWorld>;

World makeWorld(const std::string& plugin, const ArmModel& arm,
                const std::vector<ObjectSpec>& scene, double grow = 0.0) {
  auto world = test::makePlugin<CollisionWorld>(plugin, "{}", nullptr, &arm);
  for (const auto& object : scene) world->addObject(grow == 0.0 ? object : grown(object, grow));
  return world;
}

JointVector randomConfiguration(std::mt19937& rng, const ArmModel& arm) {
  JointVector q(arm.dof());
  for (int j = 0; j < arm.dof(); ++j)
    q[j] =
        std::uniform_real_distribution<double>(arm.joints()[j].lower, arm.joints()[j].upper)(rng);
  return q;
}

// Whether a plugin's answer at `q` differs between every shape grown and every shape shrunk
// by kBand.
bool nearContact(const ArmModel& arm, const std::vector<ObjectSpec>& scene, const JointVector& q) {
  const GrownArm grown_arm(arm, kBand), shrunk_arm(arm, -kBand);
  for (const char* plugin : {"fcl_collision", "bullet_collision"})
    if (makeWorld(plugin, grown_arm, scene, kBand)->inCollision(q) !=
        makeWorld(plugin, shrunk_arm, scene, -kBand)->inCollision(q))
      return true;
  return false;
}

// Whether any answer changes when the joints move by `step` (each joint each way, and every
// joint together both ways), for the worlds given.
bool nearInJoints(const std::vector<const CollisionWorld*>& worlds, const JointVector& q,
                  double step) {
  std::vector<JointVector> moved;
  for (int j = 0; j < q.size(); ++j)
    for (const double sign : {-1.0, 1.0}) {
      moved.push_back(q);
      moved.back()[j] += sign * step;
    }
  moved.push_back(q + JointVector::Constant(q.size(), step));
  moved.push_back(q - JointVector::Constant(q.size(), step));
  for (const CollisionWorld* world : worlds) {
    const bool answer = world->inCollision(q);
    for (const JointVector& m : moved)
      if (world->inCollision(m) != answer) return true;
  }
  return false;
}

std::string describe(const std::vector<ObjectSpec>& scene, const JointVector& q) {
  std::ostringstream out;
  out.precision(17);
  out << "q = [" << q.transpose() << "]\nobjects:\n";
  for (const auto& o : scene) {
    out << "  - {name: " << o.name << ", shape: " << toString(o.shape.kind);
    if (o.shape.kind == Shape::Kind::box)
      out << ", size: [" << o.shape.box_size.transpose() << "]";
    else
      out << ", radius: " << o.shape.radius << ", height: " << o.shape.height;
    out << ", position: [" << o.pose.x << ", " << o.pose.y << "], yaw: " << o.pose.heading
        << ", elevation: " << o.elevation << ", padding: " << o.padding << "}\n";
  }
  return out.str();
}

struct Tally {
  int compared = 0, colliding = 0, near_contact = 0, disagreements = 0;
};

std::string why(const CollisionWorld& world, const JointVector& q) {
  const auto contact = world.explain(q);
  return contact ? contact->describe() : "free";
}

// Compares the two plugins on `scenes` random scenes of `configurations` random joint vectors.
Tally crossCheckScenes(const ArmModel& arm, const SceneSpace& space, unsigned seed, int scenes,
                       int configurations) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> count(0, 12);
  Tally tally;
  for (int s = 0; s < scenes; ++s) {
    const auto scene = randomScene(rng, space, count(rng));
    const World fcl = makeWorld("fcl_collision", arm, scene);
    const World bullet = makeWorld("bullet_collision", arm, scene);
    for (int c = 0; c < configurations; ++c) {
      const JointVector q = randomConfiguration(rng, arm);
      const bool fcl_says = fcl->inCollision(q), bullet_says = bullet->inCollision(q);
      if (fcl_says == bullet_says) {
        ++tally.compared;
        tally.colliding += fcl_says;
        continue;
      }
      if (nearContact(arm, scene, q)) {
        ++tally.near_contact;
        continue;
      }
      ++tally.compared;
      if (++tally.disagreements <= 5)
        ADD_FAILURE() << "fcl says " << why(*fcl, q) << ", bullet says " << why(*bullet, q)
                      << " (scene " << s << ")\n"
                      << describe(scene, q);
    }
  }
  return tally;
}

void report(const char* what, const Tally& tally) {
  std::printf(
      "%s: compared %d configurations (%d colliding), %d disagreements, %d within %.1f mm "
      "of contact\n",
      what, tally.compared, tally.colliding, tally.disagreements, tally.near_contact, kBand * 1e3);
  ::testing::Test::RecordProperty("compared", tally.compared);
  ::testing::Test::RecordProperty("colliding", tally.colliding);
  ::testing::Test::RecordProperty("near_contact", tally.near_contact);
  ::testing::Test::RecordProperty("disagreements", tally.disagreements);
}

// Both answers must occur often for the comparison to mean something, and few cases may be
// left out as near contact.
void expectMeaningful(const Tally& tally, int wanted) {
  EXPECT_EQ(tally.disagreements, 0);
  EXPECT_GE(tally.compared, wanted);
  EXPECT_GT(tally.colliding, tally.compared / 10);
  EXPECT_GT(tally.compared - tally.colliding, tally.compared / 10);
  EXPECT_LT(tally.near_contact, tally.compared / 100 + 1);
}

std::unique_ptr<ArmModel> sixAxisArm() {
  return test::loadArm((test::sourceDir() / "robots/six_axis/six_axis.urdf").string(), "base_link",
                       "tool0");
}

TEST(FclCrossCheck, AgreesWithBulletOnTheHandEyeArm) {
  const auto arm = test::loadArm();
  const Tally tally = crossCheckScenes(*arm, kHandEyeSpace, 2026, 200, 250);
  report("hand/eye", tally);
  expectMeaningful(tally, 45000);
}

TEST(FclCrossCheck, AgreesWithBulletOnTheSixAxisArm) {
  const auto arm = sixAxisArm();
  const Tally tally = crossCheckScenes(*arm, kSixAxisSpace, 7, 200, 250);
  report("six-axis", tally);
  expectMeaningful(tally, 45000);
}

TEST(FclCrossCheck, AgreesWithBulletOnSelfCollisionOfTheSixAxisArm) {
  const auto arm = sixAxisArm();
  ASSERT_FALSE(arm->selfCollisionPairs().empty());
  const World fcl = makeWorld("fcl_collision", *arm, {});
  const World bullet = makeWorld("bullet_collision", *arm, {});
  std::mt19937 rng(11);
  Tally tally;
  for (int c = 0; c < 30000; ++c) {
    const JointVector q = randomConfiguration(rng, *arm);
    const bool fcl_says = fcl->inCollision(q), bullet_says = bullet->inCollision(q);
    if (fcl_says != bullet_says && nearContact(*arm, {}, q)) {
      ++tally.near_contact;
      continue;
    }
    ++tally.compared;
    tally.colliding += fcl_says;
    if (fcl_says != bullet_says && ++tally.disagreements <= 5)
      ADD_FAILURE() << "fcl says " << why(*fcl, q) << ", bullet says " << why(*bullet, q)
                    << "\nq = [" << q.transpose() << "]";
  }
  report("six-axis self-collision", tally);
  EXPECT_EQ(tally.disagreements, 0);
  EXPECT_GT(tally.colliding, tally.compared / 20) << "too few self-collisions to compare";
  EXPECT_GT(tally.compared - tally.colliding, tally.compared / 10);
}

// A one-joint arm whose paddle is `geometry` (a URDF <geometry> element).
std::string paddleUrdf(const std::string& geometry) {
  return R"(<?xml version="1.0"?>
<robot name="paddle">
  <link name="base">
    <collision><origin xyz="0 0 0.03"/><geometry><cylinder radius="0.02" length="0.06"/></geometry></collision>
  </link>
  <joint name="turn" type="revolute">
    <parent link="base"/><child link="paddle"/><origin xyz="0 0 0.02"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/>
  </joint>
  <link name="paddle">
    <collision><origin xyz="0.2 0 0" rpy="0.3 0.2 0.5"/><geometry>)" +
         geometry + R"(</geometry></collision>
  </link>
  <joint name="tip_fixed" type="fixed">
    <parent link="paddle"/><child link="tip"/><origin xyz="0.25 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
)";
}

// A closed box of the given full extents about its centre, as an OBJ file.
std::string boxObj(const Eigen::Vector3d& size) {
  std::ostringstream obj;
  for (int i = 0; i < 8; ++i)
    obj << "v " << ((i & 1) ? 0.5 : -0.5) * size.x() << ' ' << ((i & 2) ? 0.5 : -0.5) * size.y()
        << ' ' << ((i & 4) ? 0.5 : -0.5) * size.z() << '\n';
  // Two triangles a face, wound outwards (OBJ counts vertices from 1).
  obj << "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
         "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";
  return obj.str();
}

// Objects too big to fit inside the paddle: to FCL a mesh is its surface, so an object wholly
// inside it would not be a collision (see plugins/fcl_collision).
TEST(FclCrossCheck, MeshLinkAgreesWithTheSameBoxAsAPrimitive) {
  const Eigen::Vector3d size(0.08, 0.05, 0.03);
  const test::TempDir dir;
  dir.write("paddle.obj", boxObj(size));
  std::ostringstream box;
  box << "<box size=\"" << size.x() << ' ' << size.y() << ' ' << size.z() << "\"/>";
  const auto mesh_arm = test::loadArm(
      dir.write("mesh.urdf", paddleUrdf("<mesh filename=\"paddle.obj\"/>")), "base", "tip");
  const auto box_arm = test::loadArm(dir.write("box.urdf", paddleUrdf(box.str())), "base", "tip");
  ASSERT_EQ(mesh_arm->links()[1].bodies.at(0).shape.kind, Shape::Kind::mesh);
  ASSERT_EQ(mesh_arm->links()[1].bodies.at(0).shape.triangles.size(), 12u);

  // The paddle's far end is 0.25 m out: 2 mrad moves it by 0.5 mm.
  constexpr double kPaddleBand = 0.002;
  const SceneSpace space{0.1, 0.32, 0.035, 0.08, 0.01, 0.0, 0.04, {0.2, 0.2, 0.01}};
  std::mt19937 rng(5);
  Tally tally;
  for (int s = 0; s < 100; ++s) {
    const auto scene = randomScene(rng, space, 6);
    const World fcl_mesh = makeWorld("fcl_collision", *mesh_arm, scene);
    const World fcl_box = makeWorld("fcl_collision", *box_arm, scene);
    const World bullet_mesh = makeWorld("bullet_collision", *mesh_arm, scene);
    for (int c = 0; c < 100; ++c) {
      const JointVector q = randomConfiguration(rng, *mesh_arm);
      const bool expected = fcl_box->inCollision(q);
      if (fcl_mesh->inCollision(q) == expected && bullet_mesh->inCollision(q) == expected) {
        ++tally.compared;
        tally.colliding += expected;
      } else if (nearInJoints({fcl_mesh.get(), fcl_box.get(), bullet_mesh.get()}, q, kPaddleBand)) {
        ++tally.near_contact;
      } else if (++tally.disagreements <= 5) {
        ADD_FAILURE() << "box primitive: " << why(*fcl_box, q)
                      << "; fcl mesh: " << why(*fcl_mesh, q)
                      << "; bullet mesh: " << why(*bullet_mesh, q) << '\n'
                      << describe(scene, q);
      }
    }
  }
  report("mesh paddle", tally);
  EXPECT_EQ(tally.disagreements, 0);
  EXPECT_GT(tally.colliding, tally.compared / 20);
  EXPECT_GT(tally.compared - tally.colliding, tally.compared / 10);
}

}  // namespace
}  // namespace manip
