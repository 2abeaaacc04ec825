// The plugin loader: finding plugins by name, and every way a load can go wrong.
#include <elf.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <set>

#include "manip/arm_model.hpp"
#include "manip/planner.hpp"
#include "manip/plugin_loader.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

std::string testPluginDir() { return (test::binaryDir() / "test_plugins").string(); }

struct Fixture : ::testing::Test {
  PluginParams params{YAML::Load("{length: 2.0}"), "inline.yaml", "arm_model"};
  PluginContext context{params};
  PluginLoader loader;
};

TEST_F(Fixture, SearchOrderStartsWithGivenPathsThenEnvironment) {
  const PluginLoader with_extra({"/first"});
  ASSERT_GE(with_extra.searchPaths().size(), 3u);
  EXPECT_EQ(with_extra.searchPaths()[0], "/first");
  EXPECT_EQ(with_extra.searchPaths()[1], testPluginDir());
}

TEST_F(Fixture, FindsPluginByNameAndPassesItsParameters) {
  auto arm = loader.create<ArmModel>("test_arm", context);
  ASSERT_NE(arm, nullptr);
  EXPECT_EQ(arm->dof(), 1);
  EXPECT_EQ(arm->joints()[0].name, "j1");
}

TEST_F(Fixture, ScanListsEveryPluginWithRoleAndVersion) {
  const PluginScan scan = loader.scan();
  bool found_arm = false, found_old = false;
  for (const auto& p : scan.plugins) {
    if (p.name == "test_arm")
      found_arm = p.role == "arm_model" && p.api_version == kPluginApiVersion;
    if (p.name == "old_api_planner") found_old = p.api_version != kPluginApiVersion;
  }
  EXPECT_TRUE(found_arm);
  EXPECT_TRUE(found_old);
  EXPECT_THAT(scan.not_plugins, ::testing::Contains(HasSubstr("not_a_plugin")));
  EXPECT_THAT(scan.not_plugins, ::testing::Contains(HasSubstr("before_manifests")));
}

TEST_F(Fixture, UnknownNameListsSearchedPathsAndPluginsOfThatRole) {
  try {
    loader.create<Planner>("rrt_conect", context);
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no planner plugin named 'rrt_conect'"));
    EXPECT_THAT(e.what(), HasSubstr(testPluginDir()));
    EXPECT_THAT(e.what(), HasSubstr("test_planner"));
    EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("test_arm")));
  }
}

TEST_F(Fixture, RightNameWrongRoleIsExplained) {
  try {
    loader.create<Planner>("test_arm", context);
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("plugin 'test_arm' has role 'arm_model', not 'planner'"));
  }
}

TEST_F(Fixture, ApiVersionMismatchIsRefused) {
  try {
    loader.create<Planner>("old_api_planner", context);
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("built for plugin API version " +
                                    std::to_string(kPluginApiVersion + 41)));
    EXPECT_THAT(e.what(), HasSubstr("rebuild the plugin"));
  }
}

TEST_F(Fixture, MissingLibraryFile) {
  try {
    loader.create<Planner>("/nonexistent/libmanip_plugin_nothing.so", context);
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("plugin library not found: /nonexistent/libmanip_plugin_nothing.so"));
  }
}

TEST_F(Fixture, LibraryThatIsNotAPlugin) {
  const std::string path = testPluginDir() + "/libmanip_plugin_test_not_a_plugin.so";
  try {
    loader.create<Planner>(path, context);
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not a manip plugin"));
  }
}

TEST_F(Fixture, FileThatIsNotALibrary) {
  test::TempDir dir;
  const std::string path = dir.write("libbroken.so", "this is text, not ELF");
  try {
    PluginLoader::inspect(path);
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + " is not a shared library"));
  }
}

TEST_F(Fixture, APluginBuiltBeforeManifestsIsNotListedAndNamedIsRefused) {
  const PluginScan scan = loader.scan();
  for (const auto& p : scan.plugins) EXPECT_NE(p.name, "before_manifests_planner");
  const std::string path = testPluginDir() + "/libmanip_plugin_test_before_manifests.so";
  try {
    loader.create<Planner>(path, context);
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("must be rebuilt"));
  }
}

