// invdrive compare: the paired comparison of two finished runs (two results.json), or of two
// planners / checkpoints on one suite, run here (resumed in DIR); tables, a chart, the page and
// with --video a side-by-side video of the run where the two differ most.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "sim/metrics/compare.h"
#include "tools/commands.h"
#include "tools/compare_video.h"
#include "tools/interval_chart.h"
#include "tools/python_planner.h"
#include "tools/report/html_report.h"
#include "tools/report/results.h"
#include "tools/suite/provenance.h"

namespace invd {
namespace fs = std::filesystem;
namespace {

nlohmann::json parseResults(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": no such file");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw ConfigError(path + ": not JSON: " + e.what());
  }
}

std::vector<RunEntry> entriesOf(const std::string& path, const nlohmann::json& j) {
  try {
    return compareEntries(j);
  } catch (const std::exception& e) {
    throw ConfigError(path + ": not a results.json: " + e.what());
  }
}

// compare.png: B - A of the scores and of the infraction counts, with their intervals.
void writeCompareChart(const nlohmann::json& cmp, const std::string& png) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  auto items = [&](const std::vector<std::string>& names) {
    std::vector<ChartItem> out;
    for (const auto& f : cmp["figures"]) {
      const std::string n = f.value("name", std::string());
      if (std::find(names.begin(), names.end(), n) == names.end()) continue;
      auto v = [&](const char* k) {
        const auto x = f.value(k, nlohmann::json());
        return x.is_number() ? x.get<double>() : kNaN;
      };
      out.push_back({n, v("mean_diff"), v("ci_low"), v("ci_high"), {}, false});
    }
    return out;
  };
  const int pct = int(std::lround(100 * cmp.value("confidence", 0.95)));
  const std::string title = "B - A, " + std::to_string(pct) + " % CI: ";
  writePanels({intervalPanel(title + "scores",
                             items({"driving_score", "cls", "success", "route_completion",
                                    "progress_ratio", "comfort", "speed_compliance"}),
                             true, 520),
               intervalPanel(title + "infractions per run (lower is better)",
                             items({"collisions", "at_fault_collisions", "off_road", "red_light",
                                    "wrong_way", "planner_faults"}),
                             true, 520)},
              png);
}

