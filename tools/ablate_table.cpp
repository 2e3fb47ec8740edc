// ablationTable / writeAblationOutputs (tools/ablate.h): the table of an `invdrive ablate`
// folder from its finished steps.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <numeric>
#include <set>

#include "sim/metrics/hierarchical_bootstrap.h"
#include "sim/world/atomic_file.h"
#include "tools/ablate.h"
#include "tools/interval_chart.h"
#include "tools/report/html_report.h"
#include "tools/report/results.h"

namespace invd {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kOpenLoop[] = {"l2_1s",
                                 "l2_2s",
                                 "l2_3s",
                                 "l2_avg",
                                 "col_1s",
                                 "col_2s",
                                 "col_3s",
                                 "col_avg",
                                 "map_map",
                                 "det_ap",
                                 "smooth_plan",
                                 "smooth_map",
                                 "min_ade",
                                 "min_fde",
                                 "map_chamfer",
                                 "plan_jerk",
                                 "plan_oscillation",
                                 "motion_jerk",
                                 "motion_oscillation"};
// Per scenario class (results.json "by_class"): these figures of the class's runs.
const char* const kByClass[] = {"driving_score", "success_rate", "collisions_per_km"};
// The geometric figures of the paper's claims (map polylines, plan and predicted futures), with
// their spread over training seeds in the table.
const char* const kGeometry[] = {"smooth_map",        "map_chamfer",      "smooth_plan",
                                 "plan_jerk",         "plan_oscillation", "motion_jerk",
                                 "motion_oscillation"};
const char* const kClosedLoop[] = {"driving_score",     "success_rate",        "route_completion",
                                   "collisions_per_km", "at_fault_collisions", "off_road"};
// Per-scenario figure -> the row's figure it is the difference of.
const std::pair<const char*, const char*> kDiffs[] = {{"driving_score", "driving_score"},
                                                      {"success", "success_rate"},
                                                      {"route_completion", "route_completion"},
                                                      {"collisions_per_km", "collisions_per_km"}};

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }
double val(const nlohmann::json& j, const std::string& k) {
  const auto it = j.find(k);
  return it != j.end() && it->is_number() ? it->get<double>() : kNaN;
}
double seconds(const std::string& marker) {
  return fs::exists(marker) ? val(readJsonFile(marker), "seconds") : kNaN;
}

// The seeds' known values of key in the part of each seed's JSON that `part` picks.
std::vector<double> seedValues(const nlohmann::json& seeds,
                               const std::function<nlohmann::json(const nlohmann::json&)>& part,
                               const std::string& key) {
  std::vector<double> v;
  for (const auto& sd : seeds) {
    const double x = val(part(sd), key);
    if (std::isfinite(x)) v.push_back(x);
  }
  return v;
}
std::function<nlohmann::json(const nlohmann::json&)> section(const char* name) {
  return [name](const nlohmann::json& sd) { return sd.value(name, nlohmann::json::object()); };
}
nlohmann::json meanOf(const std::vector<double>& v) {
  return v.empty() ? nlohmann::json()
                   : nlohmann::json(std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()));
}
// [min, max], or null.
nlohmann::json rangeOf(const std::vector<double>& v) {
  if (v.empty()) return nlohmann::json();
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return nlohmann::json::array({*lo, *hi});
}
// Mean of the seeds' values of key in section (those known).
nlohmann::json meanOver(const nlohmann::json& seeds, const char* name, const std::string& key) {
  return meanOf(seedValues(seeds, section(name), key));
}

struct RowRuns {
  nlohmann::json json;
  std::vector<std::vector<RunEntry>> runs;  // per seed with a finished closed loop
  std::vector<std::string> sample_files;    // per seed with per-sample open-loop figures
};

