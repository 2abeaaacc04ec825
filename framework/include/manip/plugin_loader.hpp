// Finds plugin libraries and creates plugin instances from them.
//
// Search order: the paths given (a config's `plugin_paths`), then MANIP_PLUGIN_PATH (':'
// separated), then the build tree's plugin folder (only for the build tree's libmanip), then
// <prefix>/lib/manip/plugins next to the installed libmanip. The first match wins.
//
// Folders are listed once per process (a library copied into one later is seen by the next
// process). Listing reads each library's manifest from its file and loads none of them: only
// the plugins a config names are loaded, after a check that their file is whole. Libraries are
// loaded once per process and never unloaded: an object a plugin created can then outlive
// everything else (a static, a leaked handle) without its code disappearing.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

class MANIP_API PluginError : public Error {
 public:
  using Error::Error;
  ~PluginError() override;
};

struct PluginRecord {
  std::string role;
  std::string name;
  int api_version = 0;
  std::string library;  // absolute path
};

struct PluginScan {
  std::vector<PluginRecord> plugins;
  std::vector<std::string> not_plugins;  // libraries in the folders without a manifest
};

class MANIP_API PluginLoader {
 public:
  explicit PluginLoader(std::vector<std::string> extra_paths = {});

  const std::vector<std::string>& searchPaths() const { return search_paths_; }
  PluginScan scan() const;

  // Creates the plugin `name` (or the library at a path, if `name` contains '/' or ends in
  // ".so") for `role`. Throws PluginError saying what was searched and what was found.
  std::unique_ptr<Plugin> create(const std::string& role, const std::string& name,
                                 PluginContext& context) const;

  template <typename Role>
  std::unique_ptr<Role> create(const std::string& name, PluginContext& context) const {
    return std::unique_ptr<Role>(static_cast<Role*>(create(Role::kRole, name, context).release()));
  }

  // The manifest of one library file, read without loading it; throws if it is not a plugin.
  static PluginRecord inspect(const std::string& library);

 private:
  std::vector<std::string> search_paths_;
};

// The roles in the order a Robot creates them.
const std::vector<std::string>& pluginRoles();

}  // namespace manip
