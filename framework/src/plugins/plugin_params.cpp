#include "manip/plugin_params.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "config/yaml_reader.hpp"

namespace manip {
namespace {

// How messages name a parameter: "arm_model 'urdf_arm': 'length'".
std::string about(const std::string& owner, const std::string& key) {
  return owner + ": '" + key + "'";
}

}  // namespace

std::string shownNumber(double value) {
  char text[32];
  if (value == std::floor(value) && std::abs(value) < 1e15)
    std::snprintf(text, sizeof text, "%.0f", value);
  else
    std::snprintf(text, sizeof text, "%g", value);
  return text;
}

PluginParams::PluginParams(YAML::Node node, std::string file, std::string owner,
                           std::set<std::string> ignored_keys)
    : node_(std::move(node)),
      file_(std::move(file)),
      owner_(std::move(owner)),
      used_(std::move(ignored_keys)) {}

YAML::Node PluginParams::lookup(const std::string& key) {
  used_.insert(key);
  if (!node_.IsMap()) return YAML::Node();
  return node_[key];
}

void PluginParams::fail(const std::string& key, const std::string& what) const {
  // Marks, not nodes: assigning one YAML::Node to another overwrites the first one's content.
  YAML::Mark mark = node_.Mark();
  if (node_.IsMap())
    for (const auto& entry : node_)
      if (entry.first.Scalar() == key) mark = entry.first.Mark();
  YamlReader(file_).fail(mark, owner_ + ": " + what);
}

void PluginParams::requireRange(const std::string& key, double value, double low, double high,
                                const std::string& unit, const std::string& why) const {
  if (value >= low && value <= high) return;
  const std::string range =
      low == 0.0 ? "must not be negative or more than " + shownNumber(high)
                 : "must be at least " + shownNumber(low) + " and at most " + shownNumber(high);
  fail(key, "'" + key + "' " + range + unit + " (got " + shownNumber(value) + ")" +
                (why.empty() ? "" : ": " + why));
}

double PluginParams::number(const std::string& key, double fallback) {
  const YAML::Node value = lookup(key);
  return value ? YamlReader(file_).number(value, about(owner_, key)) : fallback;
}

double PluginParams::requiredNumber(const std::string& key) {
  if (!lookup(key)) fail(key, "missing required parameter '" + key + "'");
  return number(key, 0.0);
}

int PluginParams::integer(const std::string& key, int fallback) {
  const YAML::Node value = lookup(key);
  return value ? YamlReader(file_).integer(value, about(owner_, key)) : fallback;
}

bool PluginParams::flag(const std::string& key, bool fallback) {
  const YAML::Node value = lookup(key);
  return value ? YamlReader(file_).flag(value, about(owner_, key)) : fallback;
}

std::string PluginParams::text(const std::string& key, const std::string& fallback) {
  const YAML::Node value = lookup(key);
  return value ? YamlReader(file_).string(value, about(owner_, key)) : fallback;
}

std::vector<double> PluginParams::numbers(const std::string& key,
                                          const std::vector<double>& fallback) {
  const YAML::Node value = lookup(key);
  return value ? YamlReader(file_).numbers(value, about(owner_, key)) : fallback;
}

YAML::Node PluginParams::node(const std::string& key) { return lookup(key); }

void PluginParams::rejectUnknown() const {
  if (const auto key = YamlReader::unknownKey(node_, used_))
    YamlReader(file_).fail(*key, owner_ + ": unknown parameter '" + key->Scalar() +
                                     "' (known: " + YamlReader::listOf(used_) + ")");
}

std::string PluginParams::resolvePath(const std::string& path) const {
  return YamlReader(file_).resolvePath(path);
}

}  // namespace manip
