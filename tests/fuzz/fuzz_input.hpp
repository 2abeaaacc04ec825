// What the loader fuzz targets share: each input is written to a file (the loaders read files,
// as users give them), in a folder of its own per process that links the repository's robots/,
// so that the seed configs' relative paths ("../robots/handeye/handeye.urdf") still resolve.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace manip::fuzz {

inline std::filesystem::path workFolder() {
  static const std::filesystem::path folder = [] {
    const auto path =
        std::filesystem::temp_directory_path() / ("manip-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path / "config");
    std::error_code ignored;
    std::filesystem::create_directory_symlink(MANIP_SOURCE_DIR "/robots", path / "robots", ignored);
    return path;
  }();
  return folder;
}

// Writes `data` to <work folder>/config/<name> and returns the path.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const char* name) {
  const std::filesystem::path file = workFolder() / "config" / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file.string();
}

}  // namespace manip::fuzz
