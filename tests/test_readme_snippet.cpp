// The README's C++ example, compiled and run exactly as shown: tests/snippets/move_piece.inc
// is the text between the README's snippet markers, and the first test checks they agree.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "manip/grasper.hpp"
#include "test_support.hpp"

namespace {

TEST(ReadmeSnippet, TheReadmeShowsThisExactCode) {
  const std::string readme = manip::test::readFile(manip::test::sourceDir() / "README.md");
  const std::string begin = "<!-- snippet: move_piece -->\n```cpp\n",
                    end = "```\n<!-- end snippet -->";
  const auto from = readme.find(begin), to = readme.find(end);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  const std::string shown = readme.substr(from + begin.size(), to - from - begin.size());
  EXPECT_EQ(shown,
            "#include <manip/grasper.hpp>\n\n" +
                manip::test::readFile(manip::test::sourceDir() / "tests/snippets/move_piece.inc"));
}

TEST(ReadmeSnippet, MovesThePiece) {
  std::filesystem::current_path(manip::test::sourceDir());  // the snippet's paths are relative
#include "snippets/move_piece.inc"
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_FALSE(result.objects.empty());
  EXPECT_EQ(result.objects[0].name, "blue1");
  EXPECT_LT(std::hypot(result.objects[0].pose.x - 0.230, result.objects[0].pose.y + 0.230), 0.010);
}

}  // namespace
