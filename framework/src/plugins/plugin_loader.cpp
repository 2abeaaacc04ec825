#include "manip/plugin_loader.hpp"

#define BOOST_DLL_USE_STD_FS
#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "plugins/plugin_file.hpp"

namespace manip {
namespace fs = std::filesystem;
namespace {

#define MANIP_STRINGIFY2(x) #x
#define MANIP_STRINGIFY(x) MANIP_STRINGIFY2(x)
constexpr const char* kDescriptorSymbol = MANIP_STRINGIFY(MANIP_PLUGIN_DESCRIPTOR_SYMBOL);

// Every library this process opened, by canonical path. Deliberately never destroyed: an
// object created by a plugin may be destroyed during static destruction, after this map would
// otherwise be gone, and its destructor's code must still be mapped.
// Folders are listed once per process too: a Robot creates six plugins, a benchmark many Robots.
struct LibraryCache {
  std::mutex mutex;
  std::map<std::string, boost::dll::shared_library*> libraries;
  std::mutex folders_mutex;
  std::map<std::string, PluginScan> folders;
};
LibraryCache& cache() {
  static auto* instance = new LibraryCache;
  return *instance;
}

boost::dll::shared_library& openLibrary(const std::string& path) {
  LibraryCache& c = cache();
  std::lock_guard lock(c.mutex);
  auto found = c.libraries.find(path);
  if (found != c.libraries.end()) return *found->second;
  boost::dll::fs::error_code error;
  auto* library = new boost::dll::shared_library(path, boost::dll::load_mode::default_mode, error);
  if (error) {
    const std::string message = error.message();
    delete library;
    throw PluginError("cannot load library " + path + ": " + message);
  }
  c.libraries.emplace(path, library);
  return *library;
}

// Loads a library whose manifest has been read: only a config naming the plugin gets here.
const PluginDescriptor& descriptorOf(const PluginRecord& record) {
  plugin_file::checkLoadable(record.library);
  boost::dll::shared_library& library = openLibrary(record.library);
  if (!library.has(kDescriptorSymbol))
    throw PluginError(record.library + " has a manifest but exports no '" +
                      std::string(kDescriptorSymbol) + "' (add a MANIP_PLUGIN line)");
  const auto& descriptor = library.get<const PluginDescriptor>(kDescriptorSymbol);
  const auto same = [](const char* a, const std::string& b) { return a != nullptr && a == b; };
  if (descriptor.api_version != record.api_version || !same(descriptor.role, record.role) ||
      !same(descriptor.name, record.name))
    throw PluginError(record.library + ": its manifest says " + record.role + " '" + record.name +
                      "' but its descriptor disagrees (a library not made by MANIP_PLUGIN)");
  return descriptor;
}

bool looksLikeLibrary(const fs::path& path) {
  std::error_code ec;  // the non-throwing forms throughout: a hostile path is "not found"
  return path.extension() == ".so" && fs::is_regular_file(path, ec);
}

std::vector<std::string> splitPathList(const char* list) {
  std::vector<std::string> parts;
  if (list == nullptr) return parts;
  std::stringstream stream(list);
  std::string part;
  while (std::getline(stream, part, ':'))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

std::vector<std::string> defaultSearchPaths() {
  std::vector<std::string> paths = splitPathList(std::getenv("MANIP_PLUGIN_PATH"));
  const fs::path self_dir = fs::path(boost::dll::this_line_location().string()).parent_path();
#ifdef MANIP_BUILD_LIB_DIR
  std::error_code ec;
  if (fs::equivalent(self_dir, MANIP_BUILD_LIB_DIR, ec)) paths.push_back(MANIP_BUILD_PLUGIN_DIR);
#endif
  paths.push_back((self_dir / "manip" / "plugins").string());
  return paths;
}

}  // namespace

const std::vector<std::string>& pluginRoles() {
  static const std::vector<std::string> roles = {
      "arm_model", "ik_solver", "collision_world", "motion_constraint",
      "planner",   "actuator",  "camera"};
  return roles;
}

PluginLoader::PluginLoader(std::vector<std::string> extra_paths)
    : search_paths_(std::move(extra_paths)) {
  for (auto& path : defaultSearchPaths()) search_paths_.push_back(std::move(path));
}

PluginRecord PluginLoader::inspect(const std::string& library) {
  std::error_code ec;
  const std::string path = fs::weakly_canonical(library, ec).string();
  if (ec) throw PluginError("cannot read plugin library " + library + ": " + ec.message());
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found)
    throw PluginError("plugin library not found: " + path);
  if (ec) throw PluginError("cannot read plugin library " + path + ": " + ec.message());
  if (status.type() != fs::file_type::regular)
    throw PluginError(path + " is not a plugin library: it is " +
                      (status.type() == fs::file_type::directory ? "a folder" : "not a file") +
                      " (a library is a .so file made with MANIP_PLUGIN)");
  return plugin_file::readManifest(path);
}

namespace {

// The manifests of one folder's libraries, in name order, read the first time the process
// asks; none of them is loaded.
const PluginScan& scanFolder(const std::string& folder) {
  LibraryCache& c = cache();
  std::lock_guard lock(c.folders_mutex);
  std::error_code ec;
  const std::string key = fs::weakly_canonical(folder, ec).string();
  if (const auto found = c.folders.find(key); found != c.folders.end()) return found->second;
  PluginScan& listed = c.folders[key];
  std::vector<fs::path> files;
  if (fs::is_directory(key, ec))
    for (const auto& entry : fs::directory_iterator(key, ec))
      if (looksLikeLibrary(entry.path())) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    try {
      listed.plugins.push_back(PluginLoader::inspect(file.string()));
    } catch (const PluginError&) {
      listed.not_plugins.push_back(fs::weakly_canonical(file, ec).string());
    }
  }
  return listed;
}

}  // namespace

