// The BEV feature cache: the cached features are the trunk's output on the same samples (fp16
// tolerance), a cache of another split or model shape is refused by name, and training on the
// cache leaves the trunk's weights as loaded while the decoders learn; a stopped run leaves the
// earlier cache as it was, and the next run resumes it.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "invdriver_synthetic.h"
#include "planner/invdriver/model/model.h"
#include "planner/invdriver/train/batch.h"
#include "planner/invdriver/train/bev_cache.h"
#include "planner/invdriver/train/train.h"

namespace invd {
namespace {
using namespace invd::synthetic;
namespace fs = std::filesystem;

InvDriverConfig trunkConfig() {
  InvDriverConfig c = tinyConfig();
  c.bev_heads = true;
  c.trunk_only = true;
  return c;
}

std::string writeCache(const std::string& dir, InvDriverModel& model) {
  saveCheckpoint(dir + "/trunk.pt", model);
  BevCacheOptions o;
  o.weights = dir + "/trunk.pt";
  o.data_dir = dir + "/data";
  o.out = dir + "/bev.cache";
  o.threads = 1;
  o.batch_size = 2;
  o.quiet = true;
  EXPECT_EQ(writeBevCache(o), 0);
  return o.out;
}

TEST(BevCache, TheCachedFeaturesAreTheTrunksOutputInHalfPrecision) {
  torch::set_num_threads(1);
  torch::manual_seed(0);
  const std::string dir = tempDir("bevcache");
  writeSyntheticShard(dir + "/data", "a", 0, 3, 64, 36);
  const InvDriverConfig c = trunkConfig();
  InvDriverModel model(c);
  model->eval();
  const std::string path = writeCache(dir, model);
  ShardDataset data(dir + "/data", true);
  const BevCache cache(path, data, c);
  const auto cached = cache.read({2, 0});
  ASSERT_EQ(cached.sizes(), torch::IntArrayRef({2, c.embed_dim, c.bev_size_y, c.bev_size_x}));
  torch::NoGradGuard no_grad;
  const SampleHandle h2 = data.get(2), h0 = data.get(0);
  const auto direct = model->forward(makeBatch({h2.ref(), h0.ref()}, c).input).bev;
  const double scale = direct.abs().max().item<double>();
  ASSERT_GT(scale, 0.0);
  EXPECT_TRUE(torch::allclose(cached, direct, 2e-3, 2e-3 * scale))
      << (cached - direct).abs().max().item<double>();
  // Another sample's features differ: the cache is read by index, not by position in a batch.
  EXPECT_FALSE(torch::allclose(cache.read({0})[0], direct[0], 1e-3, 1e-3 * scale));

  // Given the cached features, the model's decoders read them in place of the images.
  InvDriverConfig full = c;
  full.trunk_only = false;
  InvDriverModel decoders(full);
  decoders->eval();
  ModelInput in = makeBatch({h2.ref()}, full, /*with_images=*/false).input;
  in.bev = cache.read({2});
  const ModelOutput out = decoders->forward(in);
  EXPECT_EQ(out.map_points.size(0), 1);
  EXPECT_FALSE(out.depth_logits.defined());
  fs::remove_all(dir);
}

TEST(BevCache, ACacheOfAnotherSplitOrShapeIsRefusedByName) {
  torch::set_num_threads(1);
  const std::string dir = tempDir("bevcache-bad");
  writeSyntheticShard(dir + "/data", "a", 0, 2, 64, 36);
  writeSyntheticShard(dir + "/other", "a", 0, 3, 64, 36);
  const InvDriverConfig c = trunkConfig();
  InvDriverModel model(c);
  const std::string path = writeCache(dir, model);
  const ShardDataset data(dir + "/data", true), other(dir + "/other", true);
  EXPECT_NO_THROW((BevCache{path, data, c}));
  auto message = [&](const ShardDataset& d, const InvDriverConfig& cfg) {
    try {
      BevCache{path, d, cfg};
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(other, c).find(path), std::string::npos);
  InvDriverConfig wider = c;
  wider.bev_size_x = c.bev_size_x + 2;
  EXPECT_NE(message(data, wider).find("model's BEV"), std::string::npos);
  fs::resize_file(path, fs::file_size(path) - 10);
  EXPECT_NE(message(data, c).find("bytes"), std::string::npos);
  BevCacheOptions bad;
  bad.weights = dir + "/missing.pt";
  bad.data_dir = dir + "/data";
  bad.out = dir + "/never.cache";
  bad.quiet = true;
  EXPECT_EQ(writeBevCache(bad), 1);
  EXPECT_FALSE(fs::exists(bad.out));
  fs::remove_all(dir);
}

std::string fileBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// A stop signal between batches ends the run with 128 + signal and leaves the cache written
// before as it was; the samples done wait in OUT.partial, and the next run goes on from them to
// the uninterrupted run's cache, byte for byte, even after a kill cut the last batch short.
TEST(BevCache, AStoppedRunLeavesTheEarlierCacheAndTheNextRunResumes) {
  torch::set_num_threads(1);
  const std::string dir = tempDir("bevcache-stop");
  writeSyntheticShard(dir + "/data", "a", 0, 6, 64, 36);
  InvDriverModel model(trunkConfig());
  const std::string path = writeCache(dir, model);
  const std::string whole = fileBytes(path);
  const auto written = fs::last_write_time(path);
  BevCacheOptions o;
  o.weights = dir + "/trunk.pt";
  o.data_dir = dir + "/data";
  o.out = path;
  o.threads = 1;
  o.batch_size = 2;
  o.quiet = true;
  int polls = 0;
  o.stop_signal = [&polls] { return ++polls == 3 ? 15 : 0; };  // after two batches
  EXPECT_EQ(writeBevCache(o), 143);
  EXPECT_EQ(polls, 3);
  EXPECT_EQ(fileBytes(path), whole);
  EXPECT_EQ(fs::last_write_time(path), written);
  const std::string partial = path + ".partial";
  ASSERT_TRUE(fs::exists(partial));
  const size_t per_sample = (whole.size() - fs::file_size(partial)) / 2;  // one batch left
  EXPECT_EQ(fileBytes(partial), whole.substr(0, whole.size() - 2 * per_sample));

  // A kill in the middle of the third batch: half a sample more on disk, dropped on resume.
  {
    std::ofstream f(partial, std::ios::binary | std::ios::app);
    f << std::string(per_sample / 2, '\x7f');
  }
  fs::remove(path);
  polls = 0;
  o.stop_signal = [&polls] { return ++polls, 0; };
  EXPECT_EQ(writeBevCache(o), 0);
  EXPECT_EQ(polls, 1) << "the one batch the first run did not reach";
  EXPECT_EQ(fileBytes(path), whole);
  EXPECT_FALSE(fs::exists(partial));

  // A partial file of another checkpoint is not resumed: the run starts over.
  InvDriverModel other(trunkConfig());
  saveCheckpoint(dir + "/other.pt", other);
  o.weights = dir + "/other.pt";
  o.out = dir + "/other.cache";
  polls = 0;
  o.stop_signal = [&polls] { return ++polls == 3 ? 15 : 0; };
  EXPECT_EQ(writeBevCache(o), 143);
  fs::rename(dir + "/other.cache.partial", partial);
  o.weights = dir + "/trunk.pt";
  o.out = path;
  polls = 0;
  o.stop_signal = [&polls] { return ++polls, 0; };
  EXPECT_EQ(writeBevCache(o), 0);
  EXPECT_EQ(polls, 3) << "every batch again";
  EXPECT_EQ(fileBytes(path), whole);
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 4u) << "data, trunk.pt, other.pt and bev.cache only";
  fs::remove_all(dir);
}

TEST(BevCache, TrainingOnTheCacheKeepsTheTrunkAndMovesTheDecoders) {
  torch::set_num_threads(1);
  torch::manual_seed(0);
  const std::string dir = tempDir("bevcache-train");
  writeSyntheticShard(dir + "/data", "a", 0, 4, 64, 36);
  InvDriverConfig c = trunkConfig();
  c.trunk_only = false;
  InvDriverModel start(c);
  const std::string path = writeCache(dir, start);
  TrainOptions o;
  o.model = c;
  o.data_dir = dir + "/data";
  o.out = dir + "/decoders.pt";
  o.init_from = dir + "/trunk.pt";
  o.bev_cache = path;
  o.threads = 1;
  o.batch_size = 2;
  o.steps = 3;
  o.warmup_steps = 0;
  o.lr = 1e-3;
  o.quiet = true;
  ASSERT_EQ(train(o), 0);
  InvDriverModel trained(c);
  loadCheckpoint(o.out, trained);
  const auto a = start->named_parameters(), b = trained->named_parameters();
  for (const auto& kv : a) {
    const std::string& name = kv.key();
    const bool trunk = name.rfind("backbone.", 0) == 0 || name.rfind("bev_encoder.", 0) == 0 ||
                       name.rfind("bev_heads.", 0) == 0;
    if (trunk) {
      EXPECT_TRUE(torch::equal(kv.value(), b[name])) << name;
    }
  }
  bool decoder_moved = false;
  for (const auto& kv : a)
    if (kv.key().rfind("map_decoder.", 0) == 0 && !torch::equal(kv.value(), b[kv.key()]))
      decoder_moved = true;
  EXPECT_TRUE(decoder_moved);
  // A cache of another split is refused before any step.
  writeSyntheticShard(dir + "/more", "b", 10, 1, 64, 36);
  o.data_dir = dir + "/more";
  o.out = dir + "/refused.pt";
  EXPECT_EQ(train(o), 1);
  EXPECT_FALSE(fs::exists(o.out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace invd
