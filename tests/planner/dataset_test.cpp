#include "planner/dataset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace invd {
namespace {
namespace fs = std::filesystem;

Shard tinyShard() {
  Shard s;
  s.scenario = "tiny";
  s.seed = 4;
  s.map = "maps/x.net.xml";
  ShardCamera cam;
  cam.name = "CAM_FRONT";
  cam.width = 32;
  cam.height = 16;
  cam.K = {10, 0, 16, 0, 10, 8, 0, 0, 1};
  cam.camera_to_ego[0] = cam.camera_to_ego[5] = cam.camera_to_ego[10] = cam.camera_to_ego[15] = 1;
  s.rig.push_back(cam);
  DatasetSample d;
  d.time = 1.5;
  d.speed = 3;
  d.command = Command::left;
  d.target = {27.5, -3.25};
  d.route = {{5, 0}, {10, 0.5}, {15, 1.5}, {20, 3}, {24, 6}, {27.5, -3.25}};
  d.ego_future = std::vector<Vec2>(kFutureSteps, Vec2(1, 2));
  d.ego_future_valid = std::vector<uint8_t>(kFutureSteps, 1);
  d.map.push_back({MapClass::ped_crossing, std::vector<Vec2>(kMapPoints, Vec2(3, 4)), true});
  SampleAgent a;
  a.id = "bg1";
  a.cls = AgentClass::bus;
  a.box = {5, -2, 0.3, 12, 2.5};
  a.future = std::vector<Vec2>(kFutureSteps, Vec2(6, -2));
  a.future_valid = {1, 1, 1, 0, 0, 0};
  d.agents.push_back(a);
  CameraImage im;
  im.width = 32;
  im.height = 16;
  im.rgb.assign(32 * 16 * 3, 0);
  for (size_t i = 0; i < im.rgb.size(); i += 3) im.rgb[i] = 200;  // red
  d.jpeg.push_back(encodeJpeg(im));
  s.samples.push_back(d);
  return s;
}

TEST(Dataset, ShardRoundTrip) {
  const std::string path = testing::TempDir() + "/tiny.shard";
  writeShard(tinyShard(), path);
  const Shard back = readShard(path);
  EXPECT_EQ(back.scenario, "tiny");
  EXPECT_EQ(back.seed, 4);
  ASSERT_EQ(back.samples.size(), 1u);
  const DatasetSample& d = back.samples[0];
  EXPECT_EQ(d.command, Command::left);
  EXPECT_EQ(d.target, Vec2(27.5, -3.25));
  ASSERT_EQ(d.route.size(), 6u);
  EXPECT_EQ(d.route[4], Vec2(24, 6));
  EXPECT_EQ(d.map[0].cls, MapClass::ped_crossing);
  EXPECT_TRUE(d.map[0].closed);
  EXPECT_EQ(d.agents[0].cls, AgentClass::bus);
  EXPECT_EQ(d.agents[0].future_valid[3], 0);
  EXPECT_DOUBLE_EQ(d.agents[0].box.length, 12);
  const auto images = decodeImages(back, d);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images[0].width, 32);
  EXPECT_GT(images[0].rgb[0], 150);  // still red after JPEG
  EXPECT_LT(images[0].rgb[2], 60);
}

TEST(Dataset, DamagedOrForeignShardsAreRefused) {
  const std::string path = testing::TempDir() + "/damaged.shard";
  writeShard(tinyShard(), path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);
    f.put('X');
  }
  try {
    readShard(path);
    FAIL();
  } catch (const ShardError& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
  const std::string future = testing::TempDir() + "/future.shard";
  writeShard(tinyShard(), future);
  {
    std::fstream f(future, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8);
    const uint32_t v = 99;
    f.write(reinterpret_cast<const char*>(&v), 4);
  }
  try {
    readShard(future);
    FAIL();
  } catch (const ShardError& e) {
    EXPECT_NE(std::string(e.what()).find("version 99"), std::string::npos) << e.what();
  }
  std::ofstream(testing::TempDir() + "/text.shard") << "hello";
  EXPECT_THROW(readShard(testing::TempDir() + "/text.shard"), ShardError);
}

