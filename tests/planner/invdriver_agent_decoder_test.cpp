// The agent decoder's queries started at the centre heatmap's peaks: which cells they take, where
// they begin, that the model reads the same seeds from images and from cached BEV features, and
// that the key is refused without the dense heads.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <stdexcept>

#include "invdriver_synthetic.h"
#include "planner/bev_raster.h"
#include "planner/invdriver/model/agent_decoder.h"
#include "planner/invdriver/model/model.h"

namespace invd {
namespace {
using namespace invd::synthetic;

InvDriverConfig heatmapConfig() {
  InvDriverConfig c = tinyConfig();  // BEV 20 x 10, 8 agent queries
  c.depth_bins = 8;
  c.depth_max = 33;
  c.depth_lift = true;
  c.bev_heads = true;
  c.agent_queries_from_heatmap = true;
  return c;
}

double logit(double p) { return std::log(p / (1 - p)); }

TEST(AgentDecoder, HeatmapSeedsAreTheStrongestPeaksWithTheirBoxOffsets) {
  const int64_t h = 10, w = 20;
  auto heat = torch::full({1, 1, h, w}, logit(0.02));
  auto boxes = torch::zeros({1, kBevBoxCode, h, w});
  auto set = [&](int64_t r, int64_t c, double p, double ox, double oy) {
    heat[0][0][r][c] = logit(p);
    boxes[0][0][r][c] = ox;
    boxes[0][1][r][c] = oy;
  };
  set(2, 3, 0.9, 0.25, -0.4);
  set(2, 4, 0.8, 0.0, 0.0);  // the strong peak's neighbour: no peak of its own
  set(7, 15, 0.6, -0.3, 0.1);
  set(5, 10, 0.7, 3.0, 0.0);  // an offset beyond a cell is held to one cell
  const AgentSeeds s = heatmapSeeds(heat, boxes, 6);
  ASSERT_EQ(s.cells.sizes().vec(), (std::vector<int64_t>{1, 6}));
  EXPECT_EQ(s.cells[0][0].item<int64_t>(), 2 * w + 3);
  EXPECT_EQ(s.cells[0][1].item<int64_t>(), 5 * w + 10);
  EXPECT_EQ(s.cells[0][2].item<int64_t>(), 7 * w + 15);
  EXPECT_NEAR(s.scores[0][0][0].item<float>(), 0.9, 1e-5);
  EXPECT_NEAR(s.scores[0][2][0].item<float>(), 0.6, 1e-5);
  // Then cells of the flat background (each a local maximum of its plateau); never the strong
  // peak's neighbour.
  for (int i = 3; i < 6; ++i) {
    EXPECT_NEAR(s.scores[0][i][0].item<float>(), 0.02, 1e-5) << i;
    EXPECT_NE(s.cells[0][i].item<int64_t>(), 2 * w + 4) << i;
  }
  // A slope falling away from one corner has one maximum; the other seeds score 0.
  const auto rows = torch::arange(h, torch::kFloat).view({h, 1}),
             cols = torch::arange(w, torch::kFloat).view({1, w});
  const AgentSeeds one = heatmapSeeds((-0.1 * (rows + cols)).view({1, 1, h, w}), boxes, 3);
  EXPECT_EQ(one.cells[0][0].item<int64_t>(), 0);
  EXPECT_NEAR(one.scores[0][0][0].item<float>(), 0.5, 1e-6);
  EXPECT_EQ(one.scores[0][1][0].item<float>(), 0.0f);
  EXPECT_EQ(one.scores[0][2][0].item<float>(), 0.0f);
  const auto ref = s.reference01[0];
  EXPECT_NEAR(ref[0][0].item<float>(), (3 + 0.5 + 0.25) / w, 1e-6);
  EXPECT_NEAR(ref[0][1].item<float>(), (2 + 0.5 - 0.4) / h, 1e-6);
  EXPECT_NEAR(ref[1][0].item<float>(), (10 + 0.5 + 1.0) / w, 1e-6);
  EXPECT_NEAR(ref[2][0].item<float>(), (15 + 0.5 - 0.3) / w, 1e-6);
  EXPECT_NEAR(ref[2][1].item<float>(), (7 + 0.5 + 0.1) / h, 1e-6);
}

TEST(AgentDecoder, HeatmapQueriesBeginAtTheirSeedsAndFollowThem) {
  torch::manual_seed(0);
  const InvDriverConfig c = heatmapConfig();
  AgentDecoder decoder(c);
  EXPECT_FALSE(decoder->query_embed.defined());  // no learned queries
  {
    torch::NoGradGuard no_grad;  // a regression head that leaves the centre where it starts
    auto& fc2 = decoder->reg_heads[0]->as<Mlp>()->fc2;
    fc2->weight.narrow(0, 0, 2).zero_();
    fc2->bias.narrow(0, 0, 2).zero_();
  }
  const auto bev = torch::randn({2, c.embed_dim, c.bev_size_y, c.bev_size_x});
  auto heat = torch::full({2, 1, c.bev_size_y, c.bev_size_x}, -6.0);
  heat[0][0][3][4] = 2.0;
  heat[1][0][8][17] = 2.0;
  const auto boxes = torch::zeros({2, kBevBoxCode, c.bev_size_y, c.bev_size_x});
  torch::NoGradGuard no_grad;
  const AgentSeeds seeds = heatmapSeeds(heat, boxes, c.agent_queries);
  const AgentDecoderOutput out = decoder(bev, &seeds);
  ASSERT_EQ(out.boxes.sizes().vec(), (std::vector<int64_t>{2, c.agent_queries, kBoxCode}));
  EXPECT_TRUE(torch::allclose(out.centres01, seeds.reference01, 1e-5, 1e-5));
  const BevGrid g{c.bev_size_x,  c.bev_size_y,  c.range_x_min,
                  c.range_x_max, c.range_y_min, c.range_y_max};
  EXPECT_NEAR(out.boxes[0][0][0].item<float>(), g.centre(3, 4).x(), 1e-4);
  EXPECT_NEAR(out.boxes[0][0][1].item<float>(), g.centre(3, 4).y(), 1e-4);
  EXPECT_NEAR(out.boxes[1][0][0].item<float>(), g.centre(8, 17).x(), 1e-4);
  EXPECT_NEAR(out.boxes[1][0][1].item<float>(), g.centre(8, 17).y(), 1e-4);
  // The strongest query's content is the BEV feature at its peak: another feature there changes
  // its box.
  auto other = bev.clone();
  other[0].select(1, 3).select(1, 4).add_(1.0);
  const AgentDecoderOutput moved = decoder(other, &seeds);
  EXPECT_GT((moved.boxes[0][0] - out.boxes[0][0]).abs().max().item<float>(), 1e-4);
  EXPECT_TRUE(torch::equal(moved.boxes[1], out.boxes[1]));  // the other sample is untouched
  // Without seeds the decoder refuses.
  EXPECT_THROW(decoder(bev, nullptr), c10::Error);
}

TEST(AgentDecoder, TheModelSeedsTheSameQueriesFromImagesAndFromCachedFeatures) {
  torch::manual_seed(1);
  const InvDriverConfig c = heatmapConfig();
  InvDriverModel model(c);
  model->eval();
  torch::NoGradGuard no_grad;
  ModelInput in = randomInput(c, 2);
  const ModelOutput from_images = model(in);
  ModelInput cached = in;
  cached.images = torch::Tensor();
  cached.bev = from_images.bev;
  const ModelOutput from_cache = model(cached);
  EXPECT_FALSE(from_cache.dense.heatmap.defined());  // the dense heads' losses stay off
  EXPECT_TRUE(torch::allclose(from_cache.agent_boxes, from_images.agent_boxes, 1e-5, 1e-5));
  EXPECT_TRUE(torch::allclose(from_cache.plan, from_images.plan, 1e-5, 1e-5));
}

TEST(AgentDecoder, QueriesBelowTheMaskScoreAreHiddenFromMotionAndPlan) {
  AgentSeeds seeds;
  seeds.scores = torch::tensor({0.5f, 0.05f, 0.1f, 0.0f}).view({1, 4, 1});
  const auto mask = seedKeyMask(seeds, 0.1).view({4});
  EXPECT_EQ(mask[0].item<float>(), 0.0f);
  EXPECT_LT(mask[1].item<float>(), -1e8);
  EXPECT_EQ(mask[2].item<float>(), 0.0f);
  EXPECT_LT(mask[3].item<float>(), -1e8);
  // In the model: the same weights (the same seed) plan otherwise once some queries are hidden,
  // and as before with a threshold that hides none.
  InvDriverConfig c = heatmapConfig();
  auto build = [&c] {
    torch::manual_seed(2);
    InvDriverModel m(c);
    m->eval();
    return m;
  };
  InvDriverModel all = build();
  torch::NoGradGuard no_grad;
  const ModelInput in = randomInput(c, 2);
  const ModelOutput a = all(in);
  const auto seeds_in = heatmapSeeds(a.dense.heatmap, a.dense.boxes, c.agent_queries);
  // A threshold between the seeds' scores (the random heatmap's peaks are all near 0.1).
  c.agent_mask_score = seeds_in.scores[0].flatten().median().item<double>() + 1e-7;
  const auto shown = (seeds_in.scores[0] >= c.agent_mask_score).sum().item<int64_t>();
  ASSERT_GT(shown, 0);
  ASSERT_LT(shown, c.agent_queries);
  InvDriverModel masked = build();
  EXPECT_GT((masked(in).plan[0] - a.plan[0]).abs().max().item<float>(), 1e-6);
  c.agent_mask_score = 1e-9;
  InvDriverModel none_hidden = build();
  ASSERT_GT(seeds_in.scores.min().item<float>(), 1e-9) << "every seed a peak";
  EXPECT_TRUE(torch::allclose(none_hidden(in).plan, a.plan, 1e-5, 1e-5));
}

TEST(AgentDecoder, HeatmapQueriesNeedTheDenseHeads) {
  InvDriverConfig c = heatmapConfig();
  c.bev_heads = false;
  try {
    validate(c);
    FAIL() << "accepted agent_queries_from_heatmap without bev_heads";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("agent_queries_from_heatmap"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace invd
