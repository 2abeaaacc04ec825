// Plugin registration. A plugin is one shared library holding one MANIP_PLUGIN line:
//
//   MANIP_PLUGIN(manip::Planner, "rrt_connect", RrtConnect)
//
// The macro writes a manifest (role, name, plugin API version) into the library's
// ".manip_plugin" ELF section, which the loader (plugin_loader.hpp) reads from the file without
// loading it, and exports a descriptor with the factory, which it reads through Boost.DLL once
// a config names the plugin. Nothing else names it.
#pragma once

#include <boost/config.hpp>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "manip/plugin_params.hpp"
#include "manip/types.hpp"

namespace manip {

// Raised whenever an interface header changes in a way that breaks plugins built before.
inline constexpr int kPluginApiVersion = 9;

class Actuator;
class ArmModel;
class IkSolver;
struct RobotDescription;

// Base of every role interface; the loader owns instances through it.
class MANIP_API Plugin {
 public:
  virtual ~Plugin();
};

// What a plugin receives when it is created: its own parameters and the plugins created
// before it that it may depend on (the order is arm_model, ik_solver, collision_world,
// motion_constraint, planner, actuator, camera). A pointer is null when that role is not
// configured. `actuator` is there for a simulated camera, which renders the simulator's table.
struct PluginContext {
  PluginParams& params;
  const RobotDescription* robot = nullptr;
  const ArmModel* arm = nullptr;
  const IkSolver* ik = nullptr;
  Actuator* actuator = nullptr;
};

using PluginFactory = Plugin* (*)(PluginContext&);

struct PluginDescriptor {
  int api_version;
  const char* role;
  const char* name;
  PluginFactory create;
};

// What a plugin file says of itself without being loaded. Plain bytes, no pointers: the record
// needs no relocation, so it reads the same in the file as in memory.
struct PluginManifest {
  char magic[8];
  std::int32_t api_version;
  char role[32];
  char name[64];
};
inline constexpr std::string_view kPluginManifestMagic{"manipplg", 8};

// Used by MANIP_PLUGIN at compile time: a name that does not fit stops the build there.
constexpr PluginManifest makePluginManifest(int api_version, std::string_view role,
                                            std::string_view name) {
  PluginManifest manifest{};
  for (std::size_t i = 0; i < kPluginManifestMagic.size(); ++i)
    manifest.magic[i] = kPluginManifestMagic[i];
  manifest.api_version = api_version;
  if (role.size() >= sizeof(manifest.role) || name.empty() || name.size() >= sizeof(manifest.name))
    throw std::length_error("a plugin name must have 1 to 63 characters");
  for (std::size_t i = 0; i < role.size(); ++i) manifest.role[i] = role[i];
  for (std::size_t i = 0; i < name.size(); ++i) manifest.name[i] = name[i];
  return manifest;
}

}  // namespace manip

#define MANIP_PLUGIN_SECTION ".manip_plugin"
#define MANIP_PLUGIN_DESCRIPTOR_SYMBOL manip_plugin_descriptor

// Role must be an interface with a static `kRole`; Class must be constructible from
// PluginContext&. The descriptor is the library's only exported symbol.
#define MANIP_PLUGIN(Role, Name, Class)                                                           \
  [[gnu::used,                                                                                    \
    gnu::section(                                                                                 \
        MANIP_PLUGIN_SECTION)]] constinit const ::manip::PluginManifest manip_plugin_manifest =   \
      ::manip::makePluginManifest(::manip::kPluginApiVersion, Role::kRole, Name);                 \
  extern "C" BOOST_SYMBOL_EXPORT const ::manip::PluginDescriptor MANIP_PLUGIN_DESCRIPTOR_SYMBOL;  \
  extern "C" BOOST_SYMBOL_EXPORT const ::manip::PluginDescriptor MANIP_PLUGIN_DESCRIPTOR_SYMBOL = \
      {::manip::kPluginApiVersion, Role::kRole, Name,                                             \
       [](::manip::PluginContext& context) -> ::manip::Plugin* {                                  \
         return static_cast<Role*>(new Class(context));                                           \
       }};
