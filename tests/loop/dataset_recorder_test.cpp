// Expert rollouts to samples, with the real SUMO and OSMesa renderer, on a smoke scenario.
#include "sim/loop/dataset_recorder.h"

#include <gtest/gtest.h>

#include "sim/world/frames.h"

namespace invd {
namespace {

TEST(DatasetRecorder, SamplesCarryConsistentLabelsAndImages) {
  ScenarioSpec spec = loadScenario(std::string(INVD_SOURCE_DIR) +
                                   "/scenarios/smoke/smoke-arterial-lead-brake.yaml");
  const RoadNetwork net = RoadNetwork::load(spec.map_path);
  resolveAndCheck(spec, net);
  const ExtractedMap map = extractMap(net);
  RenderConfig rc;
  rc.width = 64;
  rc.height = 36;
  SceneRenderer renderer(rc);
  const LoopConfig loop;
  const Shard shard = recordExpertRollout({spec, net, map, 0, loop, false}, renderer, rc.rig());
  ASSERT_GE(shard.samples.size(), 10u);  // 2 Hz until the ego reaches the route's end
  ASSERT_EQ(shard.rig.size(), 6u);
  for (size_t i = 0; i < shard.samples.size(); ++i) {
    const DatasetSample& s = shard.samples[i];
    ASSERT_EQ(s.jpeg.size(), 6u);
    ASSERT_EQ(s.ego_future.size(), size_t(kFutureSteps));
    EXPECT_NEAR(s.time, 0.1 + 0.5 * double(i), 1e-6);
    for (const auto& m : s.map) {
      ASSERT_EQ(m.points.size(), size_t(kMapPoints));
      for (const auto& p : m.points) {
        EXPECT_LE(std::abs(p.x()), kRangeX + 1e-6);
        EXPECT_LE(std::abs(p.y()), kRangeY + 1e-6);
      }
    }
    // The ego drives forward: the future moves ahead, sideways at most a lane change (the
    // expert overtakes the braking lead).
    if (s.ego_future_valid.back() && s.speed > 2) {
      EXPECT_GT(s.ego_future.back().x(), 3.0);
      EXPECT_LT(std::abs(s.ego_future.back().y()), 4.5);
    }
  }
  // The lead car (30 m ahead at the start) is labelled ahead in the ego lane once in range,
  // and its first future point lies ahead of where it is.
  bool lead = false;
  for (const auto& smp : shard.samples)
    for (const auto& a : smp.agents)
      if (a.id == "lead" && !lead && smp.time < 3.0) {
        lead = true;
        EXPECT_GT(a.box.x, 15);
        EXPECT_LT(std::abs(a.box.y), 1.0);
        EXPECT_EQ(a.future_valid[0], 1);
        EXPECT_GT(a.future[0].x(), a.box.x);
      }
  EXPECT_TRUE(lead);
  // The last samples lack a full future.
  EXPECT_EQ(shard.samples.back().ego_future_valid.back(), 0);
  const auto images = decodeImages(shard, shard.samples[0]);
  EXPECT_EQ(images[1].width, 64);
  EXPECT_EQ(images[1].height, 36);
}

TEST(DatasetRecorder, VariationIsSeededAndBounded) {
  ScenarioSpec spec;
  spec.name = "x";
  spec.traffic.vehicles_per_hour = 1000;
  const ScenarioSpec a = varyScenario(spec, 1), b = varyScenario(spec, 1), c = varyScenario(spec, 2);
  EXPECT_EQ(a.traffic.vehicles_per_hour, b.traffic.vehicles_per_hour);
  EXPECT_EQ(a.render.sun_elevation, b.render.sun_elevation);
  EXPECT_NE(a.traffic.vehicles_per_hour, c.traffic.vehicles_per_hour);
  EXPECT_GE(a.traffic.vehicles_per_hour, 700);
  EXPECT_LE(a.traffic.vehicles_per_hour, 1300);
  EXPECT_GE(a.render.sun_elevation, 5);
}

}  // namespace
}  // namespace invd
