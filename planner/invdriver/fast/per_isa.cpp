// kernelIsa (per_isa.h): the instruction set of the planner's own kernels, picked once.
#include "planner/invdriver/fast/per_isa.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace invd {
namespace {

int widestLevel() {
#if INVD_ISA_COPIES
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl"))
    return 4;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return 3;
  return 1;
#else
  return 0;
#endif
}

int chosenLevel() {
  const int widest = widestLevel();
  const char* asked = std::getenv("INVD_ISA");
  if (!asked || !*asked || widest == 0) return widest;
  const int level = !std::strcmp(asked, "avx512") ? 4
                    : !std::strcmp(asked, "avx2") ? 3
                    : !std::strcmp(asked, "sse2") ? 1
                                                  : -1;
  if (level < 0 || level > widest) {
    std::fprintf(stderr, "INVD_ISA=%s: %s (this CPU runs up to %s)\n", asked,
                 level < 0 ? "not avx512, avx2 or sse2" : "this CPU cannot run it",
                 widest == 4   ? "avx512"
                 : widest == 3 ? "avx2"
                               : "sse2");
    std::exit(2);
  }
  return level;
}

}  // namespace

int kernelIsaLevel() {
  static const int level = chosenLevel();
  return level;
}

const char* kernelIsa() {
  switch (kernelIsaLevel()) {
    case 4:
      return "avx512";
    case 3:
      return "avx2";
    case 1:
      return "sse2";
    default:
      return "baseline";
  }
}

}  // namespace invd