RowRuns rowTable(const AblationConfig& c, const AblationRow& row, const std::string& out) {
  RowRuns r;
  nlohmann::json seeds = nlohmann::json::array();
  double t_train = 0, t_ol = 0, t_cl = 0;
  int n_train = 0, n_ol = 0, n_cl = 0;
  for (int seed : c.seeds) {
    const AblationPaths p = ablationPaths(out, row.name, seed);
    nlohmann::json s{{"seed", seed}};
    const double tt = seconds(p.train_done), to = seconds(p.open_loop_done),
                 tc = seconds(p.closed_loop_done);
    s["train_s"] = num(tt), s["open_loop_s"] = num(to), s["closed_loop_s"] = num(tc);
    if (std::isfinite(tt)) t_train += tt, ++n_train;
    if (std::isfinite(to)) {
      t_ol += to, ++n_ol;
      const auto ol = readJsonFile(p.open_loop + "/open_loop.json");
      const auto inv = ol.value("planners", nlohmann::json::object())
                           .value("invdriver", nlohmann::json::object());
      nlohmann::json f;
      for (const char* k : kOpenLoop) f[k] = inv.value(k, nlohmann::json());
      f["smooth_plan_gt"] = inv.value("smooth_plan_gt", nlohmann::json());
      f["samples"] = ol.value("samples", nlohmann::json());
      f["ms_per_sample"] = ol.value("invdriver_ms_per_sample", nlohmann::json());
      s["open_loop"] = f;
      const std::string per_sample = p.open_loop + "/open_loop_samples.json";
      if (fs::exists(per_sample)) r.sample_files.push_back(per_sample);
    }
    if (std::isfinite(tc)) {
      t_cl += tc, ++n_cl;
      const auto res = readJsonFile(p.closed_loop + "/results.json");
      const auto agg = res.value("aggregate", nlohmann::json::object());
      nlohmann::json f;
      for (const char* k : kClosedLoop) f[k] = agg.value(k, nlohmann::json());
      f["runs"] = res.value("scenarios", nlohmann::json::array()).size();
      f["failed"] = agg.value("scenarios_error", nlohmann::json());
      f["planner_ms"] =
          res.value("timing", nlohmann::json::object()).value("planner_ms_mean", nlohmann::json());
      const nlohmann::json classes = res.value("by_class", nlohmann::json::object());
      for (const auto& [cls, a] : classes.items())  // items() of a named value: no dangling
        for (const char* k : kByClass) f["by_class"][cls][k] = a.value(k, nlohmann::json());
      s["closed_loop"] = f;
      r.runs.push_back(compareEntries(res));
    }
    seeds.push_back(s);
  }
  nlohmann::json ol, ol_range, cl;
  for (const char* k : kOpenLoop) {
    const std::vector<double> v = seedValues(seeds, section("open_loop"), k);
    ol[k] = meanOf(v);
    ol_range[k] = rangeOf(v);
  }
  for (const char* k : kClosedLoop) cl[k] = meanOver(seeds, "closed_loop", k);
  cl["planner_ms"] = meanOver(seeds, "closed_loop", "planner_ms");
  // Per scenario class: the mean over the seeds that ran the class.
  auto classOf = [](const nlohmann::json& sd) {
    return section("closed_loop")(sd).value("by_class", nlohmann::json::object());
  };
  std::set<std::string> classes;
  for (const auto& sd : seeds) {
    const nlohmann::json of_seed = classOf(sd);
    for (const auto& [cls, a] : of_seed.items()) classes.insert(cls);
  }
  nlohmann::json by_class = nlohmann::json::object();
  for (const std::string& cls : classes)
    for (const char* k : kByClass)
      by_class[cls][k] = meanOf(seedValues(
          seeds,
          [&](const nlohmann::json& sd) {
            return classOf(sd).value(cls, nlohmann::json::object());
          },
          k));
  cl["by_class"] = by_class;
  nlohmann::json switches;
  const std::string spec = (fs::path(out) / "rows" / row.name / "spec.json").string();
  if (fs::exists(spec)) {
    const auto m = readJsonFile(spec).value("model", nlohmann::json::object());
    for (const char* k :
         {"attention_mode", "perception_intra", "prediction_intra", "planning_intra"})
      switches[k] = m.value(k, nlohmann::json());
  }
  r.json = {{"name", row.name},
            {"label", row.label},
            {"config", fs::path(row.config).filename().string()},
            {"full", row.name == c.full},
            {"switches", switches},
            {"seeds_done", {{"train", n_train}, {"open_loop", n_ol}, {"closed_loop", n_cl}}},
            {"open_loop", ol},
            {"open_loop_range", ol_range},  // [min, max] over the training seeds
            {"closed_loop", cl},
            {"time_s",
             {{"train", t_train},
              {"open_loop", t_ol},
              {"closed_loop", t_cl},
              {"total", t_train + t_ol + t_cl}}},
            {"per_seed", seeds}};
  return r;
}

std::string cell(const nlohmann::json& v, const char* f = "%.3f") {
  if (!v.is_number()) return "–";
  char b[48];
  std::snprintf(b, sizeof b, f, v.get<double>());
  return b;
}

std::string diffCell(const nlohmann::json& d, const char* f = "%+.3f") {
  if (!d.is_object() || !d.value("diff", nlohmann::json()).is_number()) return "–";
  return cell(d["diff"], f) + " [" + cell(d.value("ci_low", nlohmann::json()), f) + ", " +
         cell(d.value("ci_high", nlohmann::json()), f) + "]";
}

