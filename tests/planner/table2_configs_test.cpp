// planner/configs/table2/: the six rows of the paper's Table 2 differ only in their switches.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/invdriver/model/config.h"
#include "sim/loop/config.h"

namespace invd {
namespace {

const std::string kDir = std::string(INVD_SOURCE_DIR) + "/planner/configs/table2/";

InvDriverConfig load(const std::string& file) {
  InvDriverConfig c = fromJson(loadYamlAsJson(kDir + file));  // the loader train uses
  validate(c);
  return c;
}

struct Row {
  std::string file;
  AttentionMode mode;
  bool perception, prediction, planning;
};

const std::vector<Row> kRows = {
    {"1-vad.yaml", AttentionMode::grouped, false, false, false},
    {"2-perception-prediction.yaml", AttentionMode::grouped, true, true, false},
    {"3-prediction-planning.yaml", AttentionMode::grouped, false, true, true},
    {"4-perception-planning.yaml", AttentionMode::grouped, true, false, true},
    {"5-all-unmasked.yaml", AttentionMode::full, true, true, true},
    {"6-invdriver.yaml", AttentionMode::grouped, true, true, true},
};

TEST(Table2Configs, EachRowHasItsSwitches) {
  for (const Row& r : kRows) {
    SCOPED_TRACE(r.file);
    const InvDriverConfig c = load(r.file);
    EXPECT_EQ(c.attention_mode, r.mode);
    EXPECT_EQ(c.perception_intra, r.perception);
    EXPECT_EQ(c.prediction_intra, r.prediction);
    EXPECT_EQ(c.planning_intra, r.planning);
  }
}

TEST(Table2Configs, RowsDifferOnlyInTheirSwitches) {
  const nlohmann::json full = toJson(load("6-invdriver.yaml"));
  // The full row is the shipped model's config (planner/configs/cpu.yaml), every key.
  EXPECT_EQ(
      full,
      toJson(fromJson(loadYamlAsJson(std::string(INVD_SOURCE_DIR) + "/planner/configs/cpu.yaml"))));
  const char* switches[] = {"attention_mode", "perception_intra", "prediction_intra",
                            "planning_intra"};
  std::vector<nlohmann::json> seen;
  for (const Row& r : kRows) {
    SCOPED_TRACE(r.file);
    nlohmann::json j = toJson(load(r.file));
    ASSERT_EQ(j.size(), full.size());
    for (const auto& [k, v] : full.items()) {
      if (std::find(std::begin(switches), std::end(switches), k) == std::end(switches)) {
        EXPECT_EQ(j.at(k), v) << "key " << k;
      }
    }
    nlohmann::json sw;
    for (const char* k : switches) sw[k] = j.at(k);
    for (const auto& other : seen) EXPECT_NE(sw, other) << "two rows with the same switches";
    seen.push_back(sw);
  }
  // The rows are architecturally apart exactly where a switch adds or removes layers.
  EXPECT_FALSE(architectureMismatches(load("1-vad.yaml"), load("6-invdriver.yaml")).empty());
}

// planner/configs/ablations-gt/: the masked row is planner/configs/cpu-gt.yaml, and the other
// rows change only the intra-instance switches.
TEST(Table2Configs, GroundTruthRowsDifferOnlyInTheirSwitches) {
  const std::string dir = std::string(INVD_SOURCE_DIR) + "/planner/configs/";
  auto gt = [&](const std::string& file) { return toJson(fromJson(loadYamlAsJson(dir + file))); };
  const nlohmann::json masked = gt("ablations-gt/4-invdriver.yaml");
  EXPECT_EQ(masked, gt("cpu-gt.yaml"));
  EXPECT_EQ(masked.at("perception"), "ground_truth");
  std::vector<nlohmann::json> seen;
  for (const char* f : {"1-vad.yaml", "2-prediction.yaml", "3-planning.yaml", "4-invdriver.yaml",
                        "5-unmasked.yaml"}) {
    SCOPED_TRACE(f);
    nlohmann::json j = gt(std::string("ablations-gt/") + f), sw;
    for (const char* k :
         {"attention_mode", "perception_intra", "prediction_intra", "planning_intra"}) {
      sw[k] = j.at(k);
      j.erase(k);
    }
    nlohmann::json m = masked;
    for (const char* k :
         {"attention_mode", "perception_intra", "prediction_intra", "planning_intra"})
      m.erase(k);
    EXPECT_EQ(j, m);
    for (const auto& other : seen) EXPECT_NE(sw, other) << "two rows with the same switches";
    seen.push_back(sw);
  }
}

}  // namespace
}  // namespace invd
