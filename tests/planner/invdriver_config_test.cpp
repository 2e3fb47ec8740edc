// InvDriverConfig: profile defaults, JSON round trip, unknown keys, architecture comparison.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "planner/invdriver/model/config.h"

namespace invd {
namespace {

TEST(InvDriverConfig, CpuProfileDefaults) {
  const InvDriverConfig c = cpuProfile();
  EXPECT_EQ(c.map_instances * c.map_points, 2000);
  EXPECT_LE(c.agent_queries, 50);
  EXPECT_EQ(c.motion_modes, 5);
  EXPECT_EQ(c.motion_points, 6);
  EXPECT_EQ(c.plan_modes, 3);
  EXPECT_EQ(c.bev_size_x, 50);
  EXPECT_EQ(c.bev_size_y, 25);
  EXPECT_EQ(c.attention_mode, AttentionMode::grouped);
  EXPECT_DOUBLE_EQ(c.loss.map_dir, 0.005);
  EXPECT_DOUBLE_EQ(c.loss.plan_direction, 0.5);
  EXPECT_NO_THROW(validate(c));
  EXPECT_NO_THROW(validate(paperProfile()));
  EXPECT_EQ(paperProfile().embed_dim, 256);
}

TEST(InvDriverConfig, JsonRoundTrip) {
  InvDriverConfig c = paperProfile();
  c.attention_mode = AttentionMode::dense_masked;
  c.prediction_intra = false;
  c.loss.plan_l1 = 3.5;
  c.pillar_heights = {0, 1, 2};
  const InvDriverConfig d = fromJsonString(toJsonString(c));
  EXPECT_EQ(toJsonString(c), toJsonString(d));
  EXPECT_TRUE(architectureMismatches(c, d).empty());
}

TEST(InvDriverConfig, PartialJsonStartsFromTheProfileAndRejectsUnknownKeys) {
  auto c = fromJsonString(R"({"profile": "paper", "map_layers": 1, "loss": {"plan_l1": 2}})");
  EXPECT_EQ(c.embed_dim, 256);
  EXPECT_EQ(c.map_layers, 1);
  EXPECT_DOUBLE_EQ(c.loss.plan_l1, 2.0);
  EXPECT_THROW(fromJsonString(R"({"embed_dimm": 3})"), std::invalid_argument);
  EXPECT_THROW(fromJsonString(R"({"loss": {"foo": 1}})"), std::invalid_argument);
  EXPECT_THROW(fromJsonString(R"({"embed_dim": "x"})"), std::invalid_argument);
  EXPECT_THROW(fromJsonString(R"({"embed_dim": 65, "num_heads": 4})"), std::invalid_argument);
  EXPECT_THROW(fromJsonString(R"({"attention_mode": "sparse"})"), std::invalid_argument);
}

TEST(InvDriverConfig, PerceptionAndItsNoiseAreCheckedAndRoundTrip) {
  auto c =
      fromJsonString(R"({"perception": "ground_truth", "noise": {"position": 0.5, "seed": 3}})");
  EXPECT_TRUE(groundTruthPerception(c));
  EXPECT_DOUBLE_EQ(c.noise.position, 0.5);
  EXPECT_EQ(c.noise.seed, 3);
  EXPECT_EQ(toJsonString(fromJsonString(toJsonString(c))), toJsonString(c));
  EXPECT_FALSE(groundTruthPerception(InvDriverConfig{}));  // camera by default
  EXPECT_THROW(fromJsonString(R"({"perception": "lidar"})"), std::invalid_argument);
  EXPECT_THROW(fromJsonString(R"({"noise": {"jitter": 1}})"), std::invalid_argument);
  EXPECT_THROW(fromJsonString(R"({"noise": {"miss": 1.5}})"), std::invalid_argument);
  EXPECT_THROW(fromJsonString(R"({"noise": {"position": -1}})"), std::invalid_argument);
  // A camera checkpoint does not load into a ground-truth model: the perception is architecture.
  InvDriverConfig camera;
  EXPECT_EQ(architectureMismatches(camera, c).size(), 1u);
  // A checkpoint written before the switch existed (no "perception" key) is a camera model.
  auto old = toJson(camera);
  old.erase("perception");
  old.erase("noise");
  EXPECT_FALSE(groundTruthPerception(fromJson(old)));
}

TEST(InvDriverConfig, ArchitectureMismatches) {
  InvDriverConfig a, b;
  b.attention_mode = AttentionMode::dense_masked;  // same function
  b.loss.plan_l1 = 9;                              // training-only
  EXPECT_TRUE(architectureMismatches(a, b).empty());
  b.attention_mode = AttentionMode::full;
  b.perception_intra = false;
  const auto diff = architectureMismatches(a, b);
  ASSERT_EQ(diff.size(), 2u);
  EXPECT_EQ(diff[0], "perception_intra: true vs false");
}

}  // namespace
}  // namespace invd