// "| row | PREFIX name | ... |" and its separator line.
template <typename Names>
std::string tableHeader(const Names& names, const std::string& prefix = "") {
  std::string head = "| row |", rule = "|---|";
  for (const auto& k : names) head += " " + prefix + k + " |", rule += "---|";
  return head + "\n" + rule + "\n";
}

// The geometric figures' row - full with their intervals over training seeds, then samples;
// empty when no row has them.
std::string geometryDiffMarkdown(const nlohmann::json& t, const std::string& full_label, int pct) {
  const char* const figures[] = {"smooth_map",         "map_chamfer",      "smooth_plan",
                                 "plan_jerk",          "plan_oscillation", "motion_jerk",
                                 "motion_oscillation", "min_ade",          "min_fde"};
  std::string body;
  for (const auto& r : t["rows"]) {
    const auto ci = r.value("open_loop_ci", nlohmann::json::object());
    if (r.value("full", false) || ci.empty()) continue;
    body += "| " + r.value("label", std::string()) + " |";
    for (const char* k : figures) body += " " + diffCell(ci.value(k, nlohmann::json())) + " |";
    body += "\n";
  }
  if (body.empty()) return "";
  std::string md = "\nThe same, row − " + full_label + ", with a " + std::to_string(pct) +
                   " % interval from a hierarchical bootstrap over training seeds, then the "
                   "evaluation samples (paired: both sides draw the same samples); RMS jerks "
                   "pooled over the drawn samples, minADE / minFDE (m) over matched agents.\n\n";
  return md + tableHeader(figures, "Δ ") + body;
}

}  // namespace

nlohmann::json ablationTable(const AblationConfig& c, const std::string& out) {
  std::vector<RowRuns> rows;
  for (const AblationRow& row : c.rows) rows.push_back(rowTable(c, row, out));
  size_t full = 0;
  for (size_t i = 0; i < c.rows.size(); ++i)
    if (c.rows[i].name == c.full) full = i;
  HierarchicalOptions o;
  o.resamples = c.bootstrap.resamples;
  o.seed = std::uint64_t(c.bootstrap.seed);
  o.confidence = c.bootstrap.confidence;
  const std::string speed_path = out + "/speed.json";
  const nlohmann::json speed =
      fs::exists(speed_path) ? readJsonFile(speed_path).value("rows", nlohmann::json::object())
                             : nlohmann::json::object();
  const double full_ms = val(speed.value(c.full, nlohmann::json::object()), "call_ms");
  nlohmann::json out_rows = nlohmann::json::array();
  for (size_t i = 0; i < rows.size(); ++i) {
    nlohmann::json& row = rows[i].json;
    // A whole planning call, every row round-robin in one run (speed.json; random weights).
    const auto sp = speed.value(c.rows[i].name, nlohmann::json::object());
    row["call_ms"] = num(val(sp, "call_ms"));
    row["call_ms_p95"] = num(val(sp, "call_ms_p95"));
    row["call_vs_full"] = num(val(sp, "call_ms") / full_ms);
    nlohmann::json diff = nlohmann::json::object(), ol_diff = nlohmann::json::object();
    if (i != full && !rows[i].runs.empty() && !rows[full].runs.empty())
      for (const auto& [figure, name] : kDiffs) {
        const AlignedRuns al = alignRuns(rows[full].runs, rows[i].runs, figure);
        const HierarchicalResult h = hierarchicalBootstrapDiff(al.a, al.b, o);
        diff[name] = {{"diff", num(h.diff)}, {"ci_low", num(h.ci_low)}, {"ci_high", num(h.ci_high)},
                      {"pairs", h.pairs},    {"seeds_row", h.seeds_b},  {"seeds_full", h.seeds_a}};
      }
    if (i != full)
      for (const char* k : kOpenLoop) {
        const double a = val(rows[full].json["open_loop"], k), b = val(row["open_loop"], k);
        ol_diff[k] = num(b - a);
      }
    row["diff"] = diff;               // row - full, closed loop, hierarchical bootstrap interval
    row["open_loop_diff"] = ol_diff;  // row - full of the seed means (no interval)
    // row - full over training seeds, then evaluation samples, with an interval (openLoopDiffs)
    row["open_loop_ci"] = i == full
                              ? nlohmann::json::object()
                              : openLoopDiffs(rows[full].sample_files, rows[i].sample_files, o);
    out_rows.push_back(row);
  }
  return {{"name", c.name},
          {"full", c.full},
          {"seeds", c.seeds},
          {"suite", fs::path(c.closed_loop.suite).filename().string()},
          {"open_loop_data", c.open_loop.data},
          {"bootstrap",
           {{"resamples", o.resamples},
            {"seed", c.bootstrap.seed},
            {"confidence", o.confidence},
            {"method",
             "hierarchical: training seeds of each side, then (scenario, seed) pairs shared by "
             "both sides; percentile interval of row - full"}}},
          {"recipe", toJson(c)["recipe"]},
          {"rows", out_rows}};
}

