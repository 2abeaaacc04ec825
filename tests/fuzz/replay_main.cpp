// The fuzz targets without libFuzzer, for ctest: feeds each file named on the command line (or
// every file in a named folder) to LLVMFuzzerTestOneInput once, so the seed corpus and every
// input a fuzzing run found (tests/fuzz/regressions/) stay checked in each build, sanitized too.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  int inputs = 0;
  auto feed = [&](const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++inputs;
  };
  for (int a = 1; a < argc; ++a) {
    const std::filesystem::path path = argv[a];
    if (!std::filesystem::exists(path)) continue;  // a target without regressions yet
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(path))
        if (entry.is_regular_file()) feed(entry.path());
    } else {
      feed(path);
    }
  }
  std::printf("%d inputs, none crashed\n", inputs);
  return inputs > 0 ? 0 : 1;
}
