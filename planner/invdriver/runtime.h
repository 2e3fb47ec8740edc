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

}  // namespace invd
