#include "tools/report/results.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sim/metrics/suite_metrics.h"

namespace invd {

nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": no such file");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not JSON: " + e.what());
  }
}

nlohmann::json errorResult(const std::string& name, int seed, const std::string& kind,
                           const std::string& error) {
  return {{"name", name},
          {"seed", seed},
          {"status", "error"},
          {"error_kind", kind},
          {"error", error},
          {"ended_by", "error"},
          {"metrics", failedRunMetrics()}};
}

nlohmann::json interruptedResult(const std::string& name, int seed, int signal) {
  return {{"name", name}, {"seed", seed}, {"status", "interrupted"}, {"signal", signal}};
}

bool isInterrupted(const nlohmann::json& result) {
  return result.value("status", "") == "interrupted";
}

std::vector<SuiteEntry> suiteEntries(const std::vector<nlohmann::json>& scenarios) {
  std::vector<SuiteEntry> out;
  for (const auto& s : scenarios) {
    const bool failed = s.value("status", "error") != "ok";
    nlohmann::json metrics = s.value("metrics", nlohmann::json());
    if (failed && !metrics.is_object()) metrics = failedRunMetrics();
    out.push_back({metrics, s.value("timing", nlohmann::json()), failed});
  }
  return out;
}

std::vector<RunEntry> compareEntries(const nlohmann::json& results) {
  const auto scenarios = results.at("scenarios").get<std::vector<nlohmann::json>>();
  const auto entries = suiteEntries(scenarios);
  std::vector<RunEntry> out;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const auto& s = scenarios[i];
    RunEntry e{s.at("name").get<std::string>(), s.at("seed").get<long long>(), entries[i].metrics,
               ""};
    if (entries[i].failed)
      e.failure = s.value("error_kind", "error") + ": " + s.value("error", std::string());
    out.push_back(std::move(e));
  }
  return out;
}

int suiteExitCode(const std::vector<nlohmann::json>& scenarios) {
  for (const auto& s : scenarios)
    if (isInterrupted(s)) return 128 + s.value("signal", 15);
  for (const auto& s : scenarios)
    if (s.value("status", "error") != "ok") return 1;
  return 0;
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

// Per scenario class (the runs' "classes"): the suite figures over that class's runs.
nlohmann::json byClass(const std::vector<nlohmann::json>& scenarios) {
  const std::vector<SuiteEntry> entries = suiteEntries(scenarios);
  std::map<std::string, std::vector<SuiteEntry>> runs;
  for (size_t i = 0; i < scenarios.size(); ++i)
    for (const auto& c : scenarios[i].value("classes", nlohmann::json::array()))
      runs[c.get<std::string>()].push_back(entries[i]);
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [cls, e] : runs) out[cls] = toJson(aggregate(e));
  return out;
}

// Whether any run's planner read the ground-truth scene (run-one's "privileged").
bool anyPrivileged(const std::vector<nlohmann::json>& scenarios) {
  for (const auto& s : scenarios)
    if (s.value("privileged", false)) return true;
  return false;
}

