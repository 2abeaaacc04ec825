// Plugin registration. A plugin is one shared library holding one MANIP_PLUGIN line:
//
//   MANIP_PLUGIN(manip::Planner, "rrt_connect", RrtConnect)
//
// The macro exports a descriptor with the role, the name, the plugin API version and a
// factory; the loader (plugin_loader.hpp) reads it through Boost.DLL. Nothing else names it.
#pragma once

#include <boost/config.hpp>
#include <memory>
#include <string>

#include "manip/plugin_params.hpp"
#include "manip/types.hpp"

namespace manip {

// Raised whenever an interface header changes in a way that breaks plugins built before.
inline constexpr int kPluginApiVersion = 7;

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

}  // namespace manip

#define MANIP_PLUGIN_DESCRIPTOR_SYMBOL manip_plugin_descriptor

// Role must be an interface with a static `kRole`; Class must be constructible from
// PluginContext&. The descriptor is the library's only exported symbol.
#define MANIP_PLUGIN(Role, Name, Class)                                                           \
  extern "C" BOOST_SYMBOL_EXPORT const ::manip::PluginDescriptor MANIP_PLUGIN_DESCRIPTOR_SYMBOL;  \
  extern "C" BOOST_SYMBOL_EXPORT const ::manip::PluginDescriptor MANIP_PLUGIN_DESCRIPTOR_SYMBOL = \
      {::manip::kPluginApiVersion, Role::kRole, Name,                                             \
       [](::manip::PluginContext& context) -> ::manip::Plugin* {                                  \
         return static_cast<Role*>(new Class(context));                                           \
       }};
