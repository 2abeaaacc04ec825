// The replay viewer's 3D view in a real browser: headless Chromium loads a `manip run --record`
// replay of the six-axis arm, which opens in 3D, and the page says how many link meshes it drew
// and where its tool marker (a child of the last link's mesh group) ended up in the world. That
// position must be the forward kinematics of the replay's own numbers: the last frame's pose of
// the last link composed with the replay's tool offset, computed here with Eigen, and the
// ArmModel's toolFrame at the frame's joints. A planar replay still opens in the top view, shows
// in 3D on request, and falls back to the top view, saying why, when three.js cannot be loaded.
// The page is the source tree's apps/viewer, opened from disk as scripts/view-replay.sh opens
// it. A screenshot of the six-axis arm is saved as build/viewer_3d_screenshot.png.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "test_support.hpp"

namespace manip {
namespace {

const char* kChromium =
    "chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking";

// The address of the viewer on the replay.json of `dir`, as scripts/view-replay.sh gives it
// (it writes the replay as a script beside it, which the page loads from disk).
std::string pageUrl(const test::TempDir& dir, const std::string& query) {
  auto url =
      test::runCommand((test::sourceDir() / "scripts/view-replay.sh").string() + " --print " +
                       (dir.path() / "replay.json").string() + " '" + query + "'");
  EXPECT_EQ(url.status, 0) << url.output;
  while (!url.output.empty() && std::isspace(static_cast<unsigned char>(url.output.back())))
    url.output.pop_back();
  return url.output;
}

std::string dumpDom(const test::TempDir& dir, const std::string& query) {
  const auto page = test::runCommand(std::string(kChromium) + " --dump-dom '" +
                                     pageUrl(dir, query) + "' 2>/dev/null");
  EXPECT_EQ(page.status, 0);
  return page.output;
}

// The value of attribute `name` on the element with id `id`, or "" when there is none.
std::string attribute(const std::string& dom, const std::string& id, const std::string& name) {
  const std::regex tag("<[a-z]+ id=\"" + id + "\"[^>]*>");
  std::smatch found;
  if (!std::regex_search(dom, found, tag)) return "";
  const std::string element = found.str();
  const std::regex value(" " + name + "=\"([^\"]*)\"");
  return std::regex_search(element, found, value) ? found[1].str() : "";
}

std::string viewOf(const std::string& dom) {
  const std::regex body("<body[^>]* data-view=\"([a-z0-9]+)\"");
  std::smatch found;
  return std::regex_search(dom, found, body) ? found[1].str() : "(none)";
}

Eigen::Vector3d drawnTool(const std::string& dom) {
  std::istringstream in(attribute(dom, "scene3d", "data-tool"));
  Eigen::Vector3d p = Eigen::Vector3d::Constant(std::nan(""));
  in >> p.x() >> p.y() >> p.z();
  return p;
}

// [x, y, z, qx, qy, qz, qw] as the replay format documents it.
Eigen::Isometry3d poseOf(const nlohmann::json& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  t.linear() = Eigen::Quaterniond(pose[6].get<double>(), pose[3], pose[4], pose[5])
                   .normalized()
                   .toRotationMatrix();
  return t;
}

int bodyCount(const nlohmann::json& replay) {
  int bodies = 0;
  for (const auto& link : replay["links"]) bodies += static_cast<int>(link["bodies"].size());
  return bodies;
}

// The tool position the replay's numbers give at its last frame.
Eigen::Vector3d replayTool(const nlohmann::json& replay) {
  const auto& last = replay["frames"].back();
  return (poseOf(last["links3d"].back()) * poseOf(replay["tool_offset"])).translation();
}

// A replay of `manip run SCENE --config CONFIG --record`; null (and a failure) when it fails.
nlohmann::json record(const test::TempDir& dir, const std::string& scene,
                      const std::string& config) {
  const std::string file = (dir.path() / "replay.json").string();
  const auto run =
      test::runCommand((test::binaryDir() / "bin/manip").string() + " run " + scene + " --config " +
                       (test::sourceDir() / config).string() + " --record " + file + " 2>&1");
  EXPECT_EQ(run.status, 0) << run.output;
  if (run.status != 0) return nullptr;
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TEST(Viewer3d, DrawsTheSixAxisArmWhereItsLinkPosesPutIt) {
  ASSERT_EQ(test::runCommand("command -v chromium").status, 0)
      << "chromium is missing: run scripts/install-deps.sh";
  ASSERT_TRUE(std::filesystem::exists("/usr/share/javascript/three/build/three.min.js"))
      << "three.js is missing: apt install libjs-three (scripts/install-deps.sh)";
  test::TempDir dir;
  const std::string scene = (dir.path() / "scene.yaml").string();
  std::ofstream(scene) << "arm: [0, 0, 0, 0, 0, 0]\n"
                          "objects:\n"
                          "  - { name: crate, shape: box, size: [0.06, 0.06, 0.06], "
                          "position: [0.45, 0.25] }\n"
                          "  - { name: blue1, shape: cylinder, radius: 0.0185, height: 0.03, "
                          "position: [0.35, -0.30] }\n"
                          "request: { type: rest, rest_state: [0.5, -1.2, 1.0, -1.0, 0.3, 0.0] }\n";
  const nlohmann::json replay = record(dir, scene, "config/six_axis_sim.yaml");
  ASSERT_FALSE(replay.is_null());
  ASSERT_EQ(replay.value("spatial", false), true);
  ASSERT_GE(replay["frames"].size(), 2u);
  const auto& last = replay["frames"].back();
  ASSERT_EQ(last["links3d"].size(), replay["links"].size());

  // No ?view: a spatial arm opens in 3D.
  const std::string dom = dumpDom(dir, "time=end");
  EXPECT_THAT(dom, ::testing::HasSubstr("data-loaded=\"true\""));
  EXPECT_EQ(viewOf(dom), "3d");
  EXPECT_THAT(dom, ::testing::HasSubstr("<div id=\"note\"></div>"));  // three.js was found
  EXPECT_EQ(attribute(dom, "scene3d", "data-link-meshes"), std::to_string(bodyCount(replay)));
  EXPECT_EQ(bodyCount(replay), 7);  // one cylinder per link of the six-axis arm's URDF
  EXPECT_EQ(attribute(dom, "scene3d", "data-objects"), "2");

  // Where the page drew the tool: the replay's last link pose and tool offset, as computed
  // here; the same as the frame's own tool pose and as the arm's forward kinematics (to the
  // rounding of the replay's 3D numbers, 0.1 um and 1e-8).
  const Eigen::Vector3d drawn = drawnTool(dom);
  const Eigen::Vector3d expected = replayTool(replay);
  EXPECT_LT((drawn - expected).norm(), 1e-5) << drawn.transpose() << " vs " << expected.transpose();
  EXPECT_LT((poseOf(last["tool3d"]).translation() - expected).norm(), 1e-6);
  const auto arm = test::loadArm((test::sourceDir() / "robots/six_axis/six_axis.urdf").string(),
                                 "base_link", "tool0");
  JointVector q(arm->dof());
  for (int j = 0; j < q.size(); ++j) q[j] = last["q"][j];
  EXPECT_LT((arm->toolFrame(q).translation() - expected).norm(), 1e-6);
  // And the arm did go to the rest state: the tool is up in the air, not at its q = 0 pose.
  const std::vector<double> rest = {0.5, -1.2, 1.0, -1.0, 0.3, 0.0};
  for (int j = 0; j < q.size(); ++j) EXPECT_NEAR(q[j], rest[j], 0.02) << "joint " << j;
  EXPECT_GT(drawn.z(), 0.3);

  // The event's tool path in 3D, from the start pose to the rest pose.
  const auto& path = replay["events"].back()["paths"].at(0)["points3d"];
  ASSERT_GE(path.size(), 2u);
  EXPECT_LT((poseOf(replay["frames"][0]["tool3d"]).translation() -
             Eigen::Vector3d(path[0][0], path[0][1], path[0][2]))
                .norm(),
            1e-6);

  const std::string screenshot = (test::binaryDir() / "viewer_3d_screenshot.png").string();
  std::filesystem::remove(screenshot);
  const auto shot = test::runCommand(std::string(kChromium) +
                                     " --window-size=1000,800 --screenshot=" + screenshot + " '" +
                                     pageUrl(dir, "time=end") + "' 2>/dev/null");
  EXPECT_EQ(shot.status, 0);
  EXPECT_GT(std::filesystem::file_size(screenshot), 10000u);
}

TEST(Viewer3d, APlanarReplayOpensFromAboveAndShowsIn3dOnRequest) {
  ASSERT_EQ(test::runCommand("command -v chromium").status, 0)
      << "chromium is missing: run scripts/install-deps.sh";
  test::TempDir dir;
  const nlohmann::json replay =
      record(dir, (test::sourceDir() / "config/scenes/move_to_centre.yaml").string(),
             "config/handeye_sim.yaml");
  ASSERT_FALSE(replay.is_null());
  ASSERT_EQ(replay.value("spatial", true), false);

  const std::string top = dumpDom(dir, "time=end");
  EXPECT_EQ(viewOf(top), "top");
  EXPECT_THAT(top, ::testing::HasSubstr("data-name=\"blue1\""));  // the top view's pieces
  EXPECT_EQ(attribute(top, "scene3d", "data-link-meshes"), "");   // no 3D scene was made

  const std::string shown = dumpDom(dir, "time=end&view=3d");
  EXPECT_EQ(viewOf(shown), "3d");
  EXPECT_EQ(attribute(shown, "scene3d", "data-link-meshes"), std::to_string(bodyCount(replay)));
  EXPECT_EQ(attribute(shown, "scene3d", "data-objects"),
            std::to_string(replay["frames"].back()["objects"].size()));
  const Eigen::Vector3d expected = replayTool(replay);
  EXPECT_LT((drawnTool(shown) - expected).norm(), 1e-5);
  EXPECT_LT((poseOf(replay["frames"].back()["tool3d"]).translation() - expected).norm(), 1e-6);

  // three.js where there is none: the top view, and a note saying what is missing.
  const std::string missing = dumpDom(dir, "time=end&view=3d&three=/nonexistent/three");
  EXPECT_EQ(viewOf(missing), "top");
  EXPECT_THAT(missing, ::testing::HasSubstr("The 3D view needs three.js"));
  EXPECT_THAT(missing, ::testing::HasSubstr("data-name=\"blue1\""));
}

}  // namespace
}  // namespace manip
