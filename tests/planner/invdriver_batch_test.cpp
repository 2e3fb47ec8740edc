// InVDriver batches from dataset samples (shapes, resize with K scaling, extrinsics, targets and
// their limits) and the shard dataset index (skipping damaged shards, deterministic shuffles).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "invdriver_synthetic.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/dataset_index.h"

namespace invd {
namespace {
using namespace invd::synthetic;
namespace fs = std::filesystem;

std::vector<int64_t> shape(const torch::Tensor& t) { return t.sizes().vec(); }

Shard syntheticShard(int n, int width, int height) {
  Shard sh;
  sh.scenario = "synthetic";
  sh.rig = syntheticRig(width, height);
  for (int k = 0; k < n; ++k) sh.samples.push_back(syntheticSample(k, width, height));
  return sh;
}

TEST(InvDriverBatch, ShapesResizeAndCameras) {
  torch::set_num_threads(1);
  const Shard sh = syntheticShard(2, 80, 45);
  const InvDriverConfig c = tinyConfig();  // 64 x 36 input: the images are resized
  const Batch b = makeBatch({{&sh, &sh.samples[0]}, {&sh, &sh.samples[1]}}, c);
  EXPECT_EQ(shape(b.input.images), (std::vector<int64_t>{2, 6, 3, 36, 64}));
  EXPECT_EQ(shape(b.input.intrinsics), (std::vector<int64_t>{2, 6, 3, 3}));
  EXPECT_EQ(shape(b.input.extrinsics), (std::vector<int64_t>{2, 6, 4, 4}));
  EXPECT_EQ(shape(b.input.ego_status), (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(b.input.command.scalar_type(), torch::kLong);
  EXPECT_EQ(b.input.command[1].item<int64_t>(), 1);
  EXPECT_FLOAT_EQ(b.input.ego_status[1][0].item<float>(), 5.f);
  ASSERT_EQ(b.targets.size(), 2u);

  // K scaled from 80 x 45 to 64 x 36 (factor 0.8), as the rig computes it at that size.
  const CameraRig rig = CameraRig::nuscenes(64, 36);
  for (int i = 0; i < 6; ++i) {
    const Eigen::Matrix3d k = rig.cameras[size_t(i)].K();
    EXPECT_NEAR(b.input.intrinsics[0][i][0][0].item<float>(), k(0, 0), 1e-3);
    EXPECT_NEAR(b.input.intrinsics[0][i][0][2].item<float>(), k(0, 2), 1e-3);
    EXPECT_NEAR(b.input.intrinsics[0][i][1][2].item<float>(), k(1, 2), 1e-3);
    // ego -> camera is the inverse of camera_to_ego.
    const Eigen::Matrix4d e2c = rig.cameras[size_t(i)].egoToCamera();
    for (int r = 0; r < 4; ++r)
      for (int q = 0; q < 4; ++q)
        EXPECT_NEAR(b.input.extrinsics[1][i][r][q].item<float>(), e2c(r, q), 1e-5);
  }
  // ImageNet normalisation: the top half's red channel is 150 (JPEG: about).
  const float red = b.input.images[0][0][0][4][10].item<float>();
  EXPECT_NEAR(red, (150 / 255.f - kImageMean[0]) / kImageStd[0], 0.1);

  // Without images nothing is decoded.
  const Batch e = makeBatch({{&sh, &sh.samples[0]}}, c, /*with_images=*/false);
  EXPECT_FALSE(e.input.images.defined());
  EXPECT_EQ(shape(e.input.ego_status), (std::vector<int64_t>{1, 3}));
}

// route_points: the route ahead of each sample reaches the batch; a sample recorded without it is
// refused with the shard's name.
TEST(InvDriverBatch, RouteAheadOfEachSampleOrAClearRefusal) {
  Shard sh = syntheticShard(2, 16, 16);
  for (int k = 0; k < 6; ++k) sh.samples[1].route.push_back({5.0 * (k + 1), 0.5 * k});
  InvDriverConfig c = tinyConfig();
  c.route_points = true;
  const Batch b = makeBatch({{&sh, &sh.samples[1]}}, c, /*with_images=*/false);
  EXPECT_EQ(shape(b.input.route), (std::vector<int64_t>{1, 6, 2}));
  EXPECT_FLOAT_EQ(b.input.route[0][5][0].item<float>(), 30.f);
  EXPECT_FLOAT_EQ(b.input.route[0][2][1].item<float>(), 1.f);
  try {
    makeBatch({{&sh, &sh.samples[0]}}, c, /*with_images=*/false);
    FAIL() << "a sample without the route ahead was batched";
  } catch (const ShardError& e) {
    EXPECT_NE(std::string(e.what()).find("shard synthetic"), std::string::npos) << e.what();
  }
  c.route_points = false;
  EXPECT_FALSE(makeBatch({{&sh, &sh.samples[0]}}, c, false).input.route.defined());
}

// loss.depth: each camera's pooled depth reaches the targets in metres on the model's stride-8
// grid; a sample without depth, or with depth of another grid, is refused with the shard's name.
TEST(InvDriverBatch, DepthTargetsInMetresOrAClearRefusal) {
  Shard sh = syntheticShard(2, 64, 36);
  InvDriverConfig c = tinyConfig();  // 64 x 36: 8 x 5 cells at stride 8
  c.depth_bins = 10;
  c.loss.depth = 1.0;
  DatasetSample& s = sh.samples[1];
  s.depth_w = 8;
  s.depth_h = 5;
  for (int cam = 0; cam < 6; ++cam) {
    std::vector<uint16_t> cm(40);
    for (size_t i = 0; i < cm.size(); ++i) cm[i] = uint16_t(100 * cam + i);
    s.depth_cm.push_back(cm);
  }
  const Batch b = makeBatch({{&sh, &s}}, c);
  ASSERT_TRUE(b.targets[0].depth.defined());
  EXPECT_EQ(shape(b.targets[0].depth), (std::vector<int64_t>{6, 5, 8}));
  EXPECT_FLOAT_EQ(b.targets[0].depth[3][1][2].item<float>(), 3.10f);  // camera 3, cell 10
  for (const DatasetSample* bad : {&sh.samples[0], &s}) {
    if (bad == &s) s.depth_w = 9;
    try {
      makeBatch({{&sh, bad}}, c);
      FAIL() << "a sample without usable depth was batched";
    } catch (const ShardError& e) {
      EXPECT_NE(std::string(e.what()).find("shard synthetic"), std::string::npos) << e.what();
    }
  }
  c.loss.depth = 0;  // no depth loss: no depth needed
  EXPECT_FALSE(makeBatch({{&sh, &sh.samples[0]}}, c).targets[0].depth.defined());
}

TEST(InvDriverBatch, Targets) {
  DatasetSample s = syntheticSample(2, 16, 16);
  InvDriverConfig c = tinyConfig();  // map_points 8: resampled from 20
  SampleTargets t = makeTargets(s, c);
  EXPECT_EQ(shape(t.map_points), (std::vector<int64_t>{5, 8, 2}));
  EXPECT_EQ(t.map_labels[4].item<int64_t>(), int64_t(MapClass::ped_crossing));
  EXPECT_TRUE(t.map_closed[4].item<bool>());
  EXPECT_FALSE(t.map_closed[0].item<bool>());
  // A resampled straight divider keeps its ends.
  EXPECT_NEAR(t.map_points[0][0][0].item<float>(), -30, 1e-4);
  EXPECT_NEAR(t.map_points[0][7][0].item<float>(), 30, 1e-4);
  EXPECT_NEAR(t.map_points[0][3][1].item<float>(), 1.75, 1e-4);
  // Agents: boxes x, y, length, width, yaw; futures as offsets; validity.
  ASSERT_EQ(shape(t.agent_boxes), (std::vector<int64_t>{2, 5}));
  EXPECT_FLOAT_EQ(t.agent_boxes[0][0].item<float>(), 12.f);  // the pedestrian at 12 m (y 5.9) ...
  EXPECT_FLOAT_EQ(t.agent_boxes[1][0].item<float>(), 14.f);  // ... is nearer than the lead at 14
  EXPECT_FLOAT_EQ(t.agent_boxes[1][2].item<float>(), 4.5f);
  EXPECT_FLOAT_EQ(t.agent_boxes[1][3].item<float>(), 1.8f);
  EXPECT_NEAR(t.agent_boxes[0][4].item<float>(), 1.57f, 1e-6);
  EXPECT_EQ(t.agent_labels[0].item<int64_t>(), int64_t(AgentClass::pedestrian));
  EXPECT_FLOAT_EQ(t.agent_future[1][2][0].item<float>(), 4.5f);  // 1.5 m per step, step 3
  EXPECT_FLOAT_EQ(t.agent_future[0][0][1].item<float>(), 0.5f);
  EXPECT_FALSE(t.agent_future_valid[0][4].item<bool>());
  EXPECT_TRUE(t.agent_future_valid[1][5].item<bool>());
  EXPECT_FLOAT_EQ(t.agent_velocity[1][0].item<float>(), 3.f);
  EXPECT_FLOAT_EQ(t.ego_future[1][0].item<float>(), 6.f);  // speed 6, 1 s
  EXPECT_EQ(t.command, 2);

  // Limits: the nearest M_I map elements and N_O agents.
  for (int i = 0; i < 12; ++i) {
    SampleAgent a = s.agents[0];
    a.box.x = 20 + i;
    s.agents.push_back(a);
    s.map.push_back({MapClass::divider, line({10, 10.0 + i * 0.2}, {20, 10.0 + i * 0.2}), false});
  }
  t = makeTargets(s, c);
  EXPECT_EQ(t.agent_labels.numel(), 8);
  EXPECT_EQ(t.map_labels.numel(), 10);
  EXPECT_LE(t.agent_boxes.select(1, 0).max().item<float>(), 25.f);  // 12, 14, 20..25
  // The five road elements (nearest) are kept.
  EXPECT_NEAR(t.map_points[0][0][1].item<float>(), 1.75, 1e-4);
}

TEST(ShardDataset, SkipsDamagedShardsAndShufflesDeterministically) {
  const std::string dir = tempDir("dsindex");
  writeSyntheticShard(dir, "a", 0, 3, 32, 18);
  writeSyntheticShard(dir, "b", 3, 4, 32, 18);
  const std::string bad = writeSyntheticShard(dir, "c", 7, 2, 32, 18);
  {
    std::fstream f(bad, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('X');  // checksum mismatch
  }
  ShardDataset data(dir);
  EXPECT_EQ(data.size(), 7u);
  EXPECT_EQ(data.numShards(), 2u);
  ASSERT_EQ(data.skipped().size(), 1u);
  EXPECT_NE(data.skipped()[0].find("checksum"), std::string::npos);
  EXPECT_DOUBLE_EQ(data.get(4).sample->speed, 8.0);  // sample k = 4 (b's second): speed 4 + k

  const auto e0 = data.epochOrder(7, 0), e0b = data.epochOrder(7, 0), e1 = data.epochOrder(7, 1);
  EXPECT_EQ(e0, e0b);
  EXPECT_NE(e0, e1);
  EXPECT_EQ(std::set<size_t>(e0.begin(), e0.end()).size(), 7u);
  // Pinned: std::mt19937_64 and drawIndex are specified bit-for-bit, so is the order on every
  // platform and standard library.
  std::mt19937_64 rng(42);
  std::vector<size_t> v{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  shuffleIndices(v, rng);
  EXPECT_EQ(v, (std::vector<size_t>{1, 7, 9, 0, 3, 8, 4, 2, 5, 6}));
  std::mt19937_64 r3(1);
  for (int i = 0; i < 1000; ++i) EXPECT_LT(drawIndex(r3, 3), 3u);

  // Streaming: the same samples, shard-blocked order.
  ShardDataset stream(dir, /*preload=*/false);
  EXPECT_EQ(stream.size(), 7u);
  EXPECT_DOUBLE_EQ(stream.get(4).sample->speed, 8.0);
  EXPECT_EQ(stream.get(6).sample->jpeg, data.get(6).sample->jpeg);
  const auto so = stream.epochOrder(7, 0);
  EXPECT_EQ(std::set<size_t>(so.begin(), so.end()).size(), 7u);
  int shard_changes = 0;
  for (size_t i = 1; i < so.size(); ++i)
    shard_changes += stream.locate(so[i]).first != stream.locate(so[i - 1]).first;
  EXPECT_EQ(shard_changes, 1);
  EXPECT_EQ(data.evenSubset(3), (std::vector<size_t>{0, 2, 4}));
  EXPECT_EQ(data.evenSubset(10).size(), 7u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace invd
