// Process-wide settings that make LibTorch fast on this machine; torch-free.
#pragma once

#include <cstddef>

namespace invd {

// Raises glibc's mmap and trim thresholds so that freed tensor memory stays in the heap and is
// reused, instead of being unmapped and page-faulted in again on the next forward. Page faults are
// expensive on this VM: touching a fresh 36 MB buffer took ~90 ms, a reused one 0.8 ms; the
// grouped intra attention at 100x20 went from 19.6 to 3.5 ms. Affects the whole process (its
// resident memory then stays at its peak); call once at start-up. Returns false if glibc refused.
bool retainFreedMemory(size_t threshold_bytes = size_t(1) << 30);

// LibTorch's intra-op threads are OpenMP (libgomp) threads that spin while they wait. On the
// shared 2-core machine with other processes running (load ~3.5), two torch threads ran a frame
// in ~1.6 s instead of ~80 ms; with OMP_WAIT_POLICY=PASSIVE they took ~85 ms. libgomp reads the
// variable when the process starts, so a parent must set it in the environment of its children
// (suite workers). True if this process runs with it.
bool ompWaitPolicyPassive();

}  // namespace invd
