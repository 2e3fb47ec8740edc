// The one atomic write: the target is replaced whole, and a writer that fails leaves it as it was
// with no temporary behind.
#include "sim/world/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace invd {
namespace {
namespace fs = std::filesystem;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicFile, ReplacesWholeOrNotAtAll) {
  const fs::path dir = fs::path(testing::TempDir()) / "invd_atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string target = (dir / "results.json").string();
  writeFileAtomically(target, "first");
  EXPECT_EQ(contents(target), "first");
  writeFileAtomically(target, std::string("second\0bytes", 12));
  EXPECT_EQ(contents(target), std::string("second\0bytes", 12));
  EXPECT_THROW(replaceFileAtomically(target,
                                     [](const std::string& tmp) {
                                       std::ofstream(tmp) << "half";
                                       throw std::runtime_error("disk full");
                                     }),
               std::runtime_error);
  EXPECT_EQ(contents(target), std::string("second\0bytes", 12));
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) (void)e, ++files;
  EXPECT_EQ(files, 1u) << "a temporary was left behind";
  EXPECT_THROW(writeFileAtomically((dir / "no/such/dir/x").string(), "x"), std::runtime_error);
}

}  // namespace
}  // namespace invd
