// A plugin's own parameters: the YAML mapping of its role entry, read by name.
//
// Each getter marks its key as used; after the factory returns, the loader calls
// rejectUnknown(), so a misspelt key is an error with file:line:column, never ignored.
#pragma once

#include <yaml-cpp/yaml.h>
#include <set>
#include <string>
#include <vector>

#include "manip/types.hpp"

namespace manip {

class MANIP_API PluginParams {
 public:
  // `node` is the role's mapping; `file` names the config for messages; `ignored_keys` are
  // keys the framework itself reads (such as `plugin`).
  PluginParams(YAML::Node node, std::string file, std::string owner,
               std::set<std::string> ignored_keys = {});

  double number(const std::string& key, double fallback);
  double requiredNumber(const std::string& key);
  int integer(const std::string& key, int fallback);
  bool flag(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback);
  // A sub-mapping or sequence for structured parameters; null when absent.
  YAML::Node node(const std::string& key);

  // A ConfigError that points at `key` (or at the whole entry if absent).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // Fails at `key` unless low <= value <= high, saying the range, the value and why: a bound
  // keeps a run finishing in reasonable time and memory. `unit` follows the upper bound as
  // written (" m"); a low of 0 reads "must not be negative or more than HIGH".
  void requireRange(const std::string& key, double value, double low, double high,
                    const std::string& unit = "", const std::string& why = "") const;
  // Throws for the first key no getter asked for.
  void rejectUnknown() const;

  const std::string& file() const { return file_; }
  // Resolves a path relative to the config file's folder.
  std::string resolvePath(const std::string& path) const;

 private:
  YAML::Node lookup(const std::string& key);

  YAML::Node node_;
  std::string file_;
  std::string owner_;
  std::set<std::string> used_;
};

// A number as messages show it: whole numbers in full ("1000000", not "1e+06").
std::string shownNumber(double value);
// "file:line:column: " for a node (yaml-cpp counts from zero; people count from one).
std::string where(const std::string& file, const YAML::Node& node);
[[noreturn]] void failAt(const std::string& file, const YAML::Node& node, const std::string& what);

}  // namespace manip