std::string ablationMarkdown(const nlohmann::json& t) {
  const int pct = int(std::lround(100 * t["bootstrap"].value("confidence", 0.95)));
  std::string full_label = t.value("full", std::string());
  for (const auto& r : t["rows"])
    if (r.value("full", false)) full_label = r.value("label", full_label);
  std::string md =
      "# " + t.value("name", std::string("table2")) +
      "\n\nMeans over training seeds. Open loop on " +
      fs::path(t.value("open_loop_data", std::string())).filename().string() + ", closed loop on " +
      t.value("suite", std::string()) +
      ". Collision rates are fractions; smoothness in rad per segment. Planner ms: the closed "
      "loop's mean; call ms: one planning call of each row's model, every row "
      "round-robin in one run (speed.json).\n\n";
  md +=
      "| row | seeds (train/OL/CL) | L2 1s | L2 2s | L2 3s | L2 avg | col 1s | col 2s | col 3s | "
      "col avg | map mAP | smooth plan | DS | success | col/km | planner ms | call ms (× full) |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : t["rows"]) {
    const auto& ol = r["open_loop"];
    const auto& cl = r["closed_loop"];
    const auto& n = r["seeds_done"];
    md += "| " + r.value("label", std::string()) + " | " + std::to_string(n.value("train", 0)) +
          "/" + std::to_string(n.value("open_loop", 0)) + "/" +
          std::to_string(n.value("closed_loop", 0)) + " |";
    for (const char* k : {"l2_1s", "l2_2s", "l2_3s", "l2_avg"}) md += " " + cell(ol[k]) + " |";
    for (const char* k : {"col_1s", "col_2s", "col_3s", "col_avg"})
      md += " " + cell(ol[k], "%.4f") + " |";
    md += " " + cell(ol["map_map"]) + " | " + cell(ol["smooth_plan"]) + " |";
    for (const char* k : {"driving_score", "success_rate", "collisions_per_km"})
      md += " " + cell(cl[k]) + " |";
    md += " " + cell(cl["planner_ms"], "%.1f") + " | " + cell(r["call_ms"], "%.1f");
    if (r["call_vs_full"].is_number()) md += " (" + cell(r["call_vs_full"], "%.2f") + ")";
    md += " |\n";
  }
  md += "\nDifference from " + full_label + " (row − full). Closed loop with a " +
        std::to_string(pct) +
        " % interval from a hierarchical bootstrap (training seeds, then (scenario, seed) "
        "pairs); open loop L2 and collision rate with one over training seeds, then "
        "evaluation samples, where the rows' per-sample figures are there (the collision "
        "rate's pooled over its steps), else as the difference of the seed means; map mAP as "
        "the difference of the seed means (an AP is not a sum over samples). With one "
        "training seed a side, an interval holds only the spread of the pairs or samples, not "
        "training's.\n\n"
        "| row | Δ DS | Δ success | Δ route completion | Δ col/km | Δ L2 avg | Δ col avg | "
        "Δ map mAP |\n|---|---|---|---|---|---:|---:|---:|\n";
  for (const auto& r : t["rows"]) {
    if (r.value("full", false)) continue;
    const auto& d = r["diff"];
    md += "| " + r.value("label", std::string()) + " |";
    for (const char* k : {"driving_score", "success_rate", "route_completion", "collisions_per_km"})
      md += " " + diffCell(d.value(k, nlohmann::json())) + " |";
    const auto& od = r["open_loop_diff"];
    const auto ci = r.value("open_loop_ci", nlohmann::json::object());
    for (const auto& [k, f] : {std::pair{"l2_avg", "%+.3f"}, std::pair{"col_avg", "%+.4f"}})
      md += " " + (ci.contains(k) ? diffCell(ci[k], f) : cell(od.value(k, nlohmann::json()), f)) +
            " |";
    md += " " + cell(od.value("map_map", nlohmann::json()), "%+.3f") + " |\n";
  }
  std::set<std::string> classes;
  for (const auto& r : t["rows"]) {
    const nlohmann::json of_row = r["closed_loop"].value("by_class", nlohmann::json::object());
    for (const auto& [cls, a] : of_row.items()) classes.insert(cls);
  }
  if (!classes.empty()) {
    md += "\nClosed loop by scenario class: driving score / success rate (means over seeds).\n\n" +
          tableHeader(classes);
    for (const auto& r : t["rows"]) {
      md += "| " + r.value("label", std::string()) + " |";
      const auto bc = r["closed_loop"].value("by_class", nlohmann::json::object());
      for (const auto& cls : classes) {
        const auto a = bc.value(cls, nlohmann::json::object());
        md += " " + cell(a.value("driving_score", nlohmann::json())) + " / " +
              cell(a.value("success_rate", nlohmann::json())) + " |";
      }
      md += "\n";
    }
  }
  md +=
      "\nGeometry of the outputs (open loop): mean over training seeds, [min, max] over them. "
      "Map: mean |turning angle| between segments of confident polylines (rad) and their "
      "Chamfer distance to the nearest ground-truth element (m); plan and predicted futures "
      "(most probable mode): RMS jerk (m/s³) and the share of consecutive turns that flip "
      "sign (zig-zag).\n\n" +
      tableHeader(kGeometry);
  for (const auto& r : t["rows"]) {
    md += "| " + r.value("label", std::string()) + " |";
    const auto range = r.value("open_loop_range", nlohmann::json::object());
    for (const char* k : kGeometry) {
      md += " " + cell(r["open_loop"].value(k, nlohmann::json()));
      const auto rg = range.value(k, nlohmann::json());
      if (rg.is_array() && rg.size() == 2) md += " [" + cell(rg[0]) + ", " + cell(rg[1]) + "]";
      md += " |";
    }
    md += "\n";
  }
  md += geometryDiffMarkdown(t, full_label, pct);
  md +=
      "\nWall time per row, s (sum over its training seeds).\n\n"
      "| row | training | open loop | closed loop | total |\n|---|---:|---:|---:|---:|\n";
  for (const auto& r : t["rows"]) {
    const auto& s = r["time_s"];
    md += "| " + r.value("label", std::string()) + " | " + cell(s["train"], "%.0f") + " | " +
          cell(s["open_loop"], "%.0f") + " | " + cell(s["closed_loop"], "%.0f") + " | " +
          cell(s["total"], "%.0f") + " |\n";
  }
  return md;
}

