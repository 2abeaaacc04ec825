// Precompiled for the programs and their libraries (apps/): JSON, the option parser, Eigen
// and the standard library, the bulk of each file's compile. Only libraries here.
#pragma once

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>
