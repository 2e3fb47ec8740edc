// The invdrive binary end to end: suites in child processes, errors recorded, resume, exit codes.
#include "tools/suite/suite_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "planner/dataset.h"
#include "sim/loop/config.h"
#include "sim/metrics/compare.h"
#include "tools/report/results.h"
#include "tools/suite/provenance.h"

namespace invd {
namespace {
namespace fs = std::filesystem;

const std::string kInvdrive = std::string(INVD_BINARY_DIR) + "/tools/invdrive";
const std::string kSource = INVD_SOURCE_DIR;

int sh(const std::string& cmd) {
  const int rc = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(SuiteRunner, SmokeSuiteWithTwoWorkersWritesEveryOutput) {
  const fs::path out = freshDir("invd_suite_smoke");
  ASSERT_EQ(sh(kInvdrive + " run " + kSource +
               "/scenarios/suites/smoke.yaml --planner idm "
               "--workers 2 --out " +
               out.string()),
            0);
  const auto j = readJson(out / "results.json");
  EXPECT_EQ(j["suite"], "smoke");
  EXPECT_EQ(j["planner"], "idm");
  ASSERT_EQ(j["scenarios"].size(), 3u);
  for (const auto& s : j["scenarios"]) EXPECT_EQ(s["status"], "ok") << s.dump();
  EXPECT_TRUE(fs::exists(out / "results.csv"));
  EXPECT_TRUE(fs::exists(out / "report.md"));
  EXPECT_TRUE(fs::exists(out / "report.html"));
  for (const auto& s : j["scenarios"]) {  // what report.html shows of each run
    const std::string stem = s["name"].get<std::string>() + "__s0";
    EXPECT_TRUE(fs::exists(out / "traces" / (stem + ".json"))) << stem;
    EXPECT_TRUE(fs::exists(out / "report_files" / (stem + ".bev.png"))) << stem;
  }
  EXPECT_EQ(j["aggregate"]["scenarios_ok"], 3);
  // Per scenario class: the lead-brake run brakes, the right turn turns.
  EXPECT_EQ(j["by_class"]["braking_lead"]["scenarios_ok"], 1) << j["by_class"].dump();
  EXPECT_GE(j["by_class"]["turn"]["scenarios_ok"].get<int>(), 1) << j["by_class"].dump();
  for (const auto& s : j["scenarios"]) {
    if (s["name"] == "smoke-arterial-straight") {
      EXPECT_TRUE(s["classes"].empty()) << s.dump();
    }
  }
  // idm reads the ground-truth scene: the results and both reports say so.
  EXPECT_EQ(j["privileged"], true);
  for (const auto& s : j["scenarios"]) EXPECT_EQ(s["privileged"], true);
  for (const char* page : {"report.md", "report.html"}) {
    std::ifstream f(out / page);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("rivileged"), std::string::npos) << page;
  }

  // `table` names a run with weights after them (ablations stay apart), a baseline plainly.
  auto learned = j;
  learned["weights"] = "planner/weights/ablations/invdriver-unmasked.pt";
  std::ofstream(out / "learned.json") << learned.dump();
  const fs::path table = out / "table.md";
  ASSERT_EQ(sh("(" + kInvdrive + " table " + (out / "results.json").string() + " " +
               (out / "learned.json").string() + " > " + table.string() + ")"),
            0);
  std::ifstream in(table);
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("| idm | smoke | 3 ok / 0 failed |"), std::string::npos) << md;
  EXPECT_NE(md.find("| idm (invdriver-unmasked) | smoke |"), std::string::npos) << md;
}

TEST(SuiteRunner, AFailingScenarioIsRecordedAndTheSuiteGoesOn) {
  // A network that reads as XML but that SUMO refuses (a junction is missing): valid input to
  // the checks, a SUMO error at run time.
  const fs::path dir = freshDir("invd_suite_fail");
  fs::create_directories(dir / "s");
  std::ifstream in(kSource + "/maps/arterial.net.xml");
  std::ofstream broken(dir / "broken.net.xml");
  for (std::string line; std::getline(in, line);)
    if (line.find("<junction id=\"E\"") == std::string::npos) broken << line << "\n";
  broken.close();
  std::ofstream(dir / "s/a_broken.yaml")
      << "name: broken\nmap: ../broken.net.xml\nduration: 5\nego: {route: [eb1], depart_pos: 50}\n";
  std::ofstream(dir / "s/b_fine.yaml")
      << "name: fine\nmap: " << kSource << "/maps/arterial.net.xml\nduration: 3\n"
      << "ego: {route: [eb1], depart_pos: 20}\n";
  std::ofstream(dir / "suite.yaml") << "name: mixed\nscenarios: ['s/*.yaml']\nseeds: [0]\n";
  const fs::path out = dir / "out";
  // The suite finished, but a run failed: exit code 1, every output written.
  ASSERT_EQ(sh(kInvdrive + " run " + (dir / "suite.yaml").string() + " --out " + out.string()), 1);
  const auto j = readJson(out / "results.json");
  ASSERT_EQ(j["scenarios"].size(), 2u);
  EXPECT_EQ(j["scenarios"][0]["name"], "broken");
  EXPECT_EQ(j["scenarios"][0]["status"], "error");
  EXPECT_EQ(j["scenarios"][0]["error_kind"], "simulator");
  EXPECT_EQ(j["scenarios"][0]["ended_by"], "error");
  EXPECT_EQ(j["scenarios"][0]["metrics"]["driving_score"], 0);
  EXPECT_FALSE(j["scenarios"][0]["error"].get<std::string>().empty());
  EXPECT_EQ(j["scenarios"][1]["status"], "ok");
  EXPECT_EQ(j["aggregate"]["scenarios_error"], 1);
  // The failure is in the mean: half of the fine run's score.
  EXPECT_NEAR(j["aggregate"]["driving_score"].get<double>(),
              0.5 * j["scenarios"][1]["metrics"]["driving_score"].get<double>(), 1e-12);

  // --resume keeps what was written: the ok result file is not rewritten.
  const fs::path done = out / "scenarios/fine__s0.json";
  const auto before = fs::last_write_time(done);
  ASSERT_EQ(
      sh(kInvdrive + " run " + (dir / "suite.yaml").string() + " --resume --out " + out.string()),
      1);
  EXPECT_EQ(fs::last_write_time(done), before);
}

// Two scenarios through the test child (see throwing_planner_child.cpp): "a-fine" and `second`.
std::vector<nlohmann::json> runWithChild(const std::string& tag, const std::string& second) {
  const fs::path dir = freshDir("invd_suite_" + tag);
  for (const std::string& name : {std::string("a-fine"), second})
    std::ofstream(dir / (name + ".yaml"))
        << "name: " << name << "\nmap: " << kSource << "/maps/arterial.net.xml\nduration: 4\n"
        << "ego: {route: [eb1], depart_pos: 20, depart_speed: 8}\n";
  const std::vector<SuiteJob> jobs{{(dir / "a-fine.yaml").string(), "a-fine", 0, 4},
                                   {(dir / (second + ".yaml")).string(), second, 0, 4}};
  SuiteRunOptions o;
  o.program = std::string(INVD_BINARY_DIR) + "/tests/tools/suite/throwing_planner_child";
  o.out_dir = (dir / "out").string();
  o.workers = 2;
  o.quiet = true;
  auto results = runSuiteJobs(jobs, o);
  writeSuiteOutputs({tag, "constant-velocity", "", results}, o.out_dir);
  return results;
}

// The loop config is parsed once, by run: its children read the parent's resolved copy and
// refuse one whose hash differs from what the parent handed them.
TEST(SuiteRunner, ChildrenReadTheLoopConfigTheParentChecked) {
  const fs::path dir = freshDir("invd_suite_loop_config");
  std::ofstream(dir / "loop.yaml") << "# a comment the copy does not keep\nreplan_period: 1.0\n";
  std::ofstream(dir / "fine.yaml")
      << "name: fine\nmap: " << kSource << "/maps/arterial.net.xml\nduration: 3\n"
      << "ego: {route: [eb1], depart_pos: 20}\n";
  const fs::path out = dir / "out";
  ASSERT_EQ(sh(kInvdrive + " run " + (dir / "fine.yaml").string() + " --loop-config " +
               (dir / "loop.yaml").string() + " --out " + out.string()),
            0);
  const fs::path resolved = out / "loop_config.resolved.yaml";
  ASSERT_TRUE(fs::exists(resolved));
  EXPECT_EQ(toYaml(loadLoopConfig(resolved.string())).find("replan_period: 1\n"), 0u);
  const std::string one = kInvdrive + " run-one " + (dir / "fine.yaml").string() +
                          " --loop-config " + resolved.string() + " --loop-config-sha256 ";
  const std::string hash = sha256File(resolved.string());
  EXPECT_EQ(sh(one + hash + " --out " + (dir / "a.json").string()), 0);
  std::ofstream(resolved, std::ios::app) << "# edited\n";
  EXPECT_EQ(sh(one + hash + " --out " + (dir / "b.json").string()), 2);
  EXPECT_FALSE(fs::exists(dir / "b.json"));
}

TEST(SuiteRunner, APlannerThatThrowsIsAFaultAndTheRunGoesOn) {
  const auto results = runWithChild("throw", "b-throw");
  ASSERT_EQ(results.size(), 2u);
  const auto& faulted = results[1];
  EXPECT_EQ(faulted["status"], "ok") << faulted.dump();
  EXPECT_GT(faulted["metrics"]["planner_faults"].get<int>(), 0);
  EXPECT_GT(faulted["metrics"]["planner_fault_rate"].get<double>(), 0.0);
  EXPECT_EQ(faulted["metrics"]["success"], 0);
  EXPECT_NE(faulted["first_planner_fault"].get<std::string>().find("injected"), std::string::npos);
  EXPECT_EQ(results[0]["metrics"]["planner_faults"], 0);
  const auto j = readJson(fs::path(testing::TempDir()) / "invd_suite_throw/out/results.json");
  EXPECT_GT(j["aggregate"]["planner_fault_rate"].get<double>(), 0.0);
  EXPECT_EQ(j["privileged"], false);  // the throwing planner reads the Observation only
}

TEST(SuiteRunner, ACrashedRunScoresZeroIsListedAndPaired) {
  const auto results = runWithChild("crash", "b-crash");
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0]["status"], "ok") << results[0].dump();
  const auto& failed = results[1];
  EXPECT_EQ(failed["status"], "error");
  EXPECT_EQ(failed["error_kind"], "crash");
  EXPECT_EQ(failed["metrics"]["driving_score"], 0);
  EXPECT_EQ(failed["metrics"]["cls"], 0);
  EXPECT_EQ(failed["metrics"]["success"], 0);
  EXPECT_EQ(suiteExitCode(results), 1);

  const fs::path dir = fs::path(testing::TempDir()) / "invd_suite_crash";
  const auto j = readJson(dir / "out/results.json");
  EXPECT_EQ(j["aggregate"]["scenarios_error"], 1);
  EXPECT_NEAR(j["aggregate"]["driving_score"].get<double>(),
              0.5 * results[0]["metrics"]["driving_score"].get<double>(), 1e-12);
  std::ifstream md_in(dir / "out/report.md");
  const std::string md((std::istreambuf_iterator<char>(md_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("b-crash (seed 0), crash: "), std::string::npos) << md;

  // compare pairs the failed run like any other (scored 0) and names it.
  const nlohmann::json cmp = compareRuns(compareEntries(j), compareEntries(j));
  EXPECT_EQ(cmp["pairs"], 2);
  ASSERT_EQ(cmp["failed_a"].size(), 1u);
  EXPECT_EQ(cmp["failed_a"][0]["name"], "b-crash");
  EXPECT_NE(compareMarkdown(cmp).find("b-crash (seed 0): crash:"), std::string::npos);
}

// A child that could not be started (the binary missing, e.g. rebuilt meanwhile) is recorded as
// not_started, not as the scenario's crash, and --resume runs it again.
TEST(SuiteRunner, ARunThatDidNotStartIsRecordedAsSuchAndResumeRunsIt) {
  const fs::path dir = freshDir("invd_suite_not_started");
  std::ofstream(dir / "n-one.yaml")
      << "name: n-one\nmap: " << kSource << "/maps/arterial.net.xml\nduration: 2\n"
      << "ego: {route: [eb1], depart_pos: 20, depart_speed: 8}\n";
  const std::vector<SuiteJob> jobs{{(dir / "n-one.yaml").string(), "n-one", 0, 2}};
  SuiteRunOptions o;
  o.program = (dir / "no-such-binary").string();
  o.out_dir = (dir / "out").string();
  o.quiet = true;
  const auto missing = runSuiteJobs(jobs, o);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0]["status"], "error");
  EXPECT_EQ(missing[0]["error_kind"], "not_started") << missing[0].dump();
  EXPECT_NE(missing[0]["error"].get<std::string>().find("could not start"), std::string::npos);
  EXPECT_EQ(staleReason(missing[0], jobs[0], o), "it did not start");
  o.program = std::string(INVD_BINARY_DIR) + "/tests/tools/suite/throwing_planner_child";
  o.resume = true;
  const auto rerun = runSuiteJobs(jobs, o);
  EXPECT_EQ(rerun[0]["status"], "ok") << rerun[0].dump();
}

