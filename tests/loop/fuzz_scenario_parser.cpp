// libFuzzer entry point for the scenario parser, for long runs by hand (README "Bad input"):
//   tools/fuzz-scenario [-max_total_time=600]
// Each input is written to a scenario file in a temporary folder whose maps/ links to the
// committed networks (so `map: ../../maps/...` resolves) and loaded; a ConfigError is a good
// answer, anything else (a crash, a sanitizer report, another exception) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/loop/config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  static const std::string file = [] {
    const fs::path root = fs::temp_directory_path() / ("invd-fuzz-" + std::to_string(getpid()));
    fs::create_directories(root / "scenarios/case");
    if (!fs::exists(root / "maps"))
      fs::create_directory_symlink(fs::path(INVD_SOURCE_DIR) / "maps", root / "maps");
    return (root / "scenarios/case/input.yaml").string();
  }();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    invd::loadScenario(file);
  } catch (const invd::ConfigError&) {
  }
  return 0;
}
