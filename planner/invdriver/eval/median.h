// The median of a list of figures, for the probes' per-sample distributions.
#pragma once

#include <algorithm>
#include <vector>

namespace invd {

// The middle value (the mean of the two middle ones for an even count); v must not be empty.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace invd
