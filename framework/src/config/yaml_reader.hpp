// The one way the framework reads YAML: the robot config, scene files and plugin parameters all
// go through a YamlReader, so a wrong value gets the same words and the same
// "file:line:column: " prefix wherever it is. `what` names the value the way a message should
// ("object 'cup' radius", "arm_model 'urdf_arm': 'length'"); the reader appends the complaint.
#pragma once

#include <yaml-cpp/yaml.h>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace manip {

class YamlReader {
 public:
  // Limits on what load() accepts. Nothing the framework reads comes near them; they are there so
  // that a hostile or broken file is an error instead of a crash, a hang or all the memory.
  static constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{16} << 20;
  static constexpr int kMaxDepth = 64;  // mappings and lists inside each other
  // Extra nodes that aliases add when they are expanded (a tree walk visits an aliased node once
  // per alias); "billion laughs" files expand exponentially.
  static constexpr std::size_t kMaxAliasedNodes = 1'000'000;

  explicit YamlReader(std::string file);
  const std::string& file() const { return file_; }

  // The first document of the file. Besides parse errors it refuses files over kMaxFileBytes,
  // recursive aliases (yaml-cpp makes `&a [*a]` a node that contains itself, which every
  // recursive walk follows forever), nesting deeper than kMaxDepth (counting what aliases bring
  // in), alias expansion beyond kMaxAliasedNodes, and duplicate keys (yaml-cpp keeps the last).
  YAML::Node load() const;
  // The same for `text`, read from somewhere else than the file (the file names it in messages).
  YAML::Node parse(const std::string& text) const;

  // "file:line:column: " for `node`, or "file: " for a node that was not read from the file.
  std::string where(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const;
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& what) const;

  void requireMap(const YAML::Node& node, const std::string& what) const;
  // Requires a mapping whose keys are all in `known`; the message lists them.
  void rejectUnknownKeys(const YAML::Node& map, const std::set<std::string>& known,
                         const std::string& what) const;
  // The first key of `map` that is not in `known` (none for anything but a mapping), for
  // callers that word the message themselves.
  static std::optional<YAML::Node> unknownKey(const YAML::Node& map,
                                              const std::set<std::string>& known);
  // "a, b, c", as unknown-key messages list the keys that would have been accepted.
  static std::string listOf(const std::set<std::string>& keys);
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& what) const;

  double number(const YAML::Node& node, const std::string& what) const;  // finite
  double positive(const YAML::Node& node, const std::string& what) const;
  // `count` < 0 accepts any length.
  std::vector<double> numbers(const YAML::Node& node, const std::string& what,
                              int count = -1) const;
  int integer(const YAML::Node& node, const std::string& what) const;
  bool flag(const YAML::Node& node, const std::string& what) const;
  std::string string(const YAML::Node& node, const std::string& what) const;  // may be empty
  std::string text(const YAML::Node& node, const std::string& what) const;    // non-empty

  // `path` made absolute against the folder of the file, so a file means the same wherever the
  // program was started.
  std::string resolvePath(const std::string& path) const;

 private:
  template <typename T>
  T scalar(const YAML::Node& node, const std::string& what, const char* must_be) const;

  std::string file_;
};

}  // namespace manip
