// The lead-vehicle detection figures on hand-made samples: a lead seen where it is, a lead seen
// 12 m too far (the camera model's closed-loop failure), a lead missed, and a low score ignored.
#include <gtest/gtest.h>

#include "planner/invdriver/eval/lead_detection.h"

namespace invd {
namespace {

DatasetSample leadAt(double x, double speed = 0) {
  DatasetSample s;
  SampleAgent a;
  a.id = "lead";
  a.box = {x, 0.2, 0.0, 4.5, 1.8};
  a.velocity = {speed, 0};
  s.agents.push_back(a);
  return s;
}

OpenLoopPrediction predictedAt(double x, double score, double speed = 0) {
  OpenLoopPrediction p;
  p.perception = true;
  Agent a;
  a.box = {x, 0.0, 0.0, 4.5, 1.8};
  a.velocity = {speed, 0};
  p.agents.push_back(a);
  p.agent_scores.push_back(score);
  return p;
}

TEST(LeadDetection, CountsPerRangeWhetherTheLeadIsSeenAndWhere) {
  LeadDetection probe(/*score_threshold=*/0.1, /*match_distance=*/2.0);
  EXPECT_TRUE(probe.result().is_null());
  // 0-10 m: seen 0.5 m too far, a stopped lead predicted at 9 m/s
  probe.add(leadAt(8.0, 0.0), predictedAt(8.5, 0.6, 9.0));
  probe.add(leadAt(9.0), predictedAt(21.0, 0.6));     // 0-10 m: seen 12 m too far, not matched
  probe.add(leadAt(15.0), OpenLoopPrediction{});      // 10-20 m: nothing predicted
  probe.add(leadAt(25.0), predictedAt(25.0, 0.05));   // 20-30 m: below the score threshold
  probe.add(DatasetSample{}, predictedAt(5.0, 0.9));  // no lead: not counted
  const auto r = probe.result();
  ASSERT_EQ(r["bins"].size(), 3u);
  const auto& near = r["bins"][0];
  EXPECT_EQ(near["samples"], 2);
  EXPECT_DOUBLE_EQ(near["found"].get<double>(), 0.5);
  EXPECT_EQ(near["in_lane"], 2);
  EXPECT_DOUBLE_EQ(near["x_error_m_median"].get<double>(), (0.5 + 12.0) / 2);
  EXPECT_DOUBLE_EQ(near["speed_error_m_s_median"].get<double>(), 9.0);
  EXPECT_DOUBLE_EQ(near["speed_abs_error_m_s_median"].get<double>(), 9.0);
  EXPECT_EQ(r["bins"][1]["samples"], 1);
  EXPECT_DOUBLE_EQ(r["bins"][1]["found"].get<double>(), 0.0);
  EXPECT_TRUE(r["bins"][1]["x_error_m_median"].is_null());
  EXPECT_TRUE(r["bins"][1]["speed_error_m_s_median"].is_null());
  EXPECT_DOUBLE_EQ(r["bins"][2]["found"].get<double>(), 0.0);
  EXPECT_EQ(r["bins"][2]["in_lane"], 0);
}

}  // namespace
}  // namespace invd