int compareResults(const std::string& a, const std::string& b, const std::string& out,
                   const CompareOptions& opts) {
  nlohmann::json cmp;
  try {
    const nlohmann::json ja = parseResults(a), jb = parseResults(b);
    cmp = compareRuns(entriesOf(a, ja), entriesOf(b, jb), opts);
    cmp["warnings"] = provenanceWarnings(ja, jb);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  for (const auto& w : cmp["warnings"]) spdlog::warn("{}", w.get<std::string>());
  const std::string md = compareMarkdown(cmp);
  std::printf("%s", md.c_str());
  if (!out.empty()) {
    fs::create_directories(out);
    writeFileAtomically(out + "/compare.json", cmp.dump(2) + "\n");
    writeFileAtomically(out + "/compare.md", md);
    writeCompareChart(cmp, out + "/compare.png");
    try {
      spdlog::info("page: {}", writeComparePage(cmp, a, b, out));
    } catch (const std::exception& e) {
      spdlog::error("report.html: {}", e.what());
    }
  }
  return 0;
}

// --a / --b: "invdriver:W", "ego-mlp:W", a checkpoint W.pt (InVDriver, else ego-MLP), or a
// planner name.
CompareSide parseSide(const std::string& spec, const std::string& flag, int width, int height) {
  CompareSide s;
  const CameraRig rig = CameraRig::nuscenes(width, height);
  for (const std::string p : {"invdriver", "ego-mlp"})
    if (spec.rfind(p + ":", 0) == 0) {
      s.planner = p;
      s.weights = spec.substr(p.size() + 1);
      if (!fs::is_regular_file(s.weights))
        throw ConfigError(flag + " " + spec + ": no such checkpoint");
      checkWeights(p, s.weights, rig);
    }
  if (s.planner.empty() && spec.size() > 3 && spec.substr(spec.size() - 3) == ".pt") {
    if (!fs::is_regular_file(spec)) throw ConfigError(flag + " " + spec + ": no such checkpoint");
    s.weights = spec;
    for (const char* p : {"invdriver", "ego-mlp"}) try {
        checkWeights(p, spec, rig);
        s.planner = p;
        break;
      } catch (const std::exception&) {
      }
    if (s.planner.empty())
      throw ConfigError(flag + " " + spec + ": neither an InVDriver nor an ego-MLP checkpoint");
  }
  if (s.planner.empty()) {
    const auto names = plannerNames();
    if (!isPythonPlanner(spec) && std::find(names.begin(), names.end(), spec) == names.end())
      throw ConfigError(flag + " " + spec + ": neither a checkpoint (.pt) nor a planner (" +
                        CLI::detail::join(names) + ", python:M:F)");
    if (spec == "invdriver" || spec == "ego-mlp")
      throw ConfigError(flag + " " + spec + ": give its checkpoint (W.pt or " + spec + ":W)");
    s.planner = spec;
  }
  s.label =
      s.weights.empty() ? s.planner : s.planner + " (" + fs::path(s.weights).stem().string() + ")";
  return s;
}

int compareSides(const CompareArgs& a, const std::string& program) {
  CompareSide sa, sb;
  try {
    sa = parseSide(a.a, "--a", a.width, a.height);
    sb = parseSide(a.b, "--b", a.width, a.height);
    if (sa.label == sb.label) sa.label = "A: " + sa.label, sb.label = "B: " + sb.label;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  fs::create_directories(a.out);
  for (const auto* s : {&sa, &sb}) {
    RunArgs r;
    r.target = a.inputs[0];
    r.planner = s->planner;
    r.weights = s->weights;
    r.out = a.out + (s == &sa ? "/a" : "/b");
    r.workers = a.workers;
    r.threads = a.threads;
    r.loop_config = a.loop_config;
    r.width = a.width;
    r.height = a.height;
    r.resume = true;  // a finished run of the same planner, weights and code is kept
    spdlog::info("compare: {} -> {}", s->label, r.out);
    if (cmdRun(r, program) == 2) return 2;
  }
  CompareOptions o;
  o.label_a = sa.label;
  o.label_b = sb.label;
  const std::string ra = a.out + "/a/results.json", rb = a.out + "/b/results.json";
  if (a.video) {
    try {
      writeCompareVideo(a.inputs[0], ra, rb, sa, sb, a, program);
    } catch (const std::exception& e) {
      spdlog::error("compare video: {}", e.what());
    }
  }
  return compareResults(ra, rb, a.out, o);
}

}  // namespace

CLI::App* addCompareCommand(CLI::App& app, CompareArgs& a) {
  auto* cmd = app.add_subcommand(
      "compare",
      "paired comparison: two results.json files, or SUITE --a X --b Y (planners or .pt "
      "checkpoints, run here)");
  cmd->add_option("inputs", a.inputs, "A/results.json B/results.json, or SUITE with --a/--b")
      ->required()
      ->expected(1, 2)
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a.out, "folder for compare.json, compare.md, compare.png, report.html");
  cmd->add_option("--a", a.a,
                  "baseline: a planner name or a checkpoint (.pt, invdriver:W, "
                  "ego-mlp:W)");
  cmd->add_option("--b", a.b, "the other side, as --a");
  cmd->add_option("--workers", a.workers, "parallel scenarios")->check(CLI::Range(1, 64));
  cmd->add_option("--threads", a.threads, "threads of a learned planner")->check(CLI::Range(1, 64));
  cmd->add_option("--loop-config", a.loop_config, "closed-loop settings YAML")
      ->check(CLI::ExistingFile);
  cmd->add_option("--width", a.width, "camera image width")->check(CLI::Range(16, 4096));
  cmd->add_option("--height", a.height, "camera image height")->check(CLI::Range(16, 4096));
  cmd->add_flag("--video", a.video,
                "side-by-side video (OUT/compare.mp4) of the run where the two differ most");
  return cmd;
}

int cmdCompare(const CompareArgs& a, const std::string& program) {
  const bool sides = !a.a.empty() || !a.b.empty();
  if (sides) {
    if (a.a.empty() || a.b.empty() || a.inputs.size() != 1 || a.out.empty()) {
      spdlog::error("compare SUITE --a X --b Y --out DIR: one suite, both sides and --out");
      return 2;
    }
    return compareSides(a, program);
  }
  if (a.inputs.size() != 2) {
    spdlog::error("compare: two results.json files (or SUITE --a X --b Y --out DIR)");
    return 2;
  }
  if (a.video) {
    spdlog::error("compare --video needs SUITE --a X --b Y (it reruns the run that differs most)");
    return 2;
  }
  return compareResults(a.inputs[0], a.inputs[1], a.out, CompareOptions{});
}

int cmdCompare(const std::string& a, const std::string& b, const std::string& out) {
  return compareResults(a, b, out, CompareOptions{});
}

}  // namespace invd
