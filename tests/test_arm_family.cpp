// Arms the planners were not tuned for: seeded random planar 3R arms (tests/support/
// arm_family.hpp), each set up by a generated URDF and config alone, on the benchmark suite
// fitted to its reach. The reference planner (tests/reference) judges which scenes can be
// solved; the product must solve those, and every answer it gives must pass the independent
// re-check (check::recheckResult) and end within the placement tolerance of the target. The
// whole family runs in the manip-arm-family benchmark; this runs a few arms.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "family_run.hpp"

namespace manip {
namespace {

namespace fs = std::filesystem;

// Scenes of the arms below that the reference solves and the product does not yet (issue
// "Any planar arm by config alone"). Listed so that the test guards everything else; a scene
// here that the product now solves fails the test too, so the list can only shrink.
// Arm 4 (links 285 / 176 mm, wrist +-110 deg): the reference turns the bracket in place
// wherever it likes; the product's plane search turns in place (the constraint's pivots) only
// where an arc leaves the reach or limits, and finds no carry into the centre square
// (docs/results.md).
// square0 left this list when the lattice gained pivots.
const std::map<unsigned, std::set<std::string>> kKnownMisses = {{4u, {"square4"}}};

class ArmFamily : public ::testing::TestWithParam<unsigned> {};

TEST_P(ArmFamily, SolvesWhatTheReferenceSolvesAndEveryAnswerRechecks) {
  const unsigned seed = GetParam();
  const fs::path dir =
      fs::temp_directory_path() /
      ("manip-test-arm-family-" + std::to_string(::getpid()) + "-" + std::to_string(seed));
  test::FamilyOptions options;
  options.reference_time = 10.0;
  options.product_time = 10.0;
  // A sample of the suite: corners and centre of an empty board, a board half full, a crowded
  // one. The benchmark runs every scene.
  const auto scenes = test::suiteMoveScenes(
      test::sourceDir() / "benchmarks/scenarios",
      {"square0", "square4", "square8", "game_move3", "game_move6", "crowded_side"});
  ASSERT_EQ(scenes.size(), 6u);
  const test::ArmOutcome outcome = test::runFamilyArm(seed, dir, scenes, options);
  fs::remove_all(dir);
  SCOPED_TRACE(outcome.arm);
  const auto known = kKnownMisses.find(seed);
  const std::set<std::string> expected_misses =
      known == kKnownMisses.end() ? std::set<std::string>{} : known->second;
  int solvable = 0;
  for (const test::SceneOutcome& s : outcome.scenes) {
    SCOPED_TRACE(s.scene);
    for (const std::string& problem : s.problems) ADD_FAILURE() << "re-check: " << problem;
    if (!s.reference_solved) continue;
    ++solvable;
    const bool solved = s.product_solved && s.problems.empty();
    if (expected_misses.contains(s.scene))
      EXPECT_FALSE(solved) << "now solved: take it off kKnownMisses";
    else
      EXPECT_TRUE(solved) << s.product_message;
  }
  // The reference must find something, or the arm tests nothing.
  EXPECT_GE(solvable, 2);
}

// Four arms of the family (each seed is one whose ring holds the board): long links with a
// tight elbow, a short upper arm with a tight wrist, a long upper arm with a tight wrist, and
// one in between.
INSTANTIATE_TEST_SUITE_P(Seeds, ArmFamily, ::testing::Values(1u, 3u, 4u, 10u),
                         [](const auto& info) { return "arm" + std::to_string(info.param); });

}  // namespace
}  // namespace manip
