#include "sim/metrics/suite_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace invd {
namespace {

ScenarioMetrics sample() {
  ScenarioMetrics m;
  m.collisions = 2;
  m.collisions_vehicle = 1;
  m.collisions_pedestrian = 1;
  m.at_fault_collisions = 1;
  m.route_completion = 0.75;
  m.driving_score = 0.25;
  m.cls = 0.5;
  m.distance_m = 1234.5;
  m.planner_ms_mean = 12.5;
  m.planner_ms_p95 = 20.0;
  return m;  // progress_ratio stays NaN
}

TEST(SuiteMetrics, NamesAreStableUniqueWithTimingLast) {
  const std::vector<std::string> names = metricNames();
  EXPECT_EQ(names.front(), "driving_score");
  EXPECT_EQ(names[names.size() - 2], "planner_ms_mean");
  EXPECT_EQ(names.back(), "planner_ms_p95");
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const char* n :
       {"collisions", "collisions_vehicle", "collisions_pedestrian", "at_fault_collisions",
        "off_road", "off_road_fraction", "red_light", "route_completion", "progress_ratio",
        "min_ttc", "comfort", "oscillation", "cls", "success", "distance_m"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  ASSERT_NE(findMetric("collisions"), nullptr);
  EXPECT_TRUE(findMetric("collisions")->lower_is_better);
  EXPECT_FALSE(findMetric("cls")->lower_is_better);
  EXPECT_EQ(findMetric("nope"), nullptr);
}

TEST(SuiteMetrics, ScenarioJsonKeepsTimingApartAndNullsNaN) {
  const ScenarioMetrics m = sample();
  const nlohmann::json j = toJson(m);
  EXPECT_FALSE(j.contains("planner_ms_mean"));
  EXPECT_TRUE(j["progress_ratio"].is_null());
  EXPECT_TRUE(j["collisions"].is_number_integer());
  EXPECT_EQ(j["collisions"], 2);
  EXPECT_DOUBLE_EQ(j["route_completion"].get<double>(), 0.75);
  EXPECT_EQ(j.size() + 2, metricNames().size());
  const nlohmann::json t = toTimingJson(m);
  EXPECT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t["planner_ms_p95"].get<double>(), 20.0);
  // Runs differing only in timing give byte-identical metrics JSON.
  ScenarioMetrics other = m;
  other.planner_ms_mean = 99;
  EXPECT_EQ(toJson(other).dump(), j.dump());
}

TEST(SuiteMetrics, JsonRoundTrip) {
  const ScenarioMetrics m = sample();
  const ScenarioMetrics back = scenarioMetricsFromJson(toJson(m), toTimingJson(m));
  EXPECT_EQ(toJson(back), toJson(m));
  EXPECT_EQ(toTimingJson(back), toTimingJson(m));
  EXPECT_TRUE(std::isnan(scenarioMetricsFromJson(toJson(m)).planner_ms_mean));
}

TEST(SuiteMetrics, CsvRows) {
  const std::string header = csvHeader();
  EXPECT_EQ(header.rfind("name,seed,status,driving_score,cls,", 0), 0u);
  const size_t columns = std::count(header.begin(), header.end(), ',');
  const ScenarioMetrics m = sample();
  const std::string row = csvRow("a,b", 3, "ok", &m);
  EXPECT_EQ(row.rfind("\"a,b\",3,ok,0.25,0.5,0,", 0), 0u) << row;
  EXPECT_NE(row.find(",1234.5,12.5,20"), std::string::npos) << row;
  const std::string error = csvRow("x", 0, "error", nullptr);
  EXPECT_EQ(static_cast<size_t>(std::count(error.begin(), error.end(), ',')), columns);
  EXPECT_EQ(error, "x,0,error" + std::string(columns - 2, ','));
}

TEST(SuiteMetrics, AggregateMeansRatesAndPerKm) {
  ScenarioMetrics a, b;
  a.collisions = 1;
  a.distance_m = 500;
  a.success = 1;
  a.driving_score = 1.0;
  b.collisions = 3;
  b.distance_m = 1500;
  b.driving_score = 0.5;
  b.progress_ratio = 0.8;  // a's is unknown (NaN): mean over known values
  const SuiteMetrics s = aggregate(std::vector<ScenarioMetrics>{a, b});
  EXPECT_EQ(s.scenarios_ok, 2);
  EXPECT_EQ(s.scenarios_error, 0);
  EXPECT_DOUBLE_EQ(s.distance_km, 2.0);
  EXPECT_DOUBLE_EQ(s.collisions_per_km, 2.0);  // 4 collisions / 2 km
  EXPECT_DOUBLE_EQ(s.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(s.mean.at("collisions"), 2.0);
  EXPECT_DOUBLE_EQ(s.mean.at("driving_score"), 0.75);
  EXPECT_DOUBLE_EQ(s.mean.at("progress_ratio"), 0.8);
  EXPECT_TRUE(std::isnan(s.mean.at("planner_ms_mean")));
  const nlohmann::json j = toJson(s);
  EXPECT_DOUBLE_EQ(j["collisions_per_km"].get<double>(), 2.0);
  EXPECT_EQ(j["scenarios_error"], 0);
  EXPECT_FALSE(j.contains("planner_ms_mean"));
  EXPECT_TRUE(toTimingJson(s)["planner_ms_mean"].is_null());
}

TEST(SuiteMetrics, FailedRunsCountInEveryScoreMean) {
  ScenarioMetrics ok;
  ok.driving_score = 0.9;
  ok.cls = 0.8;
  ok.success = 1;
  ok.route_completion = 1.0;
  ok.collisions = 0;
  ok.distance_m = 400;
  ScenarioMetrics partial = ok;  // a planner that threw half way: its record up to there
  partial.route_completion = 0.5;
  partial.collisions = 1;
  partial.distance_m = 100;
  const SuiteMetrics s = aggregate(
      std::vector<SuiteEntry>{{toJson(ok), toTimingJson(ok), false},
                              {failedRunMetrics(toJson(partial)), nullptr, true},
                              {failedRunMetrics(), nullptr, true}});  // a crash: nothing known
  EXPECT_EQ(s.scenarios_ok, 1);
  EXPECT_EQ(s.scenarios_error, 2);
  EXPECT_DOUBLE_EQ(s.mean.at("driving_score"), 0.3);  // (0.9 + 0 + 0) / 3
  EXPECT_DOUBLE_EQ(s.mean.at("cls"), 0.8 / 3);
  EXPECT_DOUBLE_EQ(s.success_rate, 1.0 / 3);
  EXPECT_DOUBLE_EQ(s.mean.at("route_completion"), 0.5);  // (1 + 0.5 + 0) / 3
  EXPECT_DOUBLE_EQ(s.mean.at("collisions"), 0.5);        // the crash's is unknown
  EXPECT_DOUBLE_EQ(s.collisions_per_km, 2.0);            // 1 / 0.5 km
  const nlohmann::json f = failedRunMetrics(toJson(partial));
  EXPECT_EQ(f["driving_score"], 0);
  EXPECT_EQ(f["success"], 0);
  EXPECT_DOUBLE_EQ(f["route_completion"].get<double>(), 0.5);
  EXPECT_TRUE(failedRunMetrics()["min_ttc"].is_null());
}

TEST(SuiteMetrics, EmptySuiteAndZeroDistance) {
  const SuiteMetrics none = aggregate(std::vector<ScenarioMetrics>{});
  EXPECT_TRUE(std::isnan(none.success_rate));
  EXPECT_TRUE(toJson(none)["driving_score"].is_null());
  ScenarioMetrics parked;
  parked.collisions = 1;
  EXPECT_TRUE(
      toJson(aggregate(std::vector<ScenarioMetrics>{parked}))["collisions_per_km"].is_null());
  EXPECT_TRUE(toJson(SuiteMetrics{})["cls"].is_null());
}

}  // namespace
}  // namespace invd
