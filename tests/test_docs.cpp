// Keeps docs/formats.md in step with the code: every ```yaml example in it is a complete file
// that loads (robot configs with all their plugins, scene files with their requests), and the
// examples that show a shipped file show it as it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "manip/camera.hpp"
#include "manip/robot.hpp"
#include "manip/scene.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

std::vector<std::string> yamlExamples(const std::string& markdown) {
  std::vector<std::string> blocks;
  const std::string open = "```yaml\n", close = "```";
  for (size_t at = markdown.find(open); at != std::string::npos; at = markdown.find(open, at + 1)) {
    const size_t begin = at + open.size(), end = markdown.find(close, begin);
    blocks.push_back(markdown.substr(begin, end - begin));
  }
  return blocks;
}

TEST(Docs, EveryYamlExampleInFormatsLoads) {
  const auto examples = yamlExamples(test::readFile(test::sourceDir() / "docs/formats.md"));
  ASSERT_GE(examples.size(), 5u);
  // Configs name the robot description relative to their folder, as the shipped ones in
  // config/ do: the examples are written beside a link to robots/.
  const auto work = test::binaryDir() / "docs_examples";
  std::filesystem::create_directories(work / "config");
  std::filesystem::remove(work / "robots");
  std::filesystem::create_directory_symlink(test::sourceDir() / "robots", work / "robots");
  // The default config's camera names its calibration beside it.
  std::filesystem::remove(work / "config/handeye_camera.yaml");
  std::filesystem::create_symlink(test::sourceDir() / "config/handeye_camera.yaml",
                                  work / "config/handeye_camera.yaml");
  int configs = 0, scenes = 0, calibrations = 0;
  for (size_t k = 0; k < examples.size(); ++k) {
    const auto file = work / "config" / ("example" + std::to_string(k) + ".yaml");
    std::ofstream(file) << examples[k];
    SCOPED_TRACE("docs/formats.md yaml example " + std::to_string(k + 1) + ":\n" + examples[k]);
    if (examples[k].find("plugins:") != std::string::npos) {
      EXPECT_NO_THROW(Robot::load(file.string()));
      ++configs;
    } else if (examples[k].find("table_to_image:") != std::string::npos) {
      EXPECT_NO_THROW(CameraCalibration::load(file.string()));
      ++calibrations;
    } else {
      EXPECT_NO_THROW(Scene::load(file.string()));
      ++scenes;
    }
  }
  EXPECT_GE(configs, 2);
  EXPECT_GE(scenes, 2);
  EXPECT_GE(calibrations, 1);
}

TEST(Docs, ExamplesOfShippedFilesShowThemAsTheyAre) {
  const auto examples = yamlExamples(test::readFile(test::sourceDir() / "docs/formats.md"));
  for (const std::string shipped : {"config/handeye_sim.yaml", "config/handeye_camera.yaml",
                                    "config/scenes/move_to_centre.yaml"}) {
    const std::string text = test::readFile(test::sourceDir() / shipped);
    EXPECT_NE(std::find(examples.begin(), examples.end(), text), examples.end())
        << shipped << " is not shown in docs/formats.md as it is";
  }
}

}  // namespace
}  // namespace manip
