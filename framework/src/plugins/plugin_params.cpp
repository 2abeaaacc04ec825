#include "manip/plugin_params.hpp"

#include <cmath>
#include <filesystem>

namespace manip {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file + ": ";
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": ";
}

void failAt(const std::string& file, const YAML::Node& node, const std::string& what) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) throw ConfigError(file, 0, 0, what);
  throw ConfigError(file, mark.line + 1, mark.column + 1, what);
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
  if (mark.line < 0) throw ConfigError(file_, 0, 0, owner_ + ": " + what);
  throw ConfigError(file_, mark.line + 1, mark.column + 1, owner_ + ": " + what);
}

template <typename T>
T PluginParams::convert(const std::string& key, const YAML::Node& value,
                        const char* type_name) const {
  try {
    if (!value.IsScalar()) throw YAML::Exception(value.Mark(), "");
    return value.as<T>();
  } catch (const YAML::Exception&) {
    failAt(file_, value, owner_ + ": '" + key + "' must be " + type_name);
  }
}

double PluginParams::number(const std::string& key, double fallback) {
  const YAML::Node value = lookup(key);
  if (!value) return fallback;
  const double parsed = convert<double>(key, value, "a number");
  if (!std::isfinite(parsed)) failAt(file_, value, owner_ + ": '" + key + "' must be finite");
  return parsed;
}

double PluginParams::requiredNumber(const std::string& key) {
  if (!lookup(key)) fail(key, "missing required parameter '" + key + "'");
  return number(key, 0.0);
}

int PluginParams::integer(const std::string& key, int fallback) {
  const YAML::Node value = lookup(key);
  return value ? convert<int>(key, value, "an integer") : fallback;
}

bool PluginParams::flag(const std::string& key, bool fallback) {
  const YAML::Node value = lookup(key);
  return value ? convert<bool>(key, value, "true or false") : fallback;
}

std::string PluginParams::text(const std::string& key, const std::string& fallback) {
  const YAML::Node value = lookup(key);
  return value ? convert<std::string>(key, value, "a string") : fallback;
}

std::vector<double> PluginParams::numbers(const std::string& key,
                                          const std::vector<double>& fallback) {
  const YAML::Node value = lookup(key);
  if (!value) return fallback;
  if (!value.IsSequence())
    failAt(file_, value, owner_ + ": '" + key + "' must be a list of numbers");
  std::vector<double> result;
  for (const auto& item : value) result.push_back(convert<double>(key, item, "a number"));
  return result;
}

YAML::Node PluginParams::node(const std::string& key) { return lookup(key); }

void PluginParams::rejectUnknown() const {
  if (!node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (!used_.contains(key)) {
      std::string known;
      for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
      failAt(file_, entry.first,
             owner_ + ": unknown parameter '" + key + "' (known: " + known + ")");
    }
  }
}

std::string PluginParams::resolvePath(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::absolute(std::filesystem::path(file_).parent_path()) / p)
      .lexically_normal()
      .string();
}

}  // namespace manip