TEST(Dataset, DepthPoolsToTheNearestSurfaceAroundEachFeatureCentre) {
  CameraDepth d;
  d.width = 20, d.height = 9;  // stride 8: 3 x 2 cells, centred on pixels 0, 8, 16 / 0, 8
  d.metres.assign(size_t(d.width) * d.height, 0.0f);  // sky
  auto at = [&](int r, int c) -> float& { return d.metres[size_t(r) * d.width + c]; };
  at(8, 8) = 12.346f;  // cell (1, 1) covers pixels 4..11 both ways
  at(5, 10) = 30.0f;   // the same cell, farther: the nearest wins
  at(3, 8) = 7.0f;     // row 3 belongs to cell (0, 1), rows -4..3
  at(0, 19) = 700.0f;  // beyond 655.35 m: clamped
  const auto cm = poolDepth(d, 8);
  ASSERT_EQ(cm.size(), 6u);
  EXPECT_EQ(cm[1 * 3 + 1], 1235);  // centimetres, rounded
  EXPECT_EQ(cm[0 * 3 + 1], 700);
  EXPECT_EQ(cm[0 * 3 + 2], 65535);
  EXPECT_EQ(cm[0], 0);  // only sky
  EXPECT_THROW(poolDepth(d, 0), std::invalid_argument);
}

TEST(Dataset, DepthRoundTripsAndVersionTwoShardsReadWithNone) {
  Shard shard = tinyShard();
  DatasetSample& s = shard.samples[0];
  s.depth_w = 2, s.depth_h = 1;
  s.depth_cm = {{100, 65535}};
  const std::string path = testing::TempDir() + "/depth.shard";
  writeShard(shard, path);
  const Shard back = readShard(path);
  EXPECT_EQ(back.samples[0].depth_cm, s.depth_cm);
  EXPECT_EQ(back.samples[0].depth_w, 2);
  EXPECT_EQ(decodeImages(back, back.samples[0]).size(), 1u);  // the images' blobs are intact
  // A version-2 shard (no depth key; the same bytes otherwise) still reads.
  writeShard(tinyShard(), path);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const uint32_t v2 = 2;
  bytes.replace(8, 4, reinterpret_cast<const char*>(&v2), 4);
  const uint32_t crc = crc32(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size() - 4);
  bytes.replace(bytes.size() - 4, 4, reinterpret_cast<const char*>(&crc), 4);
  std::ofstream(path, std::ios::binary) << bytes;
  const Shard old = readShard(path);
  EXPECT_TRUE(old.samples[0].depth_cm.empty());
  EXPECT_EQ(old.samples[0].command, Command::left);
}

TEST(Dataset, TheDrivableMaskRoundTripsBesideDepthAndImages) {
  Shard shard = tinyShard();
  DatasetSample& s = shard.samples[0];
  s.depth_w = 2, s.depth_h = 1;
  s.depth_cm = {{100, 65535}};
  s.drivable.assign((kDrivableW * kDrivableH + 7) / 8, 0);
  s.drivable[0] = 0x05;                         // cells (0, 0) and (2, 0)
  s.drivable[(kDrivableW * 3 + 7) / 8] = 0x80;  // a cell of row 3
  const std::string path = testing::TempDir() + "/drivable.shard";
  writeShard(shard, path);
  const Shard back = readShard(path);
  EXPECT_EQ(back.samples[0].drivable, s.drivable);
  EXPECT_TRUE(back.samples[0].drivableAt(0, 0));
  EXPECT_FALSE(back.samples[0].drivableAt(1, 0));
  EXPECT_TRUE(back.samples[0].drivableAt(2, 0));
  EXPECT_EQ(back.samples[0].depth_cm, s.depth_cm);
  EXPECT_EQ(decodeImages(back, back.samples[0]).size(), 1u);
  EXPECT_TRUE(readShard(path).samples.size() == shard.samples.size());
}

TEST(Dataset, Crc32KnownValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const uint8_t*>(s.data()), s.size()), 0xCBF43926u);
}

}  // namespace
}  // namespace invd
