// Runs a suite: each (scenario, seed) in its own child process (`invdrive run-one`), several at
// a time; a crash, SUMO error or timeout in one is recorded and the suite goes on.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tools/report/results.h"

namespace invd {

struct SuiteJob {
  std::string scenario_file;
  std::string name;
  int seed = 0;
  double duration = 0;
};

struct SuiteRunOptions {
  std::string program;  // the invdrive binary
  std::string child_command = "run-one";
  std::vector<std::string> child_args;  // after `run-one FILE --seed S --out F`: planner etc.
  std::string out_dir;
  int workers = 1;
  bool resume = false;
  double timeout_factor = 20, min_timeout = 120;  // wall s per job: max(min, factor * duration)
  bool quiet = false;
  // When set: stamped as "provenance" on every result, and --resume reuses a result only when
  // it is well formed and its stamp equals this one (provenance.h).
  std::function<nlohmann::json(const SuiteJob&)> provenance;
  // When set, the forked child runs this in place of exec'ing `program child_command` (stdout
  // and stderr already go to the job's log) and exits with what it returns (an exception: 1).
  std::function<int(const SuiteJob&, const std::string& result_path)> child_main;
  // Forks (default fork(2)); for callers whose runtime must be told about it (Python).
  std::function<int()> fork_process;
};

// Empty when a stored result of `job` can be reused as it is; otherwise why it must rerun.
std::string staleReason(const nlohmann::json& stored, const SuiteJob& job,
                        const SuiteRunOptions& options);

// The result file of a job inside out_dir/scenarios/.
std::string jobResultPath(const std::string& out_dir, const SuiteJob& job);

// Runs the jobs and returns their results in job order.
std::vector<nlohmann::json> runSuiteJobs(const std::vector<SuiteJob>& jobs,
                                         const SuiteRunOptions& options);

}  // namespace invd
