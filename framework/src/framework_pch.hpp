// Precompiled for the framework library (framework/CMakeLists.txt): the heavy library headers
// most of its files use. Only libraries here, never the framework's own headers, so that
// editing one of those recompiles just the files that include it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>
