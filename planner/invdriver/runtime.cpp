#include "planner/invdriver/runtime.h"

#include <cctype>
#include <climits>
#include <cstdlib>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace invd {

bool retainFreedMemory(size_t threshold_bytes) {
#if defined(__GLIBC__)
  const int v = threshold_bytes > size_t(INT_MAX) ? INT_MAX : int(threshold_bytes);
  const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, v) == 1;
  const bool trim_ok = mallopt(M_TRIM_THRESHOLD, v) == 1;
  return mmap_ok && trim_ok;
#else
  (void)threshold_bytes;
  return false;
#endif
}

bool ompWaitPolicyPassive() {
  const char* v = std::getenv("OMP_WAIT_POLICY");
  if (!v) return false;
  std::string s(v);
  for (auto& ch : s) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  return s == "PASSIVE";
}

}  // namespace invd
