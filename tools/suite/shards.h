// Sharded suites: a suite's (scenario, seed) list cut into N deterministic slices balanced by
// expected duration (`--shard I/N`), and the merge of shard outputs back into one suite result
// that equals a one-machine run (`invdrive merge`).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/suite/suite_runner.h"

namespace invd {

struct ShardSpec {
  int index = 0, count = 1;  // 0 <= index < count
};

// "I/N" with 0 <= I < N <= 10000; throws ConfigError otherwise.
ShardSpec parseShard(const std::string& text);

// The jobs of shard `s`, as indices into `jobs` in suite order. Longest expected duration first,
// each job goes to the slice with the least expected time so far (ties: the lower slice), so
// the slices' totals differ by at most one job's duration and every job is in exactly one slice.
std::vector<size_t> shardJobs(const std::vector<SuiteJob>& jobs, const ShardSpec& s);

// shard.json of a shard's output folder: the suite, the shard, every (name, seed) of the whole
// suite and the run's provenance (planner, weights, loop config, version).
nlohmann::json shardManifest(const std::string& suite, const ShardSpec& s,
                             const std::vector<SuiteJob>& all_jobs,
                             const nlohmann::json& provenance);

struct MergedShards {
  nlohmann::json first;              // the first folder's results file
  std::vector<nlohmann::json> runs;  // every run's result, in suite order
};

// Merges shard output folders (each with shard.json and `results_file`, whose `list_key` lists
// its runs: results.json / scenarios for suites, index.json / rollouts for datasets). Throws
// ConfigError naming the folder for a shard of another suite, planner, weights, loop config or
// code version, and listing missing and duplicated runs by name.
MergedShards mergeShards(const std::vector<std::string>& dirs, const std::string& results_file,
                         const std::string& list_key);

}  // namespace invd
