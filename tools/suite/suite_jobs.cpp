#include "tools/suite/suite_jobs.h"

#include <map>
#include <memory>

#include "sim/loop/config.h"
#include "sim/traffic/route_path.h"
#include "tools/suite/provenance.h"

namespace invd {

std::vector<SuiteJob> planJobs(const std::string& target, int seed_override, std::string* suite) {
  std::vector<std::string> files;
  std::vector<int> seeds;
  if (isSuiteFile(target)) {
    const SuiteSpec s = loadSuite(target);
    files = s.scenario_files;
    seeds = s.seeds;
    if (suite) *suite = s.name;
  } else {
    files = {target};
  }
  if (seed_override >= 0) seeds = {seed_override};
  std::map<std::string, std::unique_ptr<RoadNetwork>> nets;
  std::vector<SuiteJob> jobs;
  std::map<std::string, std::string> names;
  for (const auto& f : files) {
    ScenarioSpec spec = loadScenario(f);
    if (names.count(spec.name))
      throw ConfigError(f + ": name: '" + spec.name + "' is also the name of " + names[spec.name]);
    names[spec.name] = f;
    auto& net = nets[spec.map_path];
    if (!net) net = std::make_unique<RoadNetwork>(RoadNetwork::load(spec.map_path));
    resolveAndCheck(spec, *net);
    layOutRoute(*net, spec.ego.route.edges, spec.ego.depart_lane);
    for (int seed : seeds.empty() ? std::vector<int>{spec.seed} : seeds)
      jobs.push_back({f, spec.name, seed, spec.duration});
  }
  if (suite && suite->empty()) *suite = jobs.empty() ? "" : jobs.front().name;
  return jobs;
}

std::function<nlohmann::json(const SuiteJob&)> jobStamp(const nlohmann::json& run) {
  auto stamps = std::make_shared<std::map<std::string, nlohmann::json>>();  // per scenario file
  return [run, stamps](const SuiteJob& job) {
    auto it = stamps->find(job.scenario_file);
    if (it == stamps->end())
      it = stamps
               ->emplace(job.scenario_file, jobProvenance(run, job.scenario_file,
                                                          loadScenario(job.scenario_file).map_path))
               .first;
    return it->second;
  };
}

}  // namespace invd
