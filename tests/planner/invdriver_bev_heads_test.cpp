// The shared trunk's dense heads: shapes, a trunk-only forward, the dense losses and their
// gradients, the validation metrics on known answers, and a trunk that learns a fixed batch.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "invdriver_synthetic.h"
#include "planner/bev_raster.h"
#include "planner/invdriver/model/model.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/dense_metrics.h"

namespace invd {
namespace {
using namespace invd::synthetic;

InvDriverConfig trunkConfig() {
  InvDriverConfig c = tinyConfig();  // 64 x 36 images: 8 x 5 depth cells; BEV 20 x 10
  c.depth_bins = 8;
  c.depth_max = 33;  // 4 m bins
  c.depth_lift = true;
  c.bev_heads = true;
  c.trunk_only = true;
  c.loss.depth = 1.0;
  c.loss.bev_raster = 1.0;
  c.loss.bev_centre = 1.0;
  c.loss.bev_box = 0.2;
  return c;
}

// A synthetic shard whose samples carry depth (a ramp per camera) and a drivable mask (|y| < 5).
Shard trunkShard(int n) {
  Shard sh;
  sh.scenario = "synthetic";
  sh.rig = syntheticRig(64, 36);
  for (int k = 0; k < n; ++k) {
    DatasetSample s = syntheticSample(k, 64, 36);
    s.depth_w = 8, s.depth_h = 5;
    for (int cam = 0; cam < 6; ++cam) {
      std::vector<uint16_t> cm(40);
      for (int i = 0; i < 40; ++i) cm[size_t(i)] = uint16_t(i < 16 ? 0 : 300 + 50 * i + 100 * k);
      s.depth_cm.push_back(cm);
    }
    s.drivable.assign((kDrivableW * kDrivableH + 7) / 8, 0);
    for (int row = 0; row < kDrivableH; ++row)
      for (int col = 0; col < kDrivableW; ++col)
        if (std::abs(-kRangeY + (row + 0.5) * kDrivableCell) < 5.0) {
          const size_t i = size_t(row * kDrivableW + col);
          s.drivable[i / 8] = uint8_t(s.drivable[i / 8] | (1u << (i % 8)));
        }
    sh.samples.push_back(s);
  }
  return sh;
}

TEST(BevHeads, ATrunkOnlyModelStopsAfterTheDenseHeads) {
  torch::manual_seed(0);
  const InvDriverConfig c = trunkConfig();
  InvDriverModel model(c);
  EXPECT_FALSE(model->map_decoder.is_empty());  // still built: the decoders train later
  torch::NoGradGuard no_grad;
  const ModelOutput out = model(randomInput(c, 2));
  EXPECT_EQ(out.dense.rasters.sizes().vec(), (std::vector<int64_t>{2, kBevRasterChannels, 10, 20}));
  EXPECT_EQ(out.dense.heatmap.sizes().vec(), (std::vector<int64_t>{2, 1, 10, 20}));
  EXPECT_EQ(out.dense.boxes.sizes().vec(), (std::vector<int64_t>{2, kBevBoxCode, 10, 20}));
  EXPECT_EQ(out.depth_logits.sizes().vec(), (std::vector<int64_t>{2, 6, 8, 5, 8}));
  EXPECT_FALSE(out.plan.defined());
  EXPECT_FALSE(out.map_points.defined());
}

TEST(BevHeads, TheDenseLossesReachTheTrunkAndVanishOnAPerfectPrediction) {
  torch::manual_seed(1);
  const InvDriverConfig c = trunkConfig();
  const Shard sh = trunkShard(2);
  const Batch b = makeBatch({{&sh, &sh.samples[0]}, {&sh, &sh.samples[1]}}, c);
  ASSERT_TRUE(b.targets[0].bev_rasters.defined());
  EXPECT_TRUE(b.targets[0].bev_known.all().item<bool>());
  InvDriverModel model(c);
  const ModelOutput out = model(b.input);
  const LossTerms t = computeLosses(out, b.targets, c);
  for (const char* k : {"depth", "bev_raster", "bev_centre", "bev_box", "total"})
    ASSERT_TRUE(t.count(k)) << k;
  EXPECT_EQ(t.count("plan_l1"), 0u);
  t.at("total").backward();
  const auto& g = model->backbone->body->ptr<torch::nn::Conv2dImpl>(0)->weight.grad();
  ASSERT_TRUE(g.defined());
  EXPECT_GT(g.abs().sum().item<double>(), 0);  // through the lift and the depth head
  // The targets as logits: the raster and centre losses nearly vanish, the boxes' exactly.
  BevHeadsOutput perfect;
  std::vector<torch::Tensor> r, h, x;
  for (const auto& s : b.targets) {
    r.push_back(s.bev_rasters * 40 - 20);
    h.push_back(torch::where(s.bev_peaks.unsqueeze(0), torch::full_like(s.bev_heatmap, 20.0),
                             torch::full_like(s.bev_heatmap, -20.0)));
    x.push_back(s.bev_boxes);
  }
  perfect.rasters = torch::stack(r);
  perfect.heatmap = torch::stack(h);
  perfect.boxes = torch::stack(x);
  const LossTerms p = bevLosses(perfect, b.targets);
  EXPECT_LT(p.at("bev_raster").item<double>(), 1e-6);
  EXPECT_LT(p.at("bev_centre").item<double>(), 1e-6);
  EXPECT_EQ(p.at("bev_box").item<double>(), 0.0);
  const LossTerms d = bevLosses(out.dense, b.targets);
  EXPECT_GT(d.at("bev_raster").item<double>(), 0.1);
}

TEST(BevHeads, ValidationMetricsOfKnownPredictions) {
  const InvDriverConfig c = trunkConfig();
  const Shard sh = trunkShard(1);
  const Batch b = makeBatch({{&sh, &sh.samples[0]}}, c);
  ModelOutput out;
  out.dense.rasters = (b.targets[0].bev_rasters * 2 - 1).unsqueeze(0);  // exactly right
  auto depth_logits = torch::full({1, 6, 8, 5, 8}, -30.0);
  auto bins = depthBin(b.targets[0].depth, c);  // (6, 5, 8)
  depth_logits.scatter_(2, bins.unsqueeze(0).unsqueeze(2), 30.0);
  out.depth_logits = depth_logits;
  auto m = denseMetrics(denseCounts(out, b.targets, c));
  EXPECT_DOUBLE_EQ(m.at("iou_drivable"), 1.0);
  EXPECT_DOUBLE_EQ(m.at("iou_vehicle"), 1.0);
  EXPECT_DOUBLE_EQ(m.at("iou_divider"), 1.0);
  // Bin centres: at most half a 4 m bin off, over depths of 11 m and more.
  ASSERT_TRUE(m.count("depth_abs_rel"));
  EXPECT_LT(m.at("depth_abs_rel"), 2.0 / 11.0);
  out.dense.rasters = -out.dense.rasters;  // exactly wrong
  m = denseMetrics(denseCounts(out, b.targets, c));
  EXPECT_DOUBLE_EQ(m.at("iou_vehicle"), 0.0);
}

TEST(BevHeads, TheTrunkLearnsAFixedBatch) {
  torch::manual_seed(2);
  torch::set_num_threads(1);
  const InvDriverConfig c = trunkConfig();
  const Shard sh = trunkShard(2);
  const Batch b = makeBatch({{&sh, &sh.samples[0]}, {&sh, &sh.samples[1]}}, c);
  InvDriverModel model(c);
  torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(3e-3));
  double first = 0, last = 0;
  for (int step = 0; step < 40; ++step) {
    opt.zero_grad();
    auto loss = computeLosses(model(b.input), b.targets, c).at("total");
    loss.backward();
    opt.step();
    (step == 0 ? first : last) = loss.item<double>();
  }
  EXPECT_LT(last, 0.5 * first);
}

}  // namespace
}  // namespace invd
