// The planner's own inference kernels (the fast_*.cpp files), compiled once per x86-64
// instruction set and picked once per process: the widest the CPU has, or the one that the
// environment variable INVD_ISA names (avx512, avx2 or sse2), so that an AVX-512 host can
// measure the AVX2 path.
#pragma once

namespace invd {

// The instruction set the kernels run on: "avx512" (x86-64-v4), "avx2" (x86-64-v3: AVX2 and
// FMA), "sse2" (the x86-64 baseline), or "baseline" where the kernels are compiled only once
// (another compiler or architecture, the sanitizer build). Reads INVD_ISA on the first call;
// an INVD_ISA that this CPU cannot run, or that is not one of the names, exits with a message.
const char* kernelIsa();
// The same as the x86-64 level: 4 (avx512), 3 (avx2), 1 (sse2), 0 (baseline).
int kernelIsaLevel();

}  // namespace invd

// A hot loop is written once as NAME##Body, marked INVD_ISA_BODY, and INVD_PER_ISA_DISPATCH
// (NAME, (parameters), (arguments)) defines `void NAME(parameters)` that runs the body compiled
// for kernelIsa(). The copies are optimised at -O3 (at -O2, GCC 12 vectorises only loops whose
// trip count is a multiple of the vector width, and the attention's loops run over 1-100 keys);
// the wider ones contract multiply-adds into FMA, so their last bits may differ from SSE2's.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12 && \
    !defined(__SANITIZE_ADDRESS__)
#define INVD_ISA_COPIES 1
#define INVD_ISA_BODY static inline __attribute__((always_inline, optimize("O3")))
#define INVD_PER_ISA_DISPATCH(name, params, args)                                  \
  __attribute__((target("arch=x86-64-v4"), optimize("O3"))) void name##V4 params { \
    name##Body args;                                                               \
  }                                                                                \
  __attribute__((target("arch=x86-64-v3"), optimize("O3"))) void name##V3 params { \
    name##Body args;                                                               \
  }                                                                                \
  __attribute__((optimize("O3"))) void name##V1 params { name##Body args; }        \
  void name params {                                                               \
    static const auto chosen = ::invd::kernelIsaLevel() == 4   ? &name##V4         \
                               : ::invd::kernelIsaLevel() == 3 ? &name##V3         \
                                                               : &name##V1;        \
    chosen args;                                                                   \
  }
#else
#define INVD_ISA_COPIES 0
#define INVD_ISA_BODY static inline
#define INVD_PER_ISA_DISPATCH(name, params, args) \
  void name params { name##Body args; }
#endif