std::string markdown(const SuiteReport& r, const nlohmann::json& aggregate) {
  std::ostringstream md;
  md << "# " << r.suite << " — " << r.planner << "\n\n";
  md << "Weights: " << (r.weights.empty() ? "none" : r.weights) << "\n\n";
  if (anyPrivileged(r.scenarios))
    md << "Privileged: yes (the planner reads the ground-truth scene)\n\n";
  md << "## Suite\n\n";
  md << "| figure | value |\n|---|---|\n";
  for (const auto& [k, v] : aggregate.items()) md << "| " << k << " | " << fmt(v) << " |\n";
  const nlohmann::json classes = byClass(r.scenarios);
  if (!classes.empty()) {
    md << "\n## By scenario class\n\n| class | runs | driving_score | success_rate | "
          "collisions_per_km | at_fault_collisions | off_road | route_completion |\n"
          "|---|---|---|---|---|---|---|---|\n";
    for (const auto& [cls, a] : classes.items())
      md << "| " << cls << " | " << a.value("scenarios_ok", 0) + a.value("scenarios_error", 0)
         << " | " << fmt(a.value("driving_score", nlohmann::json())) << " | "
         << fmt(a.value("success_rate", nlohmann::json())) << " | "
         << fmt(a.value("collisions_per_km", nlohmann::json())) << " | "
         << fmt(a.value("at_fault_collisions", nlohmann::json())) << " | "
         << fmt(a.value("off_road", nlohmann::json())) << " | "
         << fmt(a.value("route_completion", nlohmann::json())) << " |\n";
  }
  const std::vector<std::string> cols{"driving_score",
                                      "route_completion",
                                      "collisions",
                                      "at_fault_collisions",
                                      "off_road",
                                      "wrong_way",
                                      "red_light",
                                      "events_skipped",
                                      "planner_faults",
                                      "progress_ratio",
                                      "min_ttc",
                                      "comfort",
                                      "cls",
                                      "success"};
  md << "\n## Scenarios\n\n| scenario | seed | status | ended_by |";
  for (const auto& c : cols) md << " " << c << " |";
  md << "\n|---|---|---|---|";
  for (size_t i = 0; i < cols.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& s : r.scenarios) {
    md << "| " << s["name"].get<std::string>() << " | " << s["seed"] << " | "
       << s["status"].get<std::string>() << " | " << s.value("ended_by", "–") << " |";
    for (const auto& c : cols)
      md << " " << (s.contains("metrics") ? fmt(s["metrics"].value(c, nlohmann::json())) : "")
         << " |";
    md << "\n";
  }
  bool header = false;
  for (const auto& s : r.scenarios) {
    if (s["status"] == "ok") continue;
    if (!header) md << "\n## Failed runs (scored 0, kept in every mean)\n\n";
    header = true;
    md << "- " << s["name"].get<std::string>() << " (seed " << s["seed"] << "), "
       << s.value("error_kind", "error") << ": " << s.value("error", "") << "\n";
  }
  header = false;
  for (const auto& s : r.scenarios)
    for (const auto& e : s.value("events", nlohmann::json::array())) {
      if (e.value("status", "") != "skipped") continue;
      if (!header) md << "\n## Skipped events\n\n";
      header = true;
      md << "- " << s["name"].get<std::string>() << " (seed " << s["seed"]
         << "): " << e.value("type", "") << " at " << fmt(e.value("at", nlohmann::json()))
         << " s: " << e.value("reason", "") << "\n";
    }
  return md.str();
}

}  // namespace

void writeSuiteOutputs(const SuiteReport& report, const std::string& dir) {
  SuiteReport r = report;  // the runs that finished; the interrupted ones are listed apart
  nlohmann::json interrupted = nlohmann::json::array();
  r.scenarios.clear();
  for (const auto& s : report.scenarios) {
    if (isInterrupted(s))
      interrupted.push_back({{"name", s["name"]}, {"seed", s["seed"]}});
    else
      r.scenarios.push_back(s);
  }
  std::string csv = csvHeader() + "\n";
  const std::vector<SuiteEntry> entries = suiteEntries(r.scenarios);
  for (size_t i = 0; i < r.scenarios.size(); ++i) {
    const auto& s = r.scenarios[i];
    const ScenarioMetrics m = scenarioMetricsFromJson(entries[i].metrics, entries[i].timing);
    csv += csvRow(s["name"], s["seed"].get<long long>(), s["status"], &m) + "\n";
  }
  const SuiteMetrics agg = aggregate(entries);
  nlohmann::json j;
  j["suite"] = r.suite;
  j["planner"] = r.planner;
  j["weights"] = r.weights.empty() ? nlohmann::json() : nlohmann::json(r.weights);
  j["privileged"] = anyPrivileged(r.scenarios);
  // The run-level provenance its scenarios share (provenance.h).
  for (const auto& s : r.scenarios)
    if (s.contains("provenance")) {
      nlohmann::json p;
      for (const char* k : {"planner", "weights_sha256", "loop_config_sha256", "version"})
        p[k] = s["provenance"].value(k, nlohmann::json());
      j["provenance"] = p;
      break;
    }
  j["aggregate"] = toJson(agg);
  j["by_class"] = byClass(r.scenarios);
  j["timing"] = toTimingJson(agg);
  j["scenarios"] = r.scenarios;
  if (!interrupted.empty()) j["interrupted"] = interrupted;
  writeFileAtomically(dir + "/results.json", j.dump(2) + "\n");
  writeFileAtomically(dir + "/results.csv", csv);
  std::string md = markdown(r, j["aggregate"]);
  if (!interrupted.empty()) {
    md += "\n## Interrupted (not run; `--resume` runs them)\n\n";
    for (const auto& s : interrupted)
      md += "- " + s["name"].get<std::string>() + " seed " + std::to_string(s["seed"].get<int>()) +
            "\n";
  }
  writeFileAtomically(dir + "/report.md", md);
}

}  // namespace invd