PluginScan PluginLoader::scan() const {
  PluginScan result;
  std::set<std::string> visited;
  for (const auto& folder : search_paths_) {
    const PluginScan& listed = scanFolder(folder);
    for (const auto& record : listed.plugins)
      if (visited.insert(record.library).second) result.plugins.push_back(record);
    for (const auto& path : listed.not_plugins)
      if (visited.insert(path).second) result.not_plugins.push_back(path);
  }
  return result;
}

std::unique_ptr<Plugin> PluginLoader::create(const std::string& role, const std::string& name,
                                             PluginContext& context) const {
  PluginRecord record;
  const bool is_path = name.find('/') != std::string::npos || name.ends_with(".so");
  if (is_path) {
    record = inspect(name);
  } else {
    const PluginScan found = scan();
    const PluginRecord* match = nullptr;
    const PluginRecord* other_role = nullptr;
    for (const auto& candidate : found.plugins) {
      if (candidate.name != name) continue;
      if (candidate.role == role) {
        match = &candidate;
        break;
      }
      if (!other_role) other_role = &candidate;
    }
    if (!match && other_role)
      throw PluginError("plugin '" + name + "' has role '" + other_role->role + "', not '" + role +
                        "' (" + other_role->library + ")");
    if (!match) {
      std::string message = "no " + role + " plugin named '" + name + "'.\n  searched:";
      for (const auto& folder : search_paths_) message += "\n    " + folder;
      message += "\n  " + role + " plugins found:";
      bool any = false;
      for (const auto& candidate : found.plugins) {
        if (candidate.role != role) continue;
        message += "\n    " + candidate.name + "  (" + candidate.library + ")";
        any = true;
      }
      if (!any) message += " none";
      throw PluginError(message);
    }
    record = *match;
  }
  if (record.role != role)
    throw PluginError("plugin '" + record.name + "' has role '" + record.role + "', not '" + role +
                      "' (" + record.library + ")");
  if (record.api_version != kPluginApiVersion)
    throw PluginError("plugin '" + record.name + "' (" + record.library +
                      ") was built for plugin API version " + std::to_string(record.api_version) +
                      ", but this framework has version " + std::to_string(kPluginApiVersion) +
                      ": rebuild the plugin against this framework");
  const PluginDescriptor& descriptor = descriptorOf(record);
  std::unique_ptr<Plugin> instance(descriptor.create(context));
  context.params.rejectUnknown();
  return instance;
}

}  // namespace manip