// Which of the test plugins this process has mapped, from the kernel's own list.
std::vector<std::string> mappedTestPlugins() {
  std::ifstream maps("/proc/self/maps");
  std::set<std::string> found;
  for (std::string line; std::getline(maps, line);)
    if (const auto at = line.find("libmanip_plugin_test_"); at != std::string::npos)
      found.insert(line.substr(at));
  return {found.begin(), found.end()};
}

TEST_F(Fixture, ListingTheFoldersLoadsNoLibraryAndCreatingLoadsOnlyTheOneNamed) {
  ASSERT_TRUE(mappedTestPlugins().empty());
  const PluginScan scan = loader.scan();
  EXPECT_GE(scan.plugins.size(), 5u);
  EXPECT_TRUE(mappedTestPlugins().empty());
  auto arm = loader.create<ArmModel>("test_arm", context);
  EXPECT_EQ(mappedTestPlugins(), std::vector<std::string>{"libmanip_plugin_test_arm.so"});
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(Fixture, ALibraryCutShortInAFolderIsListedAsNotAPluginAndNamedIsRefused) {
  test::TempDir dir;
  const std::string whole = readFile(testPluginDir() + "/libmanip_plugin_test_arm.so");
  ASSERT_GT(whole.size(), 4096u);
  const std::string cut = dir.write("libmanip_plugin_cut.so", whole.substr(0, whole.size() / 2));
  const PluginLoader with_cut({dir.path().string()});
  const PluginScan scan = with_cut.scan();
  EXPECT_THAT(scan.not_plugins, ::testing::Contains(cut));
  EXPECT_NE(with_cut.create<ArmModel>("test_arm", context), nullptr);
  try {
    with_cut.create<ArmModel>(cut, context);
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr(cut + " is cut short"));
  }
}

// A whole section table but a loadable segment reaching past the end of the file: the manifest
// reads, and loading would map pages the file does not have.
TEST_F(Fixture, ALibraryWhoseSegmentsPassItsEndIsNotLoaded) {
  test::TempDir dir;
  std::string bytes = readFile(testPluginDir() + "/libmanip_plugin_test_arm.so");
  Elf64_Ehdr header;
  ASSERT_GT(bytes.size(), sizeof header);
  std::memcpy(&header, bytes.data(), sizeof header);
  bool grown = false;
  for (int i = 0; i < header.e_phnum && !grown; ++i) {
    Elf64_Phdr segment;
    const std::size_t at = header.e_phoff + std::size_t(i) * header.e_phentsize;
    std::memcpy(&segment, bytes.data() + at, sizeof segment);
    if (segment.p_type != PT_LOAD) continue;
    segment.p_filesz += 1 << 20;
    segment.p_memsz += 1 << 20;
    std::memcpy(bytes.data() + at, &segment, sizeof segment);
    grown = true;
  }
  ASSERT_TRUE(grown);
  const std::string path = dir.write("libmanip_plugin_long_segment.so", bytes);
  EXPECT_EQ(PluginLoader::inspect(path).name, "test_arm");
  try {
    loader.create<ArmModel>(path, context);
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + " is cut short"));
  }
}

TEST_F(Fixture, UnknownParameterIsRejectedWithLine) {
  PluginParams typo(YAML::Load("plugin: test_arm\nlenght: 2.0\n"), "robot.yaml",
                    "arm_model 'test_arm'", {"plugin"});
  PluginContext typo_context{typo};
  try {
    loader.create<ArmModel>("test_arm", typo_context);
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("robot.yaml:2:1: arm_model 'test_arm': unknown parameter 'lenght'"));
  }
}

TEST_F(Fixture, LibraryIsLoadedOncePerProcess) {
  auto first = loader.create<ArmModel>("test_arm", context);
  auto second = loader.create<ArmModel>("test_arm", context);
  // Same library image: the vtables of both objects are the same address.
  EXPECT_EQ(*reinterpret_cast<void**>(first.get()), *reinterpret_cast<void**>(second.get()));
}

// An object created by a plugin that is destroyed during static destruction, after everything
// else in the process; this would crash if the library were unloaded first.
std::unique_ptr<ArmModel>& longLived() {
  static std::unique_ptr<ArmModel> arm;
  return arm;
}

TEST_F(Fixture, PluginObjectMayOutliveTheLoader) {
  {
    PluginLoader short_lived;
    longLived() = short_lived.create<ArmModel>("test_arm", context);
  }
  EXPECT_EQ(longLived()->dof(), 1);
}

}  // namespace
}  // namespace manip
