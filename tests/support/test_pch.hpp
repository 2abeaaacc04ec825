// Precompiled for every test (tests/CMakeLists.txt): the heavy headers nearly all of them use.
// Only libraries here, never the framework's own headers, so that editing one of those
// recompiles just the tests that include it.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>
