#include "sim/metrics/hierarchical_bootstrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "sim/metrics/suite_metrics.h"

namespace invd {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Key = std::pair<std::string, long long>;

// Σnum / Σden of one side over the drawn seeds and pairs, or its square root (NaN when nothing
// is known).
double pooled(const std::vector<SeedRuns>& side, const std::vector<size_t>& seeds,
              const std::vector<size_t>& pairs, bool root) {
  double num = 0, den = 0;
  for (size_t t : seeds) {
    const SeedRuns& s = side[t];
    for (size_t p : pairs)
      if (std::isfinite(s.num[p]) && std::isfinite(s.den[p])) num += s.num[p], den += s.den[p];
  }
  if (!(den > 0)) return kNaN;
  return root ? std::sqrt(num / den) : num / den;
}

std::vector<size_t> all(size_t n) {
  std::vector<size_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

double quantile(const std::vector<double>& sorted, double q) {
  const double pos = q * double(sorted.size() - 1);
  const size_t lo = size_t(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - double(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

HierarchicalResult hierarchicalBootstrapDiff(const std::vector<SeedRuns>& a,
                                             const std::vector<SeedRuns>& b,
                                             const HierarchicalOptions& o) {
  HierarchicalResult r;
  r.seeds_a = int(a.size());
  r.seeds_b = int(b.size());
  const size_t n = a.empty() ? (b.empty() ? 0 : b.front().num.size()) : a.front().num.size();
  for (const auto* side : {&a, &b})
    for (const SeedRuns& s : *side)
      if (s.num.size() != n || s.den.size() != n)
        throw std::invalid_argument("hierarchical bootstrap: every training seed needs " +
                                    std::to_string(n) + " pairs");
  r.pairs = int(n);
  r.estimate_a = pooled(a, all(a.size()), all(n), o.root);
  r.estimate_b = pooled(b, all(b.size()), all(n), o.root);
  r.diff = r.estimate_b - r.estimate_a;
  r.ci_low = r.ci_high = kNaN;
  if (a.empty() || b.empty() || n == 0 || o.resamples < 1) return r;
  std::mt19937_64 rng(o.seed);
  std::vector<double> diffs;
  diffs.reserve(size_t(o.resamples));
  std::vector<size_t> ta(a.size()), tb(b.size()), pairs(n);
  for (int i = 0; i < o.resamples; ++i) {
    for (size_t& t : ta) t = size_t(uniformIndex(rng, a.size()));
    for (size_t& t : tb) t = size_t(uniformIndex(rng, b.size()));
    for (size_t& p : pairs) p = size_t(uniformIndex(rng, n));
    const double d = pooled(b, tb, pairs, o.root) - pooled(a, ta, pairs, o.root);
    if (std::isfinite(d)) diffs.push_back(d);
  }
  if (diffs.empty()) return r;
  std::sort(diffs.begin(), diffs.end());
  const double alpha = 1.0 - o.confidence;
  r.ci_low = quantile(diffs, alpha / 2);
  r.ci_high = quantile(diffs, 1 - alpha / 2);
  return r;
}

AlignedRuns alignRuns(const std::vector<std::vector<RunEntry>>& a,
                      const std::vector<std::vector<RunEntry>>& b, const std::string& figure) {
  const bool per_km = figure == "collisions_per_km";
  if (!per_km && !findMetric(figure))
    throw std::invalid_argument("hierarchical bootstrap: unknown figure " + figure);
  std::vector<std::map<Key, const RunEntry*>> sets;
  for (const auto* side : {&a, &b})
    for (const auto& runs : *side) {
      std::map<Key, const RunEntry*> m;
      for (const RunEntry& e : runs) m.emplace(Key{e.name, e.seed}, &e);  // first one kept
      sets.push_back(std::move(m));
    }
  AlignedRuns out;
  if (sets.empty()) return out;
  for (const auto& kv : sets.front()) {
    bool everywhere = true;
    for (const auto& s : sets) everywhere = everywhere && s.count(kv.first);
    if (everywhere) out.pairs.push_back(kv.first);
  }
  auto values = [&](const std::map<Key, const RunEntry*>& m) {
    SeedRuns s;
    for (const Key& k : out.pairs) {
      const nlohmann::json& f = m.at(k)->metrics;
      double num = kNaN, den = 1, v = 0;
      if (per_km) {
        if (figureValue(f, "collisions", v) && figureValue(f, "distance_m", den))
          num = v, den /= 1000.0;
        else
          den = kNaN;
      } else if (figureValue(f, figure, v)) {
        num = v;
      }
      s.num.push_back(num);
      s.den.push_back(den);
    }
    return s;
  };
  for (size_t i = 0; i < sets.size(); ++i)
    (i < a.size() ? out.a : out.b).push_back(values(sets[i]));
  return out;
}

}  // namespace invd
