// `invdrive bench sim`: the per-tick collision and road checks on large inputs (moved here from
// the functional tests, where a wall-clock bound fails on a loaded machine).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <random>

#include "sim/collision/drivable_area.h"
#include "sim/collision/infractions.h"
#include "sim/world/frames.h"
#include "tools/commands.h"

namespace invd {
namespace {

double microsecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

// 60 x 60 rotated, non-convex lane shapes; 2000 car-sized boxes anywhere on the grid.
void drivableArea(benchmark::State& st) {
  DrivableArea area;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) {
      const Pose2 p{i * 40.0, j * 40.0, 0.1 * ((i * 7 + j * 3) % 10)};
      Polyline lane;
      for (const Vec2& v : {Vec2(0, 0), Vec2(30, 0), Vec2(30, 3.5), Vec2(15, 2.5), Vec2(0, 3.5)})
        lane.push_back(egoToWorld(p, v));
      area.lanes.push_back(lane);
    }
  const DrivableAreaIndex idx(area);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-50, 2450);
  std::vector<Box2> boxes;
  for (int k = 0; k < 2000; ++k) boxes.push_back(Box2{u(rng), u(rng), u(rng), 4.084, 1.85});
  double us = 0;
  int hits = 0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const Box2& b : boxes) hits += idx.cornersOffRoad(b) + (idx.laneContainingBox(b) >= 0);
    us += microsecondsSince(t0);
  }
  benchmark::DoNotOptimize(hits);
  st.counters["us_per_box"] = us / double(st.iterations() * boxes.size());
}

// One InfractionChecker::check with 100 cars around the ego on a network of 2000 lanes.
void infractionCheck(benchmark::State& st) {
  DrivableArea area;
  for (int i = 0; i < 2000; ++i) {
    const double y = 3.5 * (i % 20), x = 200.0 * (i / 20);
    area.lanes.push_back({{x, y}, {x + 200, y}, {x + 200, y + 3.5}, {x, y + 3.5}});
  }
  InfractionChecker checker(area);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> dx(-60, 60), lane(0, 20), v(0, 15);
  std::vector<Scene> scenes;
  for (int k = 0; k < 200; ++k) {
    Scene s;
    s.ego.pose = Pose2{1000 + 0.1 * k, 36.75, 0.01};
    s.ego.speed = 12;
    s.ego_box = egoBox(s.ego.pose, s.ego_geometry);
    for (int j = 0; j < 100; ++j) {
      Agent a;
      a.id = "a" + std::to_string(k) + "_" + std::to_string(j);
      a.box = Box2{1000 + dx(rng), 3.5 * std::floor(lane(rng)) + 1.75, 0, 4.0, 1.8};
      a.speed = v(rng);
      a.velocity = Vec2(a.speed, 0);
      s.agents.push_back(a);
    }
    scenes.push_back(std::move(s));
  }
  double us = 0;
  for (auto _ : st) {
    TickRecord rec;
    const auto t0 = std::chrono::steady_clock::now();
    for (const Scene& s : scenes) checker.check(s, 0, 0, rec);
    us += microsecondsSince(t0);
  }
  st.counters["us_per_tick"] = us / double(st.iterations() * scenes.size());
}

}  // namespace

void registerCollisionBenchmarks() {
  benchmark::RegisterBenchmark("sim/drivable_area_3600_lanes", drivableArea)->Iterations(3);
  benchmark::RegisterBenchmark("sim/infraction_check_100_agents", infractionCheck)->Iterations(3);
}

}  // namespace invd
