// InVDriver training on a tiny synthetic dataset: the loss falls, a cut-off run resumed from its
// checkpoint continues bit-for-bit, a non-finite loss stops cleanly, the learning-rate schedule,
// the two stages, the ego-MLP baseline and the loss plot.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "invdriver_synthetic.h"
#include "planner/invdriver/ego_mlp.h"
#include "planner/invdriver/model/model.h"
#include "planner/invdriver/train/train.h"
#include "planner/invdriver/train/trainee.h"

namespace invd {
namespace {
using namespace invd::synthetic;
namespace fs = std::filesystem;

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

size_t column(const std::vector<std::vector<std::string>>& csv, const std::string& name) {
  for (size_t i = 0; i < csv.at(0).size(); ++i)
    if (csv[0][i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

class InvDriverTrain : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(tempDir("train"));
    writeSyntheticShard(*dir_ + "/data", "a", 0, 3, 64, 36);
    writeSyntheticShard(*dir_ + "/data", "b", 3, 3, 64, 36);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static TrainOptions options(const std::string& name) {
    TrainOptions o;
    o.model = tinyConfig();
    o.data_dir = *dir_ + "/data";
    o.eval_dir = *dir_ + "/data";
    o.eval_samples = 2;
    o.out = *dir_ + "/" + name + "/model.pt";
    o.threads = 1;
    o.batch_size = 2;
    o.lr = 1e-3;
    o.warmup_steps = 3;
    o.checkpoint_minutes = 0;
    o.log_every = 1000;
    o.quiet = true;
    return o;
  }
  static std::string* dir_;
};
std::string* InvDriverTrain::dir_ = nullptr;

TEST_F(InvDriverTrain, LossFalls) {
  TrainOptions o = options("falls");
  o.steps = 36;
  o.eval_every = 12;
  TrainSummary s;
  ASSERT_EQ(train(o, &s), 0);
  EXPECT_TRUE(s.finished);
  EXPECT_EQ(s.step, 36);
  EXPECT_GT(s.samples_per_s, 0);
  EXPECT_GE(s.val_total, 0);
  const auto csv = readCsv(lossLogPath(o.out, "csv"));
  ASSERT_EQ(csv.size(), 37u);
  const size_t total = column(csv, "total"), val = column(csv, "val_total");
  double first = 0, last = 0;
  for (int i = 1; i <= 6; ++i) first += std::stod(csv[size_t(i)][total]) / 6;
  for (int i = 31; i <= 36; ++i) last += std::stod(csv[size_t(i)][total]) / 6;
  EXPECT_LT(last, 0.8 * first) << "first " << first << " last " << last;
  EXPECT_FALSE(csv[12][val].empty());
  EXPECT_TRUE(csv[11][val].empty());
  EXPECT_TRUE(fs::exists(o.out));
  EXPECT_TRUE(fs::exists(trainStatePath(o.out)));
  EXPECT_GT(fs::file_size(lossLogPath(o.out, "png")), 1000u);
  // Named after the checkpoint, so that two runs in one folder keep their own logs.
  EXPECT_EQ(lossLogPath("w/ablations/no-intra.pt", "csv"), "w/ablations/no-intra.loss.csv");
  // The checkpoint loads into a model of its config.
  InvDriverModel m(readCheckpointConfig(o.out));
  EXPECT_NO_THROW(loadCheckpoint(o.out, m));
}

TEST_F(InvDriverTrain, ResumeContinuesBitForBit) {
  auto base = [](const std::string& name) {
    TrainOptions o = options(name);
    o.model.intra_block_prob = 0.25;  // training draws from torch's RNG: its state must resume
    o.model.dropout = 0.1;
    o.steps = 10;
    o.stage1_steps = 4;
    o.eval_every = 4;
    o.seed = 3;
    return o;
  };
  TrainOptions straight = base("straight");
  ASSERT_EQ(train(straight), 0);

  TrainOptions cut = base("cut");
  cut.stop_after_steps = 5;
  TrainSummary s1;
  ASSERT_EQ(train(cut, &s1), 0);
  EXPECT_FALSE(s1.finished);
  EXPECT_EQ(s1.step, 5);
  cut.stop_after_steps = -1;
  cut.resume = true;
  TrainSummary s2;
  ASSERT_EQ(train(cut, &s2), 0);
  EXPECT_EQ(s2.start_step, 5);
  EXPECT_TRUE(s2.finished);

  const auto a = readCsv(lossLogPath(straight.out, "csv"));
  const auto b = readCsv(lossLogPath(cut.out, "csv"));
  ASSERT_EQ(a.size(), 11u);
  ASSERT_EQ(b.size(), 11u);
  const size_t sps = column(a, "samples_per_s");
  for (size_t r = 0; r < a.size(); ++r) {
    ASSERT_EQ(a[r].size(), b[r].size());
    for (size_t c = 0; c < a[r].size(); ++c)
      if (c != sps) {
        EXPECT_EQ(a[r][c], b[r][c]) << "row " << r << " column " << a[0][c];
      }
  }
  InvDriverModel ma(straight.model), mb(straight.model);
  loadCheckpoint(straight.out, ma);
  loadCheckpoint(cut.out, mb);
  const auto pa = ma->named_parameters(), pb = mb->named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& item : pa) EXPECT_TRUE(torch::equal(item.value(), pb[item.key()])) << item.key();

  // Stage one logs no planning constraints; stage two does.
  const size_t coll = column(a, "plan_collision");
  EXPECT_TRUE(a[4][coll].empty());
  EXPECT_FALSE(a[5][coll].empty());
}

TEST_F(InvDriverTrain, NonFiniteLossStopsAndKeepsTheCheckpoint) {
  TrainOptions o = options("nan");
  o.steps = 2;
  o.eval_dir.clear();
  ASSERT_EQ(train(o), 0);
  const auto before = fs::last_write_time(o.out);
  const auto size = fs::file_size(o.out);
  // A loss weight beyond float range (a NaN one is refused up front): the float32 total becomes
  // infinite at the first step of the next run.
  o.model.loss.det_box = 1e300;
  o.steps = 5;
  testing::internal::CaptureStderr();
  EXPECT_EQ(train(o), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("not finite"), std::string::npos) << err;
  EXPECT_EQ(fs::last_write_time(o.out), before);
  EXPECT_EQ(fs::file_size(o.out), size);
}

// A camera model started from a camera checkpoint and a ground-truth one: each tensor comes
// from the last checkpoint with that name and shape; none that the camera one lacks stays new.
TEST(InvDriverInitFromParts, EachTensorComesFromTheLastCheckpointThatFits) {
  const std::string dir = tempDir("initparts");
  InvDriverConfig cam = tinyConfig(), gt = tinyConfig();
  gt.perception = "ground_truth";
  torch::manual_seed(1);
  InvDriverModel a(cam);
  torch::manual_seed(2);
  InvDriverModel b(gt);
  saveCheckpoint(dir + "/cam.pt", a);
  saveCheckpoint(dir + "/gt.pt", b);
  torch::manual_seed(3);
  InvDriverModel c(cam);
  const PartsTaken taken = initFromParts(*c, {dir + "/cam.pt", dir + "/gt.pt"});
  ASSERT_EQ(taken.counts.size(), 2u);
  EXPECT_TRUE(taken.fresh.empty());
  EXPECT_TRUE(taken.reshaped.empty());
  const auto pa = a->named_parameters(), pb = b->named_parameters();
  size_t from_b = 0;
  for (const auto& kv : c->named_parameters()) {
    const torch::Tensor* in_b = pb.find(kv.key());
    const bool b_fits = in_b && in_b->sizes() == kv.value().sizes();
    from_b += b_fits;
    EXPECT_TRUE(torch::equal(kv.value(), b_fits ? *in_b : pa[kv.key()])) << kv.key();
  }
  EXPECT_GT(from_b, 0u);  // motion and planning
  EXPECT_GT(taken.counts[1], 0u);
  EXPECT_GE(taken.counts[0], c->named_parameters().size());
  // What no checkpoint has stays as the seed made it, and is named.
  InvDriverConfig wider = cam;
  wider.bev_heads = true;
  InvDriverModel d(wider);
  const PartsTaken partial = initFromParts(*d, {dir + "/cam.pt"});
  ASSERT_FALSE(partial.fresh.empty());
  for (const auto& name : partial.fresh) EXPECT_EQ(name.rfind("bev_heads.", 0), 0u) << name;
  EXPECT_TRUE(partial.reshaped.empty());
  // A tensor of another shape is not taken, and is named.
  InvDriverConfig wide_ffn = cam;
  wide_ffn.ffn_dim = cam.ffn_dim * 2;
  InvDriverModel e(wide_ffn);
  const PartsTaken reshaped = initFromParts(*e, {dir + "/cam.pt"});
  ASSERT_FALSE(reshaped.reshaped.empty());
  EXPECT_EQ(reshaped.reshaped[0].rfind(dir + "/cam.pt: ", 0), 0u) << reshaped.reshaped[0];
  EXPECT_THROW(initFromParts(*d, {dir + "/missing.pt"}), std::exception);
  std::filesystem::remove_all(dir);
}

TEST(InvDriverTrainSchedule, WarmupThenCosine) {
  TrainOptions o;
  o.lr = 1e-3;
  o.steps = 100;
  o.warmup_steps = 10;
  EXPECT_NEAR(learningRate(o, 0), 1e-3 / 3, 1e-9);
  EXPECT_LT(learningRate(o, 5), learningRate(o, 9));
  EXPECT_NEAR(learningRate(o, 10), 1e-3 * (0.001 + 0.999 * 0.5 * (1 + std::cos(M_PI * 0.1))), 1e-9);
  EXPECT_NEAR(learningRate(o, 50), 1e-3 * (0.001 + 0.999 * 0.5), 1e-9);
  EXPECT_NEAR(learningRate(o, 100), 1e-6, 1e-12);
}

TEST_F(InvDriverTrain, EgoMlpLearnsAndLoads) {
  TrainOptions o = options("egomlp");
  o.ego_mlp = true;
  o.steps = 300;
  o.lr = 3e-3;
  o.warmup_steps = 10;
  o.eval_every = 0;
  TrainSummary s;
  ASSERT_EQ(train(o, &s), 0);
  const auto csv = readCsv(lossLogPath(o.out, "csv"));
  const size_t total = column(csv, "total");
  const double first = std::stod(csv[1][total]), last = s.last.at("total");
  EXPECT_LT(last, 0.3 * first) << first << " -> " << last;
  EgoMlp m = loadEgoMlp(o.out);
  torch::NoGradGuard no_grad;
  const auto plan = m->forward(torch::tensor({{6.0f, 0.0f, 0.0f}}), torch::tensor({int64_t(2)}));
  EXPECT_EQ(plan.sizes().vec(), (std::vector<int64_t>{1, 6, 2}));
  EXPECT_THROW(loadEgoMlp(*dir_ + "/falls/model.pt"), std::exception);
}

// The navigation target point as a further ego-MLP input: read only when configured, required
// then, and kept through the checkpoint's config.
TEST(EgoMlpTarget, MovesThePlanOnlyWhenConfigured) {
  torch::manual_seed(3);
  torch::NoGradGuard no_grad;
  const auto status = torch::tensor({{6.0f, 0.0f, 0.0f}});
  const auto cmd = torch::tensor({int64_t(1)});
  const auto left = torch::tensor({{25.0f, 15.0f}}), ahead = torch::tensor({{30.0f, 0.0f}});
  EgoMlp plain;
  EXPECT_TRUE(torch::equal(plain->forward(status, cmd, left), plain->forward(status, cmd, ahead)));
  EgoMlpConfig c;
  c.target = true;
  EgoMlp nav(c);
  EXPECT_GT((nav->forward(status, cmd, left) - nav->forward(status, cmd, ahead))
                .abs()
                .max()
                .item<float>(),
            1e-4);
  EXPECT_THROW(nav->forward(status, cmd), std::exception);
  const std::string path = tempDir("egomlp-target") + "/m.pt";
  saveEgoMlp(path, nav);
  EXPECT_TRUE(readEgoMlpConfig(path).target);
  EgoMlp back = loadEgoMlp(path);
  EXPECT_TRUE(torch::equal(back->forward(status, cmd, left), nav->forward(status, cmd, left)));
  EXPECT_THROW(egoMlpConfigFromJson(nlohmann::json{{"target", true}, {"targte", 1}}),
               std::invalid_argument);
}

TEST(EgoMlpStatus, IgnoresSpeedOnlyWhenSwitchedOff) {
  torch::manual_seed(4);
  torch::NoGradGuard no_grad;
  const auto slow = torch::tensor({{2.0f, 0.0f, 0.0f}}),
             fast = torch::tensor({{12.0f, 1.0f, 0.1f}});
  const auto cmd = torch::tensor({int64_t(2)});
  EgoMlp with_status;
  EXPECT_GT(
      (with_status->forward(slow, cmd) - with_status->forward(fast, cmd)).abs().max().item<float>(),
      1e-4);
  EgoMlpConfig c;
  c.ego_status = false;
  EgoMlp blind(c);
  EXPECT_TRUE(torch::equal(blind->forward(slow, cmd), blind->forward(fast, cmd)));
  EXPECT_FALSE(egoMlpConfigFromJson(toJson(c)).ego_status);
  EXPECT_TRUE(egoMlpConfigFromJson(nlohmann::json::object()).ego_status);  // older checkpoints
}

TEST(InvDriverTrainPlot, WritesAPng) {
  const std::string dir = tempDir("plot");
  {
    std::ofstream csv(dir + "/loss.csv");
    csv << "step,epoch,lr,total,plan_l1,grad_norm,samples_per_s,val_total,val_plan_l1\n";
    for (int i = 1; i <= 200; ++i)
      csv << i << ",0,1e-4," << 10.0 / i << "," << 1.0 / i << ",1,1,"
          << (i % 50 == 0 ? std::to_string(12.0 / i) : "") << ",\n";
  }
  EXPECT_TRUE(plotLossCsv(dir + "/loss.csv", dir + "/loss.png"));
  EXPECT_GT(fs::file_size(dir + "/loss.png"), 1000u);
  EXPECT_FALSE(plotLossCsv(dir + "/missing.csv", dir + "/x.png"));
  fs::remove_all(dir);
}

// The validation log: a header with the first row, a resumed run keeps the rows up to its
// checkpoint and drops those after it; the plot is a PNG.
TEST(InvDriverTrainPlot, TheValidationLogResumesAtItsCheckpoint) {
  const std::string dir = tempDir("val");
  const std::string csv = dir + "/trunk.val.csv";
  const auto lines = [&] {
    std::ifstream in(csv);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  };
  {
    ValidationLog log(csv, 0);
    for (int step : {1000, 2000, 3000})
      log.row(step, {{"iou_vehicle", step / 1e4}, {"depth_abs_rel", 0.3}});
  }
  EXPECT_EQ(lines(), (std::vector<std::string>{"step,depth_abs_rel,iou_vehicle", "1000,0.3,0.1",
                                               "2000,0.3,0.2", "3000,0.3,0.3"}));
  {
    ValidationLog log(csv, 2500);  // resumed from the checkpoint of step 2500
    log.row(3000, {{"iou_vehicle", 0.35}, {"depth_abs_rel", 0.3}});
  }
  EXPECT_EQ(lines(), (std::vector<std::string>{"step,depth_abs_rel,iou_vehicle", "1000,0.3,0.1",
                                               "2000,0.3,0.2", "3000,0.3,0.35"}));
  EXPECT_TRUE(plotValidationCsv(csv, dir + "/trunk.val.png"));
  EXPECT_GT(fs::file_size(dir + "/trunk.val.png"), 1000u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace invd
