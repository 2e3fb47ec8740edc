#include "planner/invdriver/runtime.h"

#include <dlfcn.h>

#include <cctype>
#include <climits>
#include <cstdlib>
#include <optional>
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

namespace {

// OpenBLAS's run-time dispatch, found in the running process (absent with another BLAS).
struct OpenBlasDispatch {
  char* (*corename)() = nullptr;
  void (*quit)() = nullptr;
  void (*init)() = nullptr;
};

std::optional<OpenBlasDispatch> openBlasDispatch() {
  OpenBlasDispatch d;
  d.corename = reinterpret_cast<char* (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  d.quit = reinterpret_cast<void (*)()>(dlsym(RTLD_DEFAULT, "gotoblas_dynamic_quit"));
  d.init = reinterpret_cast<void (*)()>(dlsym(RTLD_DEFAULT, "gotoblas_dynamic_init"));
  if (!d.corename || !d.quit || !d.init) return std::nullopt;
  return d;
}

bool hasAvx512() {
#if defined(__x86_64__)
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

bool hasAvx512Bf16() {
#if defined(__x86_64__)
  return hasAvx512() && __builtin_cpu_supports("avx512bf16");
#else
  return false;
#endif
}

// Whether this CPU runs the named OpenBLAS core; nullopt for a name not handled here.
std::optional<bool> cpuRuns(const std::string& core) {
#if defined(__x86_64__)
  if (core == "Sandybridge") return __builtin_cpu_supports("avx");
  if (core == "Haswell" || core == "Zen")
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (core == "SkylakeX") return hasAvx512();
  if (core == "Cooperlake") return hasAvx512Bf16();
#endif
  (void)core;
  return std::nullopt;
}

}  // namespace

std::string blasCore() {
  const auto d = openBlasDispatch();
  const char* name = d ? d->corename() : nullptr;
  return name ? std::string(name) : std::string();
}

bool selectBlasCore(const std::string& name) {
  const auto d = openBlasDispatch();
  const auto runs = cpuRuns(name);
  if (!d || !runs || !*runs) return false;
  const char* previous = std::getenv("OPENBLAS_CORETYPE");
  const std::optional<std::string> saved =
      previous ? std::optional<std::string>(previous) : std::nullopt;
  setenv("OPENBLAS_CORETYPE", name.c_str(), 1);
  d->quit();
  d->init();  // reads OPENBLAS_CORETYPE
  if (saved)
    setenv("OPENBLAS_CORETYPE", saved->c_str(), 1);
  else
    unsetenv("OPENBLAS_CORETYPE");
  return blasCore() == name;
}

std::string avx512BlasCore() {
  if (!openBlasDispatch()) return "";
  return hasAvx512Bf16() ? "Cooperlake" : hasAvx512() ? "SkylakeX" : "";
}

}  // namespace invd
