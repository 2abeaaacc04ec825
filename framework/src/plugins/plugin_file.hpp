// What the loader learns from a plugin file before, and instead of, loading it: the manifest
// MANIP_PLUGIN wrote into its ".manip_plugin" section, and whether the file is whole enough
// to be mapped. Loading runs the library's constructors and maps every library it needs (a
// camera plugin brings OpenCV's media stack), and a file cut short by a failed copy kills the
// process with SIGBUS when a page past its end is touched; reading stays safe on any file.
#pragma once

#include <string>

#include "manip/plugin_loader.hpp"

namespace manip::plugin_file {

// The manifest of the library at `path` (absolute). Throws PluginError when the file is not an
// ELF shared library, or has no manifest (not a manip plugin, or one built before manifests).
PluginRecord readManifest(const std::string& path);

// Throws PluginError unless the file at `path` holds every byte its loadable segments map and
// was built for this machine (the same ELF class and machine as libmanip itself).
void checkLoadable(const std::string& path);

}  // namespace manip::plugin_file
