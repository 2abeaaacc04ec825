cmake_minimum_required(VERSION 3.22)
project(manip VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MANIP_WERROR "Treat warnings as errors" OFF)
option(MANIP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MANIP_BUILD_TESTS "Build the tests" ON)
option(MANIP_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(MANIP_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz.sh), everything instrumented" OFF)

# Each target's sources compile in batches of 16, one translation unit a batch, so Eigen's and
# the framework's headers are parsed and their templates instantiated once a batch instead of
# once a file: a whole build takes about a quarter less time (docs/results.md). For quick rebuilds
# of one file while editing, configure with -DCMAKE_UNITY_BUILD=OFF.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
if(NOT DEFINED CMAKE_UNITY_BUILD_BATCH_SIZE)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 at -O3 warns about std::string concatenation and short vector inserts inside
# libstdc++ itself (GCC bugs 105651 and 107138; the string copies of a precompiled header's
# code get -Wstringop-overread the same way).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict -Wno-array-bounds -Wno-stringop-overread)
endif()
if(MANIP_WERROR)
  add_compile_options(-Werror)
endif()
if(MANIP_SANITIZE)
  # GCC's flow analysis under the sanitizers reports optional<> members as maybe-uninitialized.
  # UBSan's checks of every pointer use (null, alignment, object size, pointer overflow, vptr,
  # nonnull) are left out here: they took a third of a framework batch's build time (78.6 s
  # against 52.0 s), and AddressSanitizer reports the bad accesses they would mostly catch. The arithmetic, shift, bounds, enum and
  # bool checks stay, and the fuzz tree (scripts/fuzz.sh, clang) runs every check.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -fno-sanitize=alignment,null,object-size,pointer-overflow,vptr,nonnull-attribute,returns-nonnull-attribute
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

if(MANIP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MANIP_FUZZ needs clang: configure with CXX=clang++ (scripts/fuzz.sh does)")
  endif()
  # Coverage feedback from the framework and every plugin, not only from the fuzz target.
  # UB stops the program, so the fuzzers and the tests built here see it as a failure.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# Installed programs and plugins find libmanip relative to themselves: the prefix can move.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..")
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
# libelf reads plugin manifests from library files without loading them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(libelf REQUIRED IMPORTED_TARGET libelf)

# Where plugins land: one folder for the build tree, one below the install prefix.
set(MANIP_BUILD_PLUGIN_DIR ${PROJECT_BINARY_DIR}/plugins_out)
set(MANIP_INSTALL_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/manip/plugins)
# Shipped configs and robot descriptions, laid out as in the source tree so that the configs'
# relative paths hold: <prefix>/share/manip/config/handeye_sim.yaml names ../robots/...
set(MANIP_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/manip)
set(MANIP_INSTALL_FULL_DATADIR ${CMAKE_INSTALL_FULL_DATADIR}/manip)
install(DIRECTORY config robots DESTINATION ${MANIP_INSTALL_DATADIR})
include(cmake/ManipPlugin.cmake)
# cmake/FindOpenCV.cmake: OpenCV from Debian's per-module packages.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

if(MANIP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(framework)
add_subdirectory(vision)
add_subdirectory(plugins)
# A fuzz-only build (scripts/fuzz.sh on its own) needs the loaders and the plugins, not the
# programs; the CI's sanitizer tree (fuzz and tests in one, scripts/run-tests.sh) needs both.
if(NOT MANIP_FUZZ OR MANIP_BUILD_TESTS)
  add_subdirectory(apps)
endif()
if(MANIP_BUILD_TESTS)
  add_subdirectory(tests)
elseif(MANIP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(MANIP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

# The CMake package for out-of-tree plugins: find_package(manip) gives manip::manip and
# manip_add_plugin().
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/manipConfig.cmake.in
  ${PROJECT_BINARY_DIR}/manipConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/manip)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/manipConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/manipConfig.cmake ${PROJECT_BINARY_DIR}/manipConfigVersion.cmake
  cmake/ManipPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/manip)
install(EXPORT manipTargets NAMESPACE manip:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/manip)
