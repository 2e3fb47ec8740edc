// Oversampling of turn, braking and stopping samples: which samples count, how many copies they
// get, and that the epoch order is a seeded permutation of the pool.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "invdriver_synthetic.h"
#include "planner/invdriver/train/oversampling.h"

namespace invd {
namespace {

DatasetSample rollingAt(double speed, double end_speed, Command command) {
  DatasetSample s;
  s.speed = speed;
  s.command = command;
  double x = 0;
  for (int t = 1; t <= kFutureSteps; ++t) {
    const double v = speed + (end_speed - speed) * t / kFutureSteps;
    x += 0.5 * v;
    s.ego_future.emplace_back(x, 0.0);
  }
  s.ego_future_valid.assign(kFutureSteps, 1);
  return s;
}

TEST(Oversampling, BrakingIsTheLabelsSpeedDrop) {
  EXPECT_TRUE(labelBrakes(rollingAt(10, 4, Command::straight), 3.0));
  EXPECT_FALSE(labelBrakes(rollingAt(10, 8, Command::straight), 3.0));
  EXPECT_FALSE(labelBrakes(rollingAt(4, 10, Command::straight), 3.0));  // speeding up
  DatasetSample cut = rollingAt(10, 2, Command::straight);
  cut.ego_future_valid.back() = 0;  // the rollout ended: no speed to read
  EXPECT_FALSE(labelBrakes(cut, 3.0));
}

TEST(Oversampling, StoppingIsALabelThatEndsStandingWhileTheEgoMoves) {
  EXPECT_TRUE(labelStops(rollingAt(1.2, 0.0, Command::straight)));   // creeping up to a stop
  EXPECT_TRUE(labelStops(rollingAt(8.0, 0.2, Command::straight)));   // also a braking label
  EXPECT_FALSE(labelStops(rollingAt(0.0, 0.0, Command::straight)));  // standing in a queue
  EXPECT_FALSE(labelStops(rollingAt(1.2, 0.8, Command::straight)));  // still rolling at the end
  DatasetSample cut = rollingAt(1.2, 0.0, Command::straight);
  cut.ego_future_valid.back() = 0;
  EXPECT_FALSE(labelStops(cut));
  Oversampling o;
  o.stopping = 6;
  EXPECT_TRUE(o.active());
  EXPECT_EQ(copiesOf(rollingAt(1.2, 0.0, Command::straight), o), 6);
  EXPECT_EQ(copiesOf(rollingAt(0.0, 0.0, Command::straight), o), 1);
}

TEST(Oversampling, CopiesTakeTheLargerFactor) {
  Oversampling o;
  o.turns = 3;
  o.braking = 5;
  EXPECT_EQ(copiesOf(rollingAt(10, 10, Command::straight), o), 1);
  EXPECT_EQ(copiesOf(rollingAt(10, 10, Command::left), o), 3);
  EXPECT_EQ(copiesOf(rollingAt(10, 10, Command::right), o), 3);
  EXPECT_EQ(copiesOf(rollingAt(10, 2, Command::straight), o), 5);
  EXPECT_EQ(copiesOf(rollingAt(10, 2, Command::left), o), 5);
  EXPECT_FALSE(Oversampling{}.active());
  EXPECT_EQ(copiesOf(rollingAt(10, 2, Command::left), Oversampling{}), 1);
}

TEST(Oversampling, PoolRepeatsTheRareSamplesAndShufflesBySeed) {
  const std::string dir = synthetic::tempDir("oversampling");
  std::filesystem::create_directories(std::filesystem::path(dir) / "shards");
  Shard sh;
  sh.scenario = "oversampling";
  sh.map = "maps/synthetic.net.xml";
  sh.rig = synthetic::syntheticRig(32, 18);
  for (int k = 0; k < 6; ++k) {
    DatasetSample s = synthetic::syntheticSample(k, 32, 18);
    s.command = Command::straight;
    sh.samples.push_back(s);
  }
  sh.samples[1].command = Command::left;
  sh.samples[4] = rollingAt(12, 3, Command::straight);
  sh.samples[4].jpeg = sh.samples[3].jpeg;
  writeShard(sh, (std::filesystem::path(dir) / "shards" / "a.shard").string());
  const ShardDataset data(dir);

  Oversampling o;
  o.turns = 2;
  o.braking = 4;
  const SamplePool pool = oversampledPool(data, o);
  EXPECT_EQ(pool.turn_samples, 1u);
  EXPECT_EQ(pool.braking_samples, 1u);
  EXPECT_EQ(pool.indices, (std::vector<size_t>{0, 1, 1, 2, 3, 4, 4, 4, 4, 5}));

  const auto a = shuffledPool(pool.indices, 7, 0);
  EXPECT_EQ(a, shuffledPool(pool.indices, 7, 0));
  EXPECT_NE(a, shuffledPool(pool.indices, 7, 1));
  auto sorted = a;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, pool.indices);
  // Without copies the pool shuffles exactly as the dataset's own epoch order.
  const SamplePool plain = oversampledPool(data, Oversampling{});
  EXPECT_EQ(shuffledPool(plain.indices, 7, 2), data.epochOrder(7, 2));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace invd
