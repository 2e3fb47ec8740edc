// Process memory figure for the render bench: the current resident set size.
#pragma once

#include <cstddef>

namespace invd {

// Current resident set size of this process in bytes (VmRSS of /proc/self/status); 0 if unknown.
std::size_t renderMemory();

}  // namespace invd
