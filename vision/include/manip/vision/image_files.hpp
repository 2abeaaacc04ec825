// Which files are images the board reader's tools take: the one list `manip read-board` and the
// image_files camera share (docs/formats.md), decoded by OpenCV's imread.
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace manip::vision {

inline bool isImageFile(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* known : {".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".tif", ".tiff", ".webp"})
    if (ext == known) return true;
  return false;
}

}  // namespace manip::vision
