// openLoopDiffs (tools/ablate.h): the open-loop figures' row - full differences with intervals,
// from each training seed's per-sample figures (eval's open_loop_samples.json).
#include <spdlog/spdlog.h>

#include <cmath>

#include "tools/ablate.h"
#include "tools/report/results.h"

namespace invd {

namespace {

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json diffsOf(const std::vector<std::string>& full_files,
                       const std::vector<std::string>& row_files,
                       const HierarchicalOptions& options) {
  nlohmann::json out = nlohmann::json::object();
  std::vector<nlohmann::json> full, row;
  for (const auto& f : full_files) full.push_back(readJsonFile(f));
  for (const auto& f : row_files) row.push_back(readJsonFile(f));
  // Paired by sample: every seed of both sides must hold the same samples in the same order.
  const nlohmann::json keys = full.front().value("keys", nlohmann::json::array());
  for (const auto* side : {&full, &row})
    for (const auto& s : *side)
      if (s.value("keys", nlohmann::json::array()) != keys) {
        spdlog::warn(
            "ablate: {} and {} were evaluated on different samples; open loop without "
            "intervals",
            full_files.front(), row_files.front());
        return out;
      }
  const nlohmann::json figures = full.front().value("figures", nlohmann::json::object());
  for (const auto& [name, first] : figures.items()) {
    std::vector<SeedRuns> a, b;
    bool everywhere = true;
    for (const auto& [side, runs] : {std::pair{&full, &a}, std::pair{&row, &b}})
      for (const auto& s : *side) {
        const auto f = s.value("figures", nlohmann::json::object()).value(name, nlohmann::json());
        if (!f.is_object()) {
          everywhere = false;
          continue;
        }
        runs->push_back(
            {f.at("num").get<std::vector<double>>(), f.at("den").get<std::vector<double>>()});
      }
    if (!everywhere) continue;
    HierarchicalOptions o = options;
    o.root = first.value("root", false);
    const HierarchicalResult h = hierarchicalBootstrapDiff(a, b, o);
    out[name] = {{"diff", num(h.diff)},       {"ci_low", num(h.ci_low)},
                 {"ci_high", num(h.ci_high)}, {"full", num(h.estimate_a)},
                 {"row", num(h.estimate_b)},  {"samples", h.pairs},
                 {"seeds_row", h.seeds_b},    {"seeds_full", h.seeds_a}};
  }
  return out;
}

}  // namespace

nlohmann::json openLoopDiffs(const std::vector<std::string>& full_files,
                             const std::vector<std::string>& row_files,
                             const HierarchicalOptions& options) {
  if (full_files.empty() || row_files.empty()) return nlohmann::json::object();
  try {
    return diffsOf(full_files, row_files, options);
  } catch (const std::exception& e) {  // a bad file costs the intervals, not the table
    spdlog::warn("ablate: open loop of {} without intervals: {}", row_files.front(), e.what());
    return nlohmann::json::object();
  }
}

}  // namespace invd
