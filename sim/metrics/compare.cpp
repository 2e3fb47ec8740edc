#include "sim/metrics/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "sim/metrics/suite_metrics.h"

namespace invd {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Key = std::pair<std::string, long long>;

std::map<Key, const nlohmann::json*> index(const std::vector<RunEntry>& runs, int& duplicates) {
  std::map<Key, const nlohmann::json*> out;
  duplicates = 0;
  for (const RunEntry& r : runs)
    if (!out.emplace(Key{r.name, r.seed}, &r.metrics).second) ++duplicates;
  return out;
}

double quantile(const std::vector<double>& sorted, double q) {
  const double pos = q * (sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json keys(const std::vector<Key>& ks) {
  nlohmann::json j = nlohmann::json::array();
  for (const Key& k : ks) j.push_back({{"name", k.first}, {"seed", k.second}});
  return j;
}

std::string fmt(const nlohmann::json& f, const char* key, bool sign = false) {
  const auto it = f.find(key);
  if (it == f.end() || !it->is_number()) return "–";
  const nlohmann::json& v = *it;
  char buf[40];
  std::snprintf(buf, sizeof buf, sign ? "%+.3f" : "%.3f", v.get<double>());
  return buf;
}

}  // namespace

std::uint64_t uniformIndex(std::mt19937_64& rng, std::uint64_t n) {
  if (n <= 1) return 0;
  const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n: reject the incomplete block
  std::uint64_t x;
  do x = rng();
  while (x < threshold);
  return x % n;
}

std::pair<double, double> bootstrapMeanInterval(const std::vector<double>& d, int resamples,
                                                std::uint64_t seed, double confidence) {
  if (d.empty() || resamples < 1) return {kNaN, kNaN};
  std::mt19937_64 rng(seed);
  std::vector<double> means(resamples);
  for (double& mean : means) {
    double sum = 0;
    for (size_t i = 0; i < d.size(); ++i) sum += d[uniformIndex(rng, d.size())];
    mean = sum / d.size();
  }
  std::sort(means.begin(), means.end());
  const double alpha = 1.0 - confidence;
  return {quantile(means, alpha / 2), quantile(means, 1 - alpha / 2)};
}

nlohmann::json compareRuns(const std::vector<RunEntry>& a, const std::vector<RunEntry>& b,
                           const CompareOptions& o) {
  int dup_a = 0, dup_b = 0;
  const auto ia = index(a, dup_a), ib = index(b, dup_b);
  std::vector<std::pair<const nlohmann::json*, const nlohmann::json*>> pairs;
  std::vector<Key> only_a, only_b;
  for (const auto& [k, m] : ia) {
    const auto it = ib.find(k);
    if (it == ib.end())
      only_a.push_back(k);
    else
      pairs.emplace_back(m, it->second);
  }
  for (const auto& kv : ib)
    if (!ia.count(kv.first)) only_b.push_back(kv.first);

  nlohmann::json figures = nlohmann::json::array();
  for (const MetricInfo& info : metricTable()) {
    std::vector<double> va, vb, d;
    for (const auto& [ma, mb] : pairs) {
      double x, y;
      if (!figureValue(*ma, info.name, x) || !figureValue(*mb, info.name, y)) continue;
      va.push_back(x), vb.push_back(y), d.push_back(y - x);
    }
    if (d.empty()) continue;
    int wins = 0, losses = 0, ties = 0;
    for (double diff : d) {
      if (std::abs(diff) < o.tie_eps)
        ++ties;
      else if ((diff < 0) == info.lower_is_better)
        ++wins;
      else
        ++losses;
    }
    auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return s / v.size();
    };
    const auto [lo, hi] = bootstrapMeanInterval(d, o.resamples, o.seed, o.confidence);
    figures.push_back({{"name", info.name},
                       {"lower_is_better", info.lower_is_better},
                       {"n", d.size()},
                       {"mean_a", number(mean(va))},
                       {"mean_b", number(mean(vb))},
                       {"mean_diff", number(mean(d))},
                       {"ci_low", number(lo)},
                       {"ci_high", number(hi)},
                       {"wins", wins},
                       {"losses", losses},
                       {"ties", ties}});
  }
  auto failed = [](const std::vector<RunEntry>& runs) {
    nlohmann::json j = nlohmann::json::array();
    for (const RunEntry& r : runs)
      if (!r.failure.empty())
        j.push_back({{"name", r.name}, {"seed", r.seed}, {"failure", r.failure}});
    return j;
  };
  return {{"label_a", o.label_a},       {"label_b", o.label_b},  {"pairs", pairs.size()},
          {"failed_a", failed(a)},      {"failed_b", failed(b)}, {"unpaired_a", keys(only_a)},
          {"unpaired_b", keys(only_b)}, {"duplicates_a", dup_a}, {"duplicates_b", dup_b},
          {"resamples", o.resamples},   {"seed", o.seed},        {"confidence", o.confidence},
          {"figures", figures}};
}

std::string compareMarkdown(const nlohmann::json& c) {
  const std::string a = c.value("label_a", "A"), b = c.value("label_b", "B");
  const int pct = static_cast<int>(std::lround(100 * c.value("confidence", 0.95)));
  std::string s = std::to_string(c.value("pairs", 0)) + " paired scenarios (" + a + " vs " + b +
                  "); ↓ lower is better; W/L/T counts " + b + "'s wins, losses, ties.\n\n";
  s += "| figure | " + a + " | " + b + " | " + b + " − " + a + " | " + std::to_string(pct) +
       " % CI | W / L / T |\n|---|---:|---:|---:|---|---:|\n";
  for (const nlohmann::json& f : c.value("figures", nlohmann::json::array())) {
    s += "| " + f.value("name", std::string()) + (f.value("lower_is_better", false) ? " ↓" : "") +
         " | " + fmt(f, "mean_a") + " | " + fmt(f, "mean_b") + " | " + fmt(f, "mean_diff", true) +
         " | [" + fmt(f, "ci_low", true) + ", " + fmt(f, "ci_high", true) + "] | " +
         std::to_string(f.value("wins", 0)) + " / " + std::to_string(f.value("losses", 0)) + " / " +
         std::to_string(f.value("ties", 0)) + " |\n";
  }
  const size_t ua = c.value("unpaired_a", nlohmann::json::array()).size();
  const size_t ub = c.value("unpaired_b", nlohmann::json::array()).size();
  if (ua + ub > 0)
    s += "\nUnpaired: " + std::to_string(ua) + " only in " + a + ", " + std::to_string(ub) +
         " only in " + b + ".\n";
  for (const char* side : {"a", "b"}) {
    const auto runs = c.value(std::string("failed_") + side, nlohmann::json::array());
    if (runs.empty()) continue;
    s += "\nFailed runs of " + (side[0] == 'a' ? a : b) + " (scored 0, paired like the rest):\n";
    for (const auto& r : runs)
      s += "- " + r.value("name", std::string()) + " (seed " + std::to_string(r.value("seed", 0)) +
           "): " + r.value("failure", std::string()) + "\n";
  }
  return s;
}

}  // namespace invd