// --resume reuses a result only when it is well formed and was made by the same planner,
// weights, loop config, scenario, network and code; anything else reruns.
TEST(SuiteRunner, ResumeReusesOnlyWhatMatches) {
  const fs::path dir = freshDir("invd_suite_resume");
  std::vector<SuiteJob> jobs;
  for (const std::string name : {"r-one", "r-two", "r-three"}) {
    std::ofstream(dir / (name + ".yaml"))
        << "name: " << name << "\nmap: " << kSource << "/maps/arterial.net.xml\nduration: 2\n"
        << "ego: {route: [eb1], depart_pos: 20, depart_speed: 8}\n";
    jobs.push_back({(dir / (name + ".yaml")).string(), name, 0, 2});
  }
  const std::string wa = (dir / "a.pt").string(), wb = (dir / "b.pt").string();
  std::ofstream(wa) << "weights A";
  std::ofstream(wb) << "weights B";
  auto stamp = [](const std::string& weights) {
    const auto run = runProvenance("constant-velocity", weights, "");
    return [run](const SuiteJob& j) {
      return jobProvenance(run, j.scenario_file, kSource + "/maps/arterial.net.xml");
    };
  };
  SuiteRunOptions o;
  o.program = std::string(INVD_BINARY_DIR) + "/tests/tools/suite/throwing_planner_child";
  o.out_dir = (dir / "out").string();
  o.workers = 2;
  o.quiet = true;
  o.provenance = stamp(wa);
  auto weightsOf = [&](size_t i) {
    return readJson(jobResultPath(o.out_dir, jobs[i]))["provenance"]["weights_sha256"];
  };
  runSuiteJobs(jobs, o);
  for (size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(weightsOf(i), sha256File(wa));
  o.resume = true;
  const auto kept = fs::last_write_time(jobResultPath(o.out_dir, jobs[0]));
  runSuiteJobs(jobs, o);  // same stamp: nothing reruns
  EXPECT_EQ(fs::last_write_time(jobResultPath(o.out_dir, jobs[0])), kept);
  o.provenance = stamp(wb);  // other weights: everything reruns
  const auto results = runSuiteJobs(jobs, o);
  for (size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(weightsOf(i), sha256File(wb));
  // A truncated and an empty result rerun; the third is kept.
  const std::string one = jobResultPath(o.out_dir, jobs[0]),
                    two = jobResultPath(o.out_dir, jobs[1]);
  const std::string text = results[0].dump();
  std::ofstream(one) << text.substr(0, text.size() / 2);
  std::ofstream(two) << "{}";
  const auto third = fs::last_write_time(jobResultPath(o.out_dir, jobs[2]));
  const auto again = runSuiteJobs(jobs, o);
  for (const auto& r : again) EXPECT_EQ(r["status"], "ok") << r.dump();
  EXPECT_EQ(again[0]["metrics"], results[0]["metrics"]);
  EXPECT_TRUE(again[1]["metrics"].is_object());
  EXPECT_EQ(fs::last_write_time(jobResultPath(o.out_dir, jobs[2])), third);
  // Why a stored result is stale.
  EXPECT_EQ(staleReason(nlohmann::json::object(), jobs[0], o), "not a result (no status)");
  nlohmann::json no_metrics{{"name", "r-one"}, {"seed", 0}, {"status", "ok"}};
  EXPECT_EQ(staleReason(no_metrics, jobs[0], o), "an ok result without metrics");
  EXPECT_NE(staleReason(again[1], jobs[0], o).find("another scenario"), std::string::npos);
}

// Everything but the wall-time figures, which differ from run to run.
nlohmann::json withoutTimings(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("timing");
    for (auto& [k, v] : j.items()) v = withoutTimings(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = withoutTimings(v);
  }
  return j;
}

TEST(SuiteRunner, MergedShardsEqualAOneMachineRun) {
  const fs::path dir = freshDir("invd_suite_shards");
  const std::string suite = kSource + "/scenarios/suites/smoke.yaml";
  const std::string common = " --planner constant-velocity --out ";
  ASSERT_EQ(sh(kInvdrive + " run " + suite + common + (dir / "whole").string()), 0);
  std::string shards;
  for (int i = 0; i < 2; ++i) {
    const fs::path d = dir / ("shard" + std::to_string(i));
    ASSERT_EQ(sh(kInvdrive + " run " + suite + common + d.string() + " --shard " +
                 std::to_string(i) + "/2"),
              0);
    shards += " " + d.string();
  }
  ASSERT_EQ(sh(kInvdrive + " merge" + shards + " --out " + (dir / "merged").string()), 0);
  const auto whole = readJson(dir / "whole/results.json");
  const auto merged = readJson(dir / "merged/results.json");
  ASSERT_EQ(merged["scenarios"].size(), 3u);
  EXPECT_EQ(withoutTimings(merged), withoutTimings(whole));
  EXPECT_TRUE(fs::exists(dir / "merged/scenarios/smoke-arterial-straight__s0.json"));
  // The page of the merged run, with every run's trace and thumbnail, equal to the whole run's.
  EXPECT_TRUE(fs::exists(dir / "merged/report.html"));
  for (const auto& s : whole["scenarios"]) {
    const std::string trace = "traces/" + s["name"].get<std::string>() + "__s0.json";
    EXPECT_EQ(readJson(dir / "merged" / trace), readJson(dir / "whole" / trace)) << trace;
    EXPECT_TRUE(
        fs::exists(dir / "merged/report_files" / (s["name"].get<std::string>() + "__s0.bev.png")));
  }
  // A shard missing, or given twice: refused, by name.
  EXPECT_EQ(
      sh(kInvdrive + " merge " + (dir / "shard0").string() + " --out " + (dir / "bad").string()),
      2);
  EXPECT_EQ(sh(kInvdrive + " merge" + shards + " " + (dir / "shard1").string() + " --out " +
               (dir / "bad").string()),
            2);
}

// --weights is loaded once before any run: a checkpoint of another model, a truncated one or a
// planner that takes none is refused with one line and exit code 2, and nothing runs.
TEST(SuiteRunner, BadWeightsAreRefusedBeforeTheSuiteStarts) {
  const fs::path dir = freshDir("invd_suite_weights");
  const std::string shipped = kSource + "/planner/weights/invdriver-masked.pt";
  const fs::path truncated = dir / "truncated.pt";
  {
    std::ifstream in(shipped, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    std::ofstream(truncated, std::ios::binary) << head;
  }
  const std::string suite = kSource + "/scenarios/suites/smoke.yaml";
  const std::string ego_mlp = kSource + "/planner/weights/ego-mlp/ego-mlp.pt";
  const std::vector<std::pair<std::string, std::string>> cases = {{"invdriver", truncated.string()},
                                                                  {"invdriver", ego_mlp},
                                                                  {"ego-mlp", shipped},
                                                                  {"idm", shipped}};
  for (const auto& [planner, weights] : cases) {
    SCOPED_TRACE(planner + " " + weights);
    const fs::path out = dir / ("out-" + planner), log = dir / "err.txt";
    const int rc =
        std::system((kInvdrive + " run " + suite + " --planner " + planner + " --weights " +
                     weights + " --out " + out.string() + " > " + log.string() + " 2>&1")
                        .c_str());
    EXPECT_EQ(WEXITSTATUS(rc), 2);
    std::ifstream in(log);
    const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.find("Exception raised from"), std::string::npos) << err;
    if (planner != "idm") {
      EXPECT_NE(err.find(weights), std::string::npos) << err;
    }
    EXPECT_FALSE(fs::exists(out / "scenarios")) << "a run started";
  }
}

TEST(SuiteRunner, MergedDatasetShardsEqualAOneMachineCollection) {
  const fs::path dir = freshDir("invd_dataset_shards");
  const std::string suite = kSource + "/scenarios/suites/smoke.yaml";
  ASSERT_EQ(sh(kInvdrive + " dataset " + suite + " --out " + (dir / "whole").string()), 0);
  std::string shards;
  for (int i = 0; i < 3; ++i) {
    const fs::path d = dir / ("shard" + std::to_string(i));
    ASSERT_EQ(sh(kInvdrive + " dataset " + suite + " --out " + d.string() + " --shard " +
                 std::to_string(i) + "/3"),
              0);
    shards += " " + d.string();
  }
  ASSERT_EQ(sh(kInvdrive + " merge" + shards + " --out " + (dir / "merged").string()), 0);
  EXPECT_EQ(withoutTimings(readJson(dir / "merged/index.json")),
            withoutTimings(readJson(dir / "whole/index.json")));
  size_t files = 0;
  for (const auto& f : fs::directory_iterator(dir / "whole/shards")) {
    const fs::path twin = dir / "merged/shards" / f.path().filename();
    ASSERT_TRUE(fs::exists(twin)) << twin;
    std::ifstream a(f.path(), std::ios::binary), b(twin, std::ios::binary);
    EXPECT_TRUE(std::equal(std::istreambuf_iterator<char>(a), std::istreambuf_iterator<char>(),
                           std::istreambuf_iterator<char>(b)))
        << f.path();
    ++files;
  }
  EXPECT_EQ(files, 3u);
}

TEST(SuiteRunner, BadInputExitsWithTwoBeforeSimulating) {
  const fs::path dir = freshDir("invd_suite_bad");
  std::ofstream(dir / "bad.yaml") << "name: bad\nmap: " << kSource
                                  << "/maps/arterial.net.xml\nduration: 5\n"
                                  << "ego: {route: [eb1, not_an_edge]}\n";
  const fs::path out = dir / "out";
  EXPECT_EQ(sh(kInvdrive + " run " + (dir / "bad.yaml").string() + " --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out / "results.json"));
  EXPECT_EQ(sh(kInvdrive + " run " + (dir / "bad.yaml").string()), 2);  // --out missing
  EXPECT_EQ(sh(kInvdrive + " run " + kSource + "/scenarios/suites/smoke.yaml --out " +
               out.string() + " --planner nope"),
            2);
  EXPECT_EQ(sh(kInvdrive + " run " + kSource + "/scenarios/suites/smoke.yaml --out " +
               out.string() + " --workers 0"),
            2);
  EXPECT_EQ(sh(kInvdrive + " frobnicate"), 2);
  EXPECT_EQ(sh("INVD_ISA=avx3000 " + kInvdrive + " run --help"), 2);  // not an instruction set
  std::ofstream(dir / "ghost.yaml")
      << "name: ghost\nmap: " << kSource << "/maps/arterial.net.xml\nduration: 5\n"
      << "ego: {route: [eb1]}\n"
      << "events: [{at: 1.0, type: cut_in, target: nobody}]\n";
  EXPECT_EQ(sh(kInvdrive + " run " + (dir / "ghost.yaml").string() + " --out " + out.string()), 2);
  EXPECT_EQ(sh(kInvdrive + " run --help"), 0);
}

}  // namespace
}  // namespace invd

namespace invd {
namespace {

TEST(DatasetCommand, BuildsInspectsResumesAndReportsADamagedShard) {
  const fs::path out = freshDir("invd_dataset_cli");
  const std::string suite = kSource + "/scenarios/suites/smoke.yaml";
  ASSERT_EQ(sh(kInvdrive + " dataset " + suite + " --workers 2 --width 48 --height 32 --out " +
               out.string()),
            0);
  const auto index = readJson(out / "index.json");
  EXPECT_EQ(index["rollouts"].size(), 3u);
  EXPECT_GT(index["samples"].get<int>(), 20);
  EXPECT_EQ(sh(kInvdrive + " dataset --inspect " + out.string()), 0);
  const fs::path shard = out / "shards/smoke-arterial-straight__s0.shard";
  ASSERT_TRUE(fs::exists(shard));
  const auto written = fs::last_write_time(shard);
  ASSERT_EQ(sh(kInvdrive + " dataset " + suite + " --resume --width 48 --height 32 --out " +
               out.string()),
            0);
  EXPECT_EQ(fs::last_write_time(shard), written);  // resumed, not re-recorded
  const fs::path png = out / "preview";
  EXPECT_EQ(
      sh(kInvdrive + " dataset --preview " + out.string() + " --count 2 --out " + png.string()), 0);
  EXPECT_FALSE(fs::is_empty(png));
  {
    std::fstream f(shard, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('#');
  }
  EXPECT_EQ(sh(kInvdrive + " dataset --inspect " + out.string()), 1);  // reported, not read
  EXPECT_EQ(sh(kInvdrive + " dataset " + suite + " --width 0 --out " + out.string()), 2);
}

TEST(DatasetCommand, NoImagesRecordsTheLabelsAndNoView) {
  const fs::path out = freshDir("invd_dataset_no_images");
  ASSERT_EQ(sh(kInvdrive + " dataset " + kSource +
               "/scenarios/smoke/smoke-arterial-lead-brake.yaml --no-images --out " + out.string()),
            0);
  EXPECT_EQ(readJson(out / "index.json")["images"], false);
  const auto shards = listShards(out.string());
  ASSERT_EQ(shards.size(), 1u);
  const Shard shard = readShard(shards[0]);
  ASSERT_GT(shard.samples.size(), 10u);
  size_t agents = 0, map = 0;
  for (const auto& s : shard.samples) {
    EXPECT_TRUE(s.jpeg.empty());
    agents += s.agents.size();
    map += s.map.size();
  }
  EXPECT_GT(agents, 0u);
  EXPECT_GT(map, 0u);
}

}  // namespace
}  // namespace invd
