// The expert driving dataset: one keyframe sample (six JPEG images and every perception,
// prediction and planning label, ego frame) and the shard file that holds a rollout's samples.
// Shard layout: "INVDSHRD" | u32 version | u64 header length | JSON header | JPEG blobs |
// u32 CRC-32 of everything before it. Readers refuse other versions and bad checksums.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/planner.h"

namespace invd {

// 2: samples carry the navigation target point; 3: and may carry pooled depth; 4: and the route
// ahead; 5: and may carry the drivable area around the ego (older versions read with none).
constexpr uint32_t kShardVersion = 5;
constexpr int kFutureSteps = 6;               // 0.5 s apart
constexpr int kMapPoints = 20;                // per map element
constexpr double kRangeX = 30, kRangeY = 15;  // perception range, ego frame
// The drivable-area mask of a sample: cells of kDrivableCell metres over the perception range.
constexpr double kDrivableCell = 0.5;
constexpr int kDrivableW = int(2 * kRangeX / kDrivableCell),
              kDrivableH = int(2 * kRangeY / kDrivableCell);

struct ShardError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SampleMapElement {
  MapClass cls = MapClass::divider;
  std::vector<Vec2> points;  // kMapPoints, ego frame; closed polygons do not repeat the first
  bool closed = false;
};

struct SampleAgent {
  std::string id;
  AgentClass cls = AgentClass::car;
  Box2 box;  // ego frame
  double height = 1.5;
  Vec2 velocity{0, 0};                // ego frame
  std::vector<Vec2> future;           // kFutureSteps positions, ego frame at the keyframe
  std::vector<uint8_t> future_valid;  // 1 where the agent still exists then
};

struct DatasetSample {
  double time = 0;
  double speed = 0, accel = 0, yaw_rate = 0;
  Command command = Command::straight;
  Vec2 target{0, 0};                      // navigation target point, ego frame
  std::vector<Vec2> route;                // the route ahead (sim/world/route_ahead.h), ego frame
  std::vector<Vec2> ego_future;           // kFutureSteps rear-axle positions, ego frame
  std::vector<uint8_t> ego_future_valid;  // 0 where the rollout ended
  std::vector<SampleMapElement> map;
  std::vector<SampleAgent> agents;
  std::vector<std::vector<uint8_t>> jpeg;  // one per camera, in rig order
  // The renderer's depth per camera (rig order), pooled by poolDepth to depth_w x depth_h cells
  // in centimetres; empty when recorded without it.
  int depth_w = 0, depth_h = 0;
  std::vector<std::vector<uint16_t>> depth_cm;
  // Where the ego could drive around it: kDrivableW x kDrivableH cells (row-major, rows along y
  // from -kRangeY, columns along x from -kRangeX, ego frame), one bit each (LSB first), set where
  // the cell's centre lies on a lane or junction; empty when recorded without it.
  std::vector<uint8_t> drivable;
  bool drivableAt(int col, int row) const {
    const size_t i = size_t(row) * kDrivableW + size_t(col);
    return (drivable[i / 8] >> (i % 8)) & 1;
  }
};

struct ShardCamera {
  std::string name;
  int width = 0, height = 0;
  std::array<double, 9> K{};               // row-major
  std::array<double, 16> camera_to_ego{};  // row-major
};

struct Shard {
  std::string scenario;
  int seed = 0;
  std::string map;  // network file the rollout ran on
  std::vector<ShardCamera> rig;
  std::vector<DatasetSample> samples;
};

// Atomic write (temporary file, then rename).
void writeShard(const Shard& shard, const std::string& path);
// Throws ShardError naming the file for a bad magic, unknown version or checksum mismatch.
Shard readShard(const std::string& path);
// Decodes one sample's images (JPEG -> RGB rows, top first).
std::vector<CameraImage> decodeImages(const Shard& shard, const DatasetSample& sample);
std::vector<uint8_t> encodeJpeg(const CameraImage& image, int quality = 90);
// Depth at a feature stride: cell (i, j) holds the nearest surface among the pixels within half a
// stride of pixel (stride i, stride j), where feature (i, j) of that many stride-2 stages is
// centred (lift_registration "centres"), in centimetres (rounded, at most 65535), 0 where every
// pixel saw sky. ceil(height / stride) x ceil(width / stride) cells, row-major.
std::vector<uint16_t> poolDepth(const CameraDepth& depth, int stride);

// The shards of a dataset folder (DIR/shards/*.shard), sorted; streamed one at a time by callers.
std::vector<std::string> listShards(const std::string& dir);

uint32_t crc32(const uint8_t* data, size_t n, uint32_t crc = 0);

}  // namespace invd
