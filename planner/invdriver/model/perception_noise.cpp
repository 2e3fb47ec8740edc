#include "planner/invdriver/model/perception_noise.h"

#include <cmath>
#include <random>

namespace invd {

bool anyNoise(const PerceptionNoiseConfig& n) {
  return n.position > 0 || n.heading > 0 || n.miss > 0 || n.false_agents > 0 || n.map_points > 0;
}

uint64_t noiseKey(const std::string& scenario, int seed, double time) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the name, then the seed and tick
  for (unsigned char ch : scenario) h = (h ^ ch) * 1099511628211ull;
  h = (h ^ uint64_t(uint32_t(seed))) * 1099511628211ull;
  return (h ^ uint64_t(std::llround(time * 10.0))) * 1099511628211ull;
}

DatasetSample perceiveWithNoise(const DatasetSample& sample, const PerceptionNoiseConfig& n,
                                uint64_t key) {
  if (!anyNoise(n)) return sample;
  DatasetSample s = sample;
  std::mt19937_64 rng(key ^ (uint64_t(uint32_t(n.seed)) * 0x9E3779B97F4A7C15ull));
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<SampleAgent> kept;
  for (SampleAgent a : s.agents) {
    if (n.miss > 0 && unit(rng) < n.miss) continue;
    const double dx = n.position * gauss(rng), dy = n.position * gauss(rng);
    a.box.x += dx;
    a.box.y += dy;
    for (auto& p : a.future) p += Vec2(dx, dy);  // futures stay relative to the reported centre
    a.box.yaw += n.heading * gauss(rng);
    kept.push_back(std::move(a));
  }
  if (n.false_agents > 0) {
    std::poisson_distribution<int> count(n.false_agents);
    const int k = count(rng);
    for (int i = 0; i < k; ++i) {
      SampleAgent f;
      f.id = "false-" + std::to_string(i);
      f.cls = AgentClass::car;
      f.box = {(2 * unit(rng) - 1) * kRangeX, (2 * unit(rng) - 1) * kRangeY,
               (2 * unit(rng) - 1) * M_PI, 4.5, 1.9};
      f.future.assign(kFutureSteps, f.box.centre());
      f.future_valid.assign(kFutureSteps, 0);
      kept.push_back(std::move(f));
    }
  }
  s.agents = std::move(kept);
  if (n.map_points > 0)
    for (auto& m : s.map)
      for (auto& p : m.points) p += Vec2(n.map_points * gauss(rng), n.map_points * gauss(rng));
  return s;
}

}  // namespace invd
