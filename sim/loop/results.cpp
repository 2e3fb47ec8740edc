#include "sim/loop/results.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/metrics/suite_metrics.h"

namespace invd {

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

nlohmann::json scenarioResult(const std::string& name, int seed, const ScenarioRun& run) {
  if (run.status != "ok") return errorResult(name, seed, run.error);
  const ScenarioMetrics m = computeMetrics(run.record);
  nlohmann::json j;
  j["name"] = name;
  j["seed"] = seed;
  j["status"] = "ok";
  j["metrics"] = toJson(m);
  j["route_length_m"] = std::round(run.record.route_length * 1000) / 1000;
  j["route_completed"] = run.record.route_completed;
  j["ticks"] = run.record.ticks.size();
  j["timing"] = toTimingJson(m);
  return j;
}

nlohmann::json errorResult(const std::string& name, int seed, const std::string& error) {
  return {{"name", name}, {"seed", seed}, {"status", "error"}, {"error", error}};
}

namespace {

std::string fmt(const nlohmann::json& v) {
  if (v.is_null()) return "–";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v.get<double>());
    return buf;
  }
  return v.dump();
}

std::string markdown(const SuiteReport& r, const nlohmann::json& aggregate) {
  std::ostringstream md;
  md << "# " << r.suite << " — " << r.planner << "\n\n";
  md << "Weights: " << (r.weights.empty() ? "none" : r.weights) << "\n\n## Suite\n\n";
  md << "| figure | value |\n|---|---|\n";
  for (const auto& [k, v] : aggregate.items()) md << "| " << k << " | " << fmt(v) << " |\n";
  const std::vector<std::string> cols{"driving_score", "route_completion", "collisions",
                                      "at_fault_collisions", "off_road", "red_light",
                                      "progress_ratio", "min_ttc", "comfort", "cls", "success"};
  md << "\n## Scenarios\n\n| scenario | seed | status |";
  for (const auto& c : cols) md << " " << c << " |";
  md << "\n|---|---|---|";
  for (size_t i = 0; i < cols.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& s : r.scenarios) {
    md << "| " << s["name"].get<std::string>() << " | " << s["seed"] << " | "
       << s["status"].get<std::string>() << " |";
    for (const auto& c : cols)
      md << " " << (s.contains("metrics") ? fmt(s["metrics"].value(c, nlohmann::json())) : "")
         << " |";
    md << "\n";
  }
  for (const auto& s : r.scenarios)
    if (s["status"] != "ok")
      md << "\n- " << s["name"].get<std::string>() << " (seed " << s["seed"]
         << "): " << s.value("error", "") << "\n";
  return md.str();
}

}  // namespace

void writeSuiteOutputs(const SuiteReport& r, const std::string& dir) {
  std::vector<ScenarioMetrics> ok;
  int errors = 0;
  std::string csv = csvHeader() + "\n";
  for (const auto& s : r.scenarios) {
    const bool is_ok = s["status"] == "ok";
    ScenarioMetrics m;
    if (is_ok) {
      m = scenarioMetricsFromJson(s["metrics"], s.value("timing", nlohmann::json()));
      ok.push_back(m);
    } else {
      ++errors;
    }
    csv += csvRow(s["name"], s["seed"].get<long long>(), s["status"], is_ok ? &m : nullptr) +
           "\n";
  }
  const SuiteMetrics agg = aggregate(ok, errors);
  nlohmann::json j;
  j["suite"] = r.suite;
  j["planner"] = r.planner;
  j["weights"] = r.weights.empty() ? nlohmann::json() : nlohmann::json(r.weights);
  j["aggregate"] = toJson(agg);
  j["timing"] = toTimingJson(agg);
  j["scenarios"] = r.scenarios;
  writeFileAtomically(dir + "/results.json", j.dump(2) + "\n");
  writeFileAtomically(dir + "/results.csv", csv);
  writeFileAtomically(dir + "/report.md", markdown(r, j["aggregate"]));
}

}  // namespace invd
