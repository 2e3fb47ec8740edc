// invdrive ablate end to end on a tiny recipe (synthetic shards, the tiny model, one 3 s
// scenario): the table, and that a resumed half-finished table redoes only what is unfinished.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planner/invdriver/model/config.h"
#include "planner/invdriver/model/model.h"
#include "sim/loop/config.h"
#include "tests/planner/invdriver_synthetic.h"
#include "tools/ablate_config.h"

namespace invd {
namespace {
namespace fs = std::filesystem;

const std::string kSource = INVD_SOURCE_DIR;
const std::string kInvdrive = std::string(INVD_BINARY_DIR) + "/tools/invdrive";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

int invdrive(const std::string& args, const fs::path& log) {
  const int rc = std::system((kInvdrive + " " + args + " >" + log.string() + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The tiny model's keys that differ from the cpu profile: the recipe's overrides.
std::string tinyOverrides() {
  const nlohmann::json tiny = toJson(synthetic::tinyConfig()), cpu = toJson(cpuProfile());
  nlohmann::json o = nlohmann::json::object();
  for (const auto& [k, v] : tiny.items())
    if (cpu.at(k) != v) o[k] = v;
  return o.dump();  // JSON flow style is YAML
}

struct Tiny {
  fs::path dir, file, out;
};

Tiny makeTiny(const std::string& name, int steps = 2) {
  Tiny t;
  t.dir = synthetic::tempDir(name);
  synthetic::writeSyntheticShard((t.dir / "train").string(), "a", 0, 6);
  synthetic::writeSyntheticShard((t.dir / "eval").string(), "b", 10, 4);
  write(t.dir / "scenario.yaml",
        "name: tiny-straight\nmap: " + kSource +
            "/maps/arterial.net.xml\nduration: 3\nseed: 1\nego:\n  route: [eb1]\n"
            "  depart_pos: 130\n  depart_lane: 0\n  depart_speed: 10\n");
  write(t.dir / "suite.yaml", "name: tiny\nscenarios: [scenario.yaml]\nseeds: [0]\n");
  write(t.dir / "no-intra.yaml",
        "profile: cpu\nperception_intra: false\nprediction_intra: false\nplanning_intra: false\n");
  write(t.dir / "masked.yaml", "profile: cpu\n");
  t.file = t.dir / "ablation.yaml";
  write(t.file,
        "name: tiny\nrows:\n  - {name: vad, config: no-intra.yaml}\n"
        "  - {name: full, label: masked, config: masked.yaml}\nseeds: [0]\n"
        "recipe: {data: train, steps: " +
            std::to_string(steps) +
            ", batch: 1, warmup: 0, stage1_steps: 0, eval_every: 0, threads: 1, "
            "overrides: " +
            tinyOverrides() +
            "}\nopen_loop: {data: eval, max_samples: 2, threads: 1}\n"
            "closed_loop: {suite: suite.yaml, workers: 1, threads: 1, width: 64, "
            "height: 36, min_seeds: 1}\nbootstrap: {resamples: 200}\n");
  t.out = t.dir / "out";
  return t;
}

fs::file_time_type mtime(const fs::path& p) { return fs::last_write_time(p); }

TEST(Ablate, DefaultTable2FileHasTheSixRows) {
  const AblationConfig c = loadAblation(kSource + "/planner/configs/table2/table2.yaml");
  ASSERT_EQ(c.rows.size(), 6u);
  EXPECT_EQ(fs::path(c.rows.front().config).filename(), "1-vad.yaml");
  EXPECT_EQ(c.full, "invdriver");
  EXPECT_EQ(fs::path(c.rows.back().config).filename(), "6-invdriver.yaml");
  EXPECT_GE(c.seeds.size(), 2u);
  EXPECT_GE(c.closed_loop.min_seeds, 3);
  EXPECT_EQ(fs::path(c.closed_loop.suite).filename(), "closed-eval.yaml");
}

const char* const kSwitches[] = {"attention_mode", "perception_intra", "prediction_intra",
                                 "planning_intra"};

// A row's model as ablate trains it: its file with the recipe's overrides on top.
nlohmann::json rowModelJson(const AblationRow& row, const nlohmann::json& overrides) {
  nlohmann::json j = loadYamlAsJson(row.config);
  for (const auto& [k, v] : overrides.items()) j[k] = v;
  InvDriverConfig c = fromJson(j);
  validate(c);
  return toJson(c);
}

// The table on the shared camera trunk: six rows at three seeds from the trunk's and the
// ground-truth model's parts, on one BEV cache; each row is the camera InVDriver
// (camera-temporal.yaml) but for its intra-instance switches, and the full row is that model.
TEST(Ablate, TheCameraTableIsTheCameraModelButForTheSwitches) {
  const AblationConfig c = loadAblation(kSource + "/planner/configs/table2/table2-camera.yaml");
  ASSERT_EQ(c.rows.size(), 6u);
  EXPECT_GE(c.seeds.size(), 3u);
  EXPECT_EQ(c.full, "invdriver");
  ASSERT_EQ(c.recipe.init_parts.size(), 2u);
  EXPECT_EQ(fs::path(c.recipe.init_parts[0]).filename(), "trunk.pt");
  EXPECT_EQ(fs::path(c.recipe.init_parts[1]).filename(), "invdriver-gt.pt");
  EXPECT_FALSE(c.recipe.bev_cache.empty());
  // Cached through the default camera model, whose trunk is trunk.pt's (its features, bit for bit).
  EXPECT_EQ(fs::path(c.recipe.cache_weights).filename(), "invdriver.pt");
  EXPECT_EQ(c.recipe.oversample_stopping, 4);
  EXPECT_EQ(fs::path(c.closed_loop.suite).filename(), "closed-eval.yaml");
  const nlohmann::json camera =
      toJson(fromJson(loadYamlAsJson(kSource + "/planner/configs/camera-temporal.yaml")));
  std::vector<nlohmann::json> seen;
  for (const AblationRow& row : c.rows) {
    SCOPED_TRACE(row.name);
    nlohmann::json j = rowModelJson(row, c.recipe.overrides), m = camera, sw;
    if (row.name == c.full) {
      EXPECT_EQ(j, camera);
    }
    for (const char* k : kSwitches) {
      sw[k] = j.at(k);
      j.erase(k);
      m.erase(k);
    }
    EXPECT_EQ(j, m);
    for (const auto& other : seen) EXPECT_NE(sw, other) << "two rows with the same switches";
    seen.push_back(sw);
  }
}

// --dry-run lists every row at every seed in the order the steps run: seed by seed, the full row
// first at each.
TEST(Ablate, DryRunListsEveryRowAtEverySeedInTheOrderItRuns) {
  const fs::path dir = synthetic::tempDir("ablate_dry");
  const std::string file = kSource + "/planner/configs/table2/table2-camera.yaml";
  ASSERT_EQ(invdrive("ablate " + file + " --out " + (dir / "out").string() + " --dry-run",
                     dir / "dry.log"),
            0)
      << read(dir / "dry.log");
  const AblationConfig c = loadAblation(file);
  std::vector<std::string> expected, listed;
  for (int seed : c.seeds) {
    expected.push_back("invdriver seed " + std::to_string(seed));
    for (const AblationRow& row : c.rows)
      if (row.name != c.full) expected.push_back(row.name + " seed " + std::to_string(seed));
  }
  std::istringstream log(read(dir / "dry.log"));
  for (std::string line; std::getline(log, line);)
    if (line.find(": train ") != std::string::npos)
      listed.push_back(line.substr(0, line.find(':')));
  EXPECT_EQ(listed, expected);
  EXPECT_EQ(listed.size(), 18u);
  EXPECT_NE(read(dir / "dry.log").find("BEV cache "), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out/rows")) << "a dry run wrote rows";
  fs::remove_all(dir);
}

TEST(Ablate, BadFileNamesTheKey) {
  const Tiny t = makeTiny("ablate_bad");
  write(t.dir / "bad.yaml", read(t.file) + "surprise: 1\n");
  try {
    loadAblation((t.dir / "bad.yaml").string());
    FAIL() << "an unknown key was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("surprise: unknown key"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos) << e.what();
  }
  EXPECT_EQ(invdrive("ablate " + (t.dir / "bad.yaml").string() + " --out " + t.out.string(),
                     t.dir / "bad.log"),
            2);
  fs::remove_all(t.dir);
}

// Rows on the shared trunk: every row starts from the trunk's tensors and reads its BEV cache.
TEST(Ablate, ARecipeOnTheTrunkNamesItsPartsAndItsCache) {
  const Tiny t = makeTiny("ablate_trunk");
  write(t.dir / "trunk.pt", "x");
  write(t.dir / "gt.pt", "x");
  const std::string recipe = "recipe: {data: train, ";
  const std::string text = read(t.file);
  ASSERT_NE(text.find(recipe), std::string::npos);
  auto with = [&](const std::string& keys) {
    std::string changed = text;
    changed.replace(changed.find(recipe), recipe.size(), recipe + keys + ", ");
    write(t.dir / "trunk.yaml", changed);
    return (t.dir / "trunk.yaml").string();
  };
  const AblationConfig c = loadAblation(with("init_parts: [trunk.pt, gt.pt], bev_cache: c.bev"));
  ASSERT_EQ(c.recipe.init_parts.size(), 2u);
  EXPECT_EQ(c.recipe.init_parts[1], (t.dir / "gt.pt").lexically_normal().string());
  EXPECT_EQ(c.recipe.bev_cache, (t.dir / "c.bev").lexically_normal().string());  // not yet there
  EXPECT_EQ(toJson(c)["recipe"]["init_parts"].size(), 2u);
  auto refusal = [&](const std::string& keys) {
    try {
      loadAblation(with(keys));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal("init_parts: [missing.pt]").find("recipe.init_parts: no such file"),
            std::string::npos);
  EXPECT_NE(refusal("init: trunk.pt, init_parts: [gt.pt]").find("not both"), std::string::npos);
  fs::remove_all(t.dir);
}

TEST(Ablate, AMissingSplitIsRefusedBeforeAnythingRuns) {
  const Tiny t = makeTiny("ablate_nodata");
  fs::remove_all(t.dir / "train");
  // The file loads (splits may be built after it is written); running it is refused.
  EXPECT_NO_THROW(loadAblation(t.file.string()));
  EXPECT_EQ(invdrive("ablate " + t.file.string() + " --out " + t.out.string(), t.dir / "n.log"), 2);
  EXPECT_NE(read(t.dir / "n.log").find("recipe.data: no such folder"), std::string::npos)
      << read(t.dir / "n.log");
  EXPECT_FALSE(fs::exists(t.out / "rows"));
  EXPECT_EQ(invdrive("ablate " + t.file.string() + " --out " + t.out.string() + " --dry-run",
                     t.dir / "d.log"),
            0);
  fs::remove_all(t.dir);
}

TEST(Ablate, ResumesAHalfFinishedTableWithoutRedoingFinishedSteps) {
  const Tiny t = makeTiny("ablate_resume");
  ASSERT_EQ(invdrive("ablate " + t.file.string() + " --out " + t.out.string(), t.dir / "1.log"), 0)
      << read(t.dir / "1.log");
  for (const char* f : {"table2.md", "table2.json", "table2.png", "report.html"})
    EXPECT_TRUE(fs::exists(t.out / f)) << f;
  nlohmann::json table = nlohmann::json::parse(read(t.out / "table2.json"));
  ASSERT_EQ(table["rows"].size(), 2u);
  const auto& vad = table["rows"][0];
  EXPECT_EQ(vad["seeds_done"]["closed_loop"], 1);
  EXPECT_TRUE(vad["open_loop"]["l2_avg"].is_number());
  EXPECT_TRUE(vad["closed_loop"]["driving_score"].is_number());
  EXPECT_EQ(vad["diff"]["driving_score"]["pairs"], 1);
  EXPECT_GT(vad["time_s"]["train"].get<double>(), 0.0);
  EXPECT_TRUE(table["rows"][1]["full"].get<bool>());
  // Every row's planning call timed round-robin in one run, once.
  EXPECT_TRUE(fs::exists(t.out / "speed.json"));
  EXPECT_GT(vad["call_ms"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(table["rows"][1]["call_vs_full"].get<double>(), 1.0);
  EXPECT_NE(read(t.out / "table2.md").find("| masked |"), std::string::npos);
  // Open loop against the full row over the evaluation samples, paired, with intervals.
  ASSERT_TRUE(fs::exists(t.out / "rows/vad/seed-0/open_loop/open_loop_samples.json"));
  const auto& ol_ci = vad["open_loop_ci"];
  ASSERT_TRUE(ol_ci.contains("l2_avg")) << ol_ci.dump();
  EXPECT_EQ(ol_ci["l2_avg"]["samples"], 2);
  EXPECT_LE(ol_ci["l2_avg"]["ci_low"].get<double>(), ol_ci["l2_avg"]["diff"].get<double>());
  EXPECT_GE(ol_ci["l2_avg"]["ci_high"].get<double>(), ol_ci["l2_avg"]["diff"].get<double>());
  EXPECT_NEAR(ol_ci["l2_avg"]["row"].get<double>(), vad["open_loop"]["l2_avg"].get<double>(), 1e-9);
  EXPECT_TRUE(table["rows"][1]["open_loop_ci"].empty());  // the full row itself
  EXPECT_NE(read(t.out / "table2.md").find("Δ plan_jerk"), std::string::npos);
  // The full row trains first, so that every finished row has something to be compared with.
  const std::string first_log = read(t.out / "ablate.log");
  ASSERT_NE(first_log.find("vad seed 0 train: running"), std::string::npos) << first_log;
  EXPECT_LT(first_log.find("full seed 0 train: running"),
            first_log.find("vad seed 0 train: running"))
      << first_log;

  // Half finished: the vad row lost its closed-loop result; the full row is complete.
  const fs::path vad_dir = t.out / "rows/vad/seed-0", full_dir = t.out / "rows/full/seed-0";
  fs::remove(vad_dir / "closed_loop.done.json");
  fs::remove_all(vad_dir / "closed_loop");
  const std::vector<fs::path> kept = {full_dir / "invdriver.pt",
                                      full_dir / "train.done.json",
                                      full_dir / "open_loop/open_loop.json",
                                      full_dir / "closed_loop/results.json",
                                      vad_dir / "invdriver.pt",
                                      vad_dir / "open_loop/open_loop.json",
                                      t.out / "speed.json"};
  std::vector<fs::file_time_type> before;
  for (const auto& p : kept) before.push_back(mtime(p));
  // As if an earlier leg of the vad row's closed loop had been stopped after 1000 s.
  write(vad_dir / "closed_loop.stopped.json", R"({"seconds": 1000, "legs": 1})");
  const std::string log_before = read(t.out / "ablate.log");
  ASSERT_EQ(invdrive("ablate " + t.file.string() + " --out " + t.out.string(), t.dir / "2.log"), 0)
      << read(t.dir / "2.log");
  for (size_t i = 0; i < kept.size(); ++i)
    EXPECT_EQ(mtime(kept[i]), before[i]) << kept[i] << " was rewritten";
  const std::string second = read(t.out / "ablate.log").substr(log_before.size());
  for (const char* line :
       {"full seed 0 train: done before, skipped", "full seed 0 open-loop: done before, skipped",
        "full seed 0 closed-loop: done before, skipped", "vad seed 0 train: done before, skipped",
        "vad seed 0 open-loop: done before, skipped", "vad seed 0 closed-loop: running"})
    EXPECT_NE(second.find(line), std::string::npos) << line << " not in:\n" << second;
  EXPECT_EQ(second.find("full seed 0 train: running"), std::string::npos);
  EXPECT_TRUE(fs::exists(vad_dir / "closed_loop.done.json"));
  table = nlohmann::json::parse(read(t.out / "table2.json"));
  EXPECT_EQ(table["rows"][0]["seeds_done"]["closed_loop"], 1);
  // The step's time is the sum over its legs; the stopped legs' file is gone once it finished.
  EXPECT_GT(table["rows"][0]["time_s"]["closed_loop"].get<double>(), 1000.0);
  EXPECT_EQ(nlohmann::json::parse(read(vad_dir / "closed_loop.done.json"))["legs"], 2);
  EXPECT_FALSE(fs::exists(vad_dir / "closed_loop.stopped.json"));
  EXPECT_TRUE(table["rows"][0]["open_loop_ci"].contains("l2_avg"));

  // A damaged per-sample file costs the open-loop intervals, not the table.
  write(vad_dir / "open_loop/open_loop_samples.json", "{\"keys\": [");
  ASSERT_EQ(invdrive("ablate " + t.file.string() + " --out " + t.out.string(), t.dir / "4.log"), 0)
      << read(t.dir / "4.log");
  table = nlohmann::json::parse(read(t.out / "table2.json"));
  EXPECT_TRUE(table["rows"][0]["open_loop_ci"].empty());
  EXPECT_TRUE(table["rows"][0]["open_loop"]["l2_avg"].is_number());
  EXPECT_NE(read(t.dir / "4.log").find("without intervals"), std::string::npos);

  // A changed recipe in the same folder is refused, not mixed into the table.
  const Tiny other = makeTiny("ablate_resume_other", 3);
  EXPECT_EQ(invdrive("ablate " + other.file.string() + " --out " + t.out.string(), t.dir / "3.log"),
            2);
  EXPECT_NE(read(t.dir / "3.log").find("another config or recipe"), std::string::npos);
  fs::remove_all(t.dir);
  fs::remove_all(other.dir);
}

// A training stopped by SIGINT: ablate keeps the leg's wall seconds beside the checkpoint, and
// the next leg, stopped again, adds its own to them; no done marker is written meanwhile.
TEST(Ablate, AStoppedStepKeepsTheTimeOfEachLeg) {
  const Tiny t = makeTiny("ablate_stopped", 1000000);
  const fs::path dir = t.out / "rows/full/seed-0";
  const std::string run = "timeout -s INT -k 120 8 " + kInvdrive + " ablate " + t.file.string() +
                          " --out " + t.out.string();
  double before = 0;
  for (int leg = 1; leg <= 2; ++leg) {
    const fs::path log = t.dir / ("leg" + std::to_string(leg) + ".log");
    std::system((run + " >" + log.string() + " 2>&1").c_str());
    ASSERT_TRUE(fs::exists(dir / "train.stopped.json")) << read(log) << read(t.out / "ablate.log");
    const auto legs = nlohmann::json::parse(read(dir / "train.stopped.json"));
    EXPECT_EQ(legs["legs"], leg);
    EXPECT_GT(legs["seconds"].get<double>(), before);
    before = legs["seconds"].get<double>();
    EXPECT_FALSE(fs::exists(dir / "train.done.json"));
    EXPECT_TRUE(fs::exists(dir / "invdriver.pt.train.pt")) << "no resume state at leg " << leg;
  }
  EXPECT_NE(read(t.out / "ablate.log").find("full seed 0 train: stopped by signal 2"),
            std::string::npos);
  fs::remove_all(t.dir);
}

// A recipe on the trunk whose BEV cache is missing: ablate writes it once from the trunk's
// checkpoint before any row trains, the rows train on it, and a second run leaves it as it was.
TEST(Ablate, AMissingBevCacheIsWrittenFromTheTrunkBeforeAnyRowTrains) {
  const Tiny t = makeTiny("ablate_cache");
  InvDriverConfig trunk = synthetic::tinyConfig();
  trunk.bev_heads = true;
  trunk.trunk_only = true;
  torch::manual_seed(0);
  InvDriverModel model(trunk);
  saveCheckpoint((t.dir / "trunk.pt").string(), model);
  std::string text = read(t.file);
  const std::string recipe = "recipe: {data: train, ";
  ASSERT_NE(text.find(recipe), std::string::npos);
  text.replace(text.find(recipe), recipe.size(),
               recipe + "init_parts: [trunk.pt], bev_cache: features.bevcache, ");
  write(t.file, text);
  ASSERT_EQ(invdrive("ablate " + t.file.string() + " --out " + t.out.string(), t.dir / "1.log"), 0)
      << read(t.dir / "1.log");
  const fs::path cache = t.dir / "features.bevcache";
  ASSERT_TRUE(fs::exists(cache));
  EXPECT_TRUE(fs::exists(t.out / "cache.done.json"));
  const std::string log = read(t.out / "ablate.log");
  ASSERT_NE(log.find("recipe seed 0 cache: running"), std::string::npos) << log;
  EXPECT_LT(log.find("recipe seed 0 cache: running"), log.find("full seed 0 train: running"));
  EXPECT_NE(read(t.out / "rows/full/seed-0/train.log").find("BEV features come from"),
            std::string::npos);
  const auto written = mtime(cache);
  fs::remove_all(t.out / "rows/full/seed-0");  // the row again, the cache kept
  ASSERT_EQ(invdrive("ablate " + t.file.string() + " --out " + t.out.string(), t.dir / "2.log"), 0)
      << read(t.dir / "2.log");
  EXPECT_EQ(mtime(cache), written);
  const std::string second = read(t.out / "ablate.log").substr(log.size());
  EXPECT_EQ(second.find("cache: running"), std::string::npos) << second;
  EXPECT_NE(second.find("full seed 0 train: running"), std::string::npos) << second;
  fs::remove_all(t.dir);
}

}  // namespace
}  // namespace invd