void writeAblationOutputs(const nlohmann::json& t, const std::string& out) {
  writeFileAtomically(out + "/table2.json", t.dump(2) + "\n");
  writeFileAtomically(out + "/table2.md", ablationMarkdown(t));
  std::vector<ChartItem> ds, diff, l2, l2_diff;
  for (const auto& r : t["rows"]) {
    const std::string label = r.value("label", std::string());
    const bool full = r.value("full", false);
    ChartItem a{label, val(r["closed_loop"], "driving_score"), kNaN, kNaN, {}, full};
    ChartItem b{label, val(r["open_loop"], "l2_avg"), kNaN, kNaN, {}, full};
    for (const auto& s : r["per_seed"]) {
      a.dots.push_back(val(s.value("closed_loop", nlohmann::json::object()), "driving_score"));
      b.dots.push_back(val(s.value("open_loop", nlohmann::json::object()), "l2_avg"));
    }
    ds.push_back(a), l2.push_back(b);
    const auto d = r["diff"].value("driving_score", nlohmann::json::object());
    diff.push_back({label,
                    full ? 0.0 : val(d, "diff"),
                    full ? kNaN : val(d, "ci_low"),
                    full ? kNaN : val(d, "ci_high"),
                    {},
                    full});
    const auto dl =
        r.value("open_loop_ci", nlohmann::json::object()).value("l2_avg", nlohmann::json::object());
    l2_diff.push_back({label,
                       full ? 0.0 : val(dl, "diff"),
                       full ? kNaN : val(dl, "ci_low"),
                       full ? kNaN : val(dl, "ci_high"),
                       {},
                       full});
  }
  const int pct = int(std::lround(100 * t["bootstrap"].value("confidence", 0.95)));
  if (!writePanels(
          {intervalPanel("closed-loop driving score (dots: seeds)", ds, false),
           intervalPanel("driving score - full, " + std::to_string(pct) + " % CI", diff, true),
           intervalPanel("open-loop L2 avg, m (dots: seeds)", l2, false),
           intervalPanel("L2 avg - full, m, " + std::to_string(pct) + " % CI", l2_diff, true)},
          out + "/table2.png"))
    spdlog::warn("{}/table2.png: not written", out);
  try {
    writeAblatePage(t, out);
  } catch (const std::exception& e) {
    spdlog::error("report.html: {}", e.what());
  }
}

}  // namespace invd
