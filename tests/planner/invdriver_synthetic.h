// Test helpers for InVDriver training and evaluation: a tiny model config and small synthetic
// shards (six small JPEG views on the nuScenes-like rig, a road with dividers, agents, futures).
#pragma once

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "planner/dataset.h"
#include "planner/invdriver/model/config.h"
#include "sim/world/camera_rig.h"

namespace invd::synthetic {

inline InvDriverConfig tinyConfig() {
  InvDriverConfig c;
  c.embed_dim = 32;
  c.num_heads = 4;
  c.ffn_dim = 64;
  c.image_width = 64;
  c.image_height = 36;
  c.backbone_channels = {8, 16, 16, 32};
  c.bev_size_x = 20;
  c.bev_size_y = 10;
  c.map_instances = 10;
  c.map_points = 8;
  c.agent_queries = 8;
  c.map_layers = 1;
  c.det_layers = 1;
  return c;
}

inline std::vector<ShardCamera> syntheticRig(int width, int height) {
  std::vector<ShardCamera> rig;
  for (const Camera& cam : CameraRig::nuscenes(width, height).cameras) {
    ShardCamera s;
    s.name = cam.name;
    s.width = width;
    s.height = height;
    const Eigen::Matrix3d k = cam.K();
    const Eigen::Matrix4d t = cam.cameraToEgo();
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) s.K[size_t(3 * r + q)] = k(r, q);
    for (int r = 0; r < 4; ++r)
      for (int q = 0; q < 4; ++q) s.camera_to_ego[size_t(4 * r + q)] = t(r, q);
    rig.push_back(s);
  }
  return rig;
}

inline std::vector<Vec2> line(Vec2 a, Vec2 b, int n = kMapPoints) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) out.push_back(a + (b - a) * (double(i) / (n - 1)));
  return out;
}

// Sample k of a straight road: the ego at speed 4 + k, a lead car 8 + 3 k m ahead, one
// pedestrian, dividers and boundaries, a ped crossing; images whose content depends on k.
inline DatasetSample syntheticSample(int k, int width, int height) {
  DatasetSample s;
  s.time = 0.5 * k;
  s.speed = 4.0 + k;
  s.accel = 0.2 * (k % 3) - 0.2;
  s.yaw_rate = 0.01 * (k % 2);
  s.command = Command(k % 3);
  for (int t = 1; t <= kFutureSteps; ++t)
    s.ego_future.emplace_back(s.speed * 0.5 * t, 0.1 * t * (k % 2));
  s.ego_future_valid.assign(kFutureSteps, 1);
  if (k % 4 == 3) s.ego_future_valid[5] = 0;
  s.map.push_back({MapClass::divider, line({-30, 1.75}, {30, 1.75}), false});
  s.map.push_back({MapClass::divider, line({-30, -1.75}, {30, -1.75}), false});
  s.map.push_back({MapClass::boundary, line({-30, 5.25}, {30, 5.25}), false});
  s.map.push_back({MapClass::boundary, line({-30, -5.25}, {30, -5.25}), false});
  std::vector<Vec2> crossing;
  const double cx = 15 + k;
  for (int i = 0; i < kMapPoints; ++i) {  // a rectangle, 4 m x 10.5 m, perimeter order
    const double u = double(i) / kMapPoints * 4;
    const int side = int(u);
    const double f = u - side;
    const Vec2 c[4] = {{cx - 2, -5.25}, {cx + 2, -5.25}, {cx + 2, 5.25}, {cx - 2, 5.25}};
    crossing.push_back(c[side] + (c[(side + 1) % 4] - c[side]) * f);
  }
  s.map.push_back({MapClass::ped_crossing, crossing, true});
  SampleAgent lead;
  lead.id = "lead";
  lead.cls = AgentClass::car;
  lead.box = {8.0 + 3 * k, 0.0, 0.0, 4.5, 1.8};
  lead.velocity = {3.0, 0.0};
  for (int t = 1; t <= kFutureSteps; ++t) lead.future.emplace_back(lead.box.x + 1.5 * t, 0.0);
  lead.future_valid.assign(kFutureSteps, 1);
  s.agents.push_back(lead);
  SampleAgent ped;
  ped.id = "ped";
  ped.cls = AgentClass::pedestrian;
  ped.box = {12.0, 6.5 - 0.3 * k, 1.57, 0.6, 0.6};
  ped.velocity = {0.0, 1.0};
  for (int t = 1; t <= kFutureSteps; ++t) ped.future.emplace_back(12.0, ped.box.y + 0.5 * t);
  ped.future_valid = {1, 1, 1, 1, 0, 0};
  s.agents.push_back(ped);
  for (int c = 0; c < 6; ++c) {
    CameraImage im;
    im.width = width;
    im.height = height;
    im.rgb.resize(size_t(width * height * 3));
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        uint8_t* p = &im.rgb[size_t((y * width + x) * 3)];
        p[0] = uint8_t(y < height / 2 ? 150 : 70);
        p[1] = uint8_t((x * 7 + c * 40 + k * 25) % 256);
        p[2] = uint8_t(std::abs(x - (k * 5) % width) < 4 ? 230 : 40);
      }
    s.jpeg.push_back(encodeJpeg(im, 90));
  }
  return s;
}

// DIR/shards/<name>.shard with samples [first, first + n).
inline std::string writeSyntheticShard(const std::string& dir, const std::string& name, int first,
                                       int n, int width = 80, int height = 45) {
  std::filesystem::create_directories(std::filesystem::path(dir) / "shards");
  Shard sh;
  sh.scenario = name;
  sh.seed = first;
  sh.map = "maps/synthetic.net.xml";
  sh.rig = syntheticRig(width, height);
  for (int k = first; k < first + n; ++k) sh.samples.push_back(syntheticSample(k, width, height));
  const std::string path = (std::filesystem::path(dir) / "shards" / (name + ".shard")).string();
  writeShard(sh, path);
  return path;
}

inline std::string tempDir(const std::string& name) {
  const auto p =
      std::filesystem::temp_directory_path() / ("invd_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace invd::synthetic
