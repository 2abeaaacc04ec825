// Tiny plugins for testing the loader and the config. One library per plugin: the build
// compiles this file once per TEST_PLUGIN_* define.
#include <stdexcept>

#include "manip/actuator.hpp"
#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "manip/ik_solver.hpp"
#include "manip/planner.hpp"

namespace {

class TestArm : public manip::ArmModel {
 public:
  explicit TestArm(manip::PluginContext& context) {
    length_ = context.params.number("length", 1.0);
    if (length_ <= 0.0) context.params.fail("length", "'length' must be positive");
    joints_.push_back({"j1", -1.0, 1.0, 0.0});
    links_.push_back({"base", {}});
    links_.push_back({"link1", {}});
  }
  const std::vector<manip::JointInfo>& joints() const override { return joints_; }
  const std::vector<manip::LinkInfo>& links() const override { return links_; }
  const std::vector<std::pair<int, int>>& selfCollisionPairs() const override { return pairs_; }
  void linkFrames(const manip::JointVector& q,
                  std::vector<Eigen::Isometry3d>& frames) const override {
    frames.assign(2, Eigen::Isometry3d::Identity());
    frames[1].rotate(Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()));
  }
  Eigen::Isometry3d toolFrame(const manip::JointVector& q) const override {
    std::vector<Eigen::Isometry3d> frames;
    linkFrames(q, frames);
    return frames[1] * tool_;
  }
  const Eigen::Isometry3d& toolOffset() const override { return tool_; }

 private:
  double length_;
  std::vector<manip::JointInfo> joints_;
  std::vector<manip::LinkInfo> links_;
  std::vector<std::pair<int, int>> pairs_;
  Eigen::Isometry3d tool_ = Eigen::Isometry3d::Identity();
};

class TestIk : public manip::IkSolver {
 public:
  explicit TestIk(manip::PluginContext& context) {
    if (!context.arm) throw manip::Error("test_ik needs an arm model");
  }
  void solve(const manip::PlanarPose&, manip::IkSolutions& out) const override {
    out.count = 0;
    out.failure = manip::IkFailure::too_far;
  }
};

class TestWorld : public manip::CollisionWorld {
 public:
  explicit TestWorld(manip::PluginContext&) {}
  void addObject(const manip::ObjectSpec&) override {}
  void moveObject(const std::string&, const manip::PlanarPose&) override {}
  void removeObject(const std::string&) override {}
  void setObjectMode(const std::string&, manip::ObjectMode, const manip::JointVector&) override {}
  manip::PlanarPose objectPose(const std::string&, const manip::JointVector&) const override {
    return {};
  }
  bool inCollision(const manip::JointVector&) const override { return false; }
  std::optional<manip::Contact> explain(const manip::JointVector&) const override { return {}; }
  std::unique_ptr<manip::CollisionWorld> clone() const override {
    return std::make_unique<TestWorld>(*this);
  }
};

class TestPlanner : public manip::Planner {
 public:
  explicit TestPlanner(manip::PluginContext& context) {
    if (context.params.flag("fail", false)) throw manip::Error("test_planner was asked to fail");
  }
  manip::PlanningResult plan(const manip::PlanningProblem&) override { return {}; }
};

}  // namespace

#if defined(TEST_PLUGIN_ARM)
MANIP_PLUGIN(manip::ArmModel, "test_arm", TestArm)
#elif defined(TEST_PLUGIN_IK)
MANIP_PLUGIN(manip::IkSolver, "test_ik", TestIk)
#elif defined(TEST_PLUGIN_WORLD)
MANIP_PLUGIN(manip::CollisionWorld, "test_world", TestWorld)
#elif defined(TEST_PLUGIN_PLANNER)
MANIP_PLUGIN(manip::Planner, "test_planner", TestPlanner)
#elif defined(TEST_PLUGIN_OLD_API)
// Written by hand, as a plugin built against another framework version would look.
[[gnu::used,
  gnu::section(MANIP_PLUGIN_SECTION)]] constinit const manip::PluginManifest manip_plugin_manifest =
    manip::makePluginManifest(manip::kPluginApiVersion + 41, manip::Planner::kRole,
                              "old_api_planner");
extern "C" BOOST_SYMBOL_EXPORT const manip::PluginDescriptor MANIP_PLUGIN_DESCRIPTOR_SYMBOL;
extern "C" BOOST_SYMBOL_EXPORT const manip::PluginDescriptor MANIP_PLUGIN_DESCRIPTOR_SYMBOL = {
    manip::kPluginApiVersion + 41, manip::Planner::kRole, "old_api_planner",
    [](manip::PluginContext& c) -> manip::Plugin* { return new TestPlanner(c); }};
#elif defined(TEST_PLUGIN_NOT_A_PLUGIN)
extern "C" BOOST_SYMBOL_EXPORT int not_a_plugin_answer() { return 42; }
#elif defined(TEST_PLUGIN_BEFORE_MANIFESTS)
// A plugin as MANIP_PLUGIN made them before manifests: a descriptor and nothing else.
extern "C" BOOST_SYMBOL_EXPORT const manip::PluginDescriptor MANIP_PLUGIN_DESCRIPTOR_SYMBOL;
extern "C" BOOST_SYMBOL_EXPORT const manip::PluginDescriptor MANIP_PLUGIN_DESCRIPTOR_SYMBOL = {
    7, manip::Planner::kRole, "before_manifests_planner",
    [](manip::PluginContext& c) -> manip::Plugin* { return new TestPlanner(c); }};
#else
#error "define one TEST_PLUGIN_* to choose the plugin"
#endif
