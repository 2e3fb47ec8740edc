// INVD_PER_ISA: compile a hot loop once per x86-64 instruction set, picked when the program
// loads, for the planner's own inference kernels (the fast_*.cpp files).
#pragma once

// GCC 12 and later on x86-64 compile one copy of a function per instruction set and pick the
// widest the CPU has when the program loads (glibc ifunc): AVX-512, AVX2 with FMA, or SSE2. The
// wider copies contract multiply-adds into FMA, so their last bits may differ from SSE2's. They
// are optimised at -O3: at -O2, GCC 12 vectorises only loops whose trip count is a multiple of the
// vector width, and the attention's loops run over 1-100 keys.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12 && \
    !defined(__SANITIZE_ADDRESS__)
#define INVD_PER_ISA \
  __attribute__((optimize("O3"), target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define INVD_PER_ISA
#endif
