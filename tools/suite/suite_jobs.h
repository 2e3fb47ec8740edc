// The (scenario, seed) jobs of a scenario or suite file, every scenario checked against its
// network, and the provenance stamp each job's result carries.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/suite/suite_runner.h"

namespace invd {

// Loads and checks every scenario of a scenario or suite file against its network: the jobs.
// Throws ConfigError / std::runtime_error on bad input.
std::vector<SuiteJob> planJobs(const std::string& target, int seed_override, std::string* suite);

// The provenance stamp of a suite's jobs (tools/suite/provenance.h), each scenario hashed once.
// `run` is runProvenance(planner, weights, loop config), computed once by the caller.
std::function<nlohmann::json(const SuiteJob&)> jobStamp(const nlohmann::json& run);

}  // namespace invd
