#include "planner/dataset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/world/atomic_file.h"

namespace invd {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

constexpr char kMagic[8] = {'I', 'N', 'V', 'D', 'S', 'H', 'R', 'D'};

json vec(const Vec2& v) { return {v.x(), v.y()}; }
Vec2 vec(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }
json points(const std::vector<Vec2>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back(vec(p));
  return a;
}
std::vector<Vec2> points(const json& j) {
  std::vector<Vec2> out;
  for (const auto& p : j) out.push_back(vec(p));
  return out;
}

template <typename E, size_t N>
E parseEnum(const std::string& s, const std::array<E, N>& values) {
  for (E v : values)
    if (s == toString(v)) return v;
  throw ShardError("unknown label '" + s + "'");
}
const std::array<MapClass, 3> kMapClasses{MapClass::divider, MapClass::ped_crossing,
                                          MapClass::boundary};
const std::array<AgentClass, 6> kAgentClasses{AgentClass::car,        AgentClass::truck,
                                              AgentClass::bus,        AgentClass::bicycle,
                                              AgentClass::motorcycle, AgentClass::pedestrian};
const std::array<Command, 3> kCommands{Command::right, Command::left, Command::straight};

json sampleJson(const DatasetSample& s, uint64_t& offset) {
  json j;
  j["time"] = s.time;
  j["ego"] = {{"speed", s.speed}, {"accel", s.accel}, {"yaw_rate", s.yaw_rate}};
  j["command"] = toString(s.command);
  j["target"] = vec(s.target);
  if (!s.route.empty()) j["route"] = points(s.route);
  j["ego_future"] = points(s.ego_future);
  j["ego_future_valid"] = s.ego_future_valid;
  json map = json::array();
  for (const auto& m : s.map)
    map.push_back({{"class", toString(m.cls)}, {"closed", m.closed}, {"points", points(m.points)}});
  j["map"] = map;
  json agents = json::array();
  for (const auto& a : s.agents)
    agents.push_back({{"id", a.id},
                      {"class", toString(a.cls)},
                      {"box", {a.box.x, a.box.y, a.box.yaw, a.box.length, a.box.width}},
                      {"height", a.height},
                      {"velocity", vec(a.velocity)},
                      {"future", points(a.future)},
                      {"future_valid", a.future_valid}});
  j["agents"] = agents;
  json images = json::array();
  for (const auto& blob : s.jpeg) {
    images.push_back({offset, blob.size()});
    offset += blob.size();
  }
  j["images"] = images;
  if (!s.depth_cm.empty()) {
    json blobs = json::array();
    for (const auto& d : s.depth_cm) {
      blobs.push_back({offset, d.size() * 2});
      offset += d.size() * 2;
    }
    j["depth"] = {{"width", s.depth_w}, {"height", s.depth_h}, {"cm_u16", blobs}};
  }
  if (!s.drivable.empty()) {
    j["drivable"] = {{"cell", kDrivableCell},
                     {"width", kDrivableW},
                     {"height", kDrivableH},
                     {"bits", {offset, s.drivable.size()}}};
    offset += s.drivable.size();
  }
  return j;
}

DatasetSample sampleFromJson(const json& j, const std::vector<uint8_t>& blobs) {
  DatasetSample s;
  s.time = j.at("time");
  s.speed = j.at("ego").at("speed");
  s.accel = j.at("ego").at("accel");
  s.yaw_rate = j.at("ego").at("yaw_rate");
  s.command = parseEnum(j.at("command").get<std::string>(), kCommands);
  s.target = vec(j.at("target"));
  if (j.contains("route")) s.route = points(j.at("route"));
  s.ego_future = points(j.at("ego_future"));
  s.ego_future_valid = j.at("ego_future_valid").get<std::vector<uint8_t>>();
  for (const auto& m : j.at("map"))
    s.map.push_back({parseEnum(m.at("class").get<std::string>(), kMapClasses),
                     points(m.at("points")), m.at("closed")});
  for (const auto& a : j.at("agents")) {
    SampleAgent g;
    g.id = a.at("id");
    g.cls = parseEnum(a.at("class").get<std::string>(), kAgentClasses);
    const auto& b = a.at("box");
    g.box = {b.at(0), b.at(1), b.at(2), b.at(3), b.at(4)};
    g.height = a.at("height");
    g.velocity = vec(a.at("velocity"));
    g.future = points(a.at("future"));
    g.future_valid = a.at("future_valid").get<std::vector<uint8_t>>();
    s.agents.push_back(std::move(g));
  }
  for (const auto& im : j.at("images")) {
    const uint64_t off = im.at(0), len = im.at(1);
    if (off + len > blobs.size()) throw ShardError("image blob out of range");
    s.jpeg.emplace_back(blobs.begin() + long(off), blobs.begin() + long(off + len));
  }
  if (j.contains("depth")) {
    const json& d = j.at("depth");
    s.depth_w = d.at("width");
    s.depth_h = d.at("height");
    for (const auto& blob : d.at("cm_u16")) {
      const uint64_t off = blob.at(0), len = blob.at(1);
      if (off + len > blobs.size() || len != uint64_t(s.depth_w) * uint64_t(s.depth_h) * 2)
        throw ShardError("depth blob out of range or of the wrong size");
      std::vector<uint16_t> cm(len / 2);
      std::memcpy(cm.data(), blobs.data() + off, len);
      s.depth_cm.push_back(std::move(cm));
    }
  }
  if (j.contains("drivable")) {
    const json& d = j.at("drivable");
    if (d.at("cell").get<double>() != kDrivableCell || d.at("width").get<int>() != kDrivableW ||
        d.at("height").get<int>() != kDrivableH)
      throw ShardError("drivable mask of another grid than this build's");
    const uint64_t off = d.at("bits").at(0), len = d.at("bits").at(1);
    if (off + len > blobs.size() || len != (uint64_t(kDrivableW) * kDrivableH + 7) / 8)
      throw ShardError("drivable blob out of range or of the wrong size");
    s.drivable.assign(blobs.begin() + long(off), blobs.begin() + long(off + len));
  }
  return s;
}

}  // namespace

uint32_t crc32(const uint8_t* data, size_t n, uint32_t crc) {
  static const auto table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

std::vector<uint8_t> encodeJpeg(const CameraImage& image, int quality) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<uint8_t> out;
  cv::imencode(".jpg", bgr, out, {cv::IMWRITE_JPEG_QUALITY, quality});
  return out;
}

std::vector<uint16_t> poolDepth(const CameraDepth& depth, int stride) {
  if (stride < 1) throw std::invalid_argument("poolDepth: stride must be positive");
  const int w = (depth.width + stride - 1) / stride, h = (depth.height + stride - 1) / stride;
  std::vector<uint16_t> out(size_t(w) * h, 0);
  const int lo = stride / 2, hi = stride - stride / 2;  // pixels stride*k - lo .. stride*k + hi - 1
  for (int i = 0; i < h; ++i)
    for (int j = 0; j < w; ++j) {
      float nearest = 0;
      for (int r = std::max(0, stride * i - lo); r < std::min(depth.height, stride * i + hi); ++r)
        for (int c = std::max(0, stride * j - lo); c < std::min(depth.width, stride * j + hi);
             ++c) {
          const float m = depth.metres[size_t(r) * depth.width + c];
          if (m > 0 && (nearest == 0 || m < nearest)) nearest = m;
        }
      out[size_t(i) * w + j] = uint16_t(std::min(65535.0, std::round(100.0 * nearest)));
    }
  return out;
}

std::vector<CameraImage> decodeImages(const Shard& shard, const DatasetSample& sample) {
  std::vector<CameraImage> out;
  for (size_t i = 0; i < sample.jpeg.size(); ++i) {
    const cv::Mat bgr = cv::imdecode(sample.jpeg[i], cv::IMREAD_COLOR);
    if (bgr.empty()) throw ShardError("undecodable image in shard of " + shard.scenario);
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    CameraImage im;
    im.camera = i < shard.rig.size() ? shard.rig[i].name : "";
    im.width = rgb.cols;
    im.height = rgb.rows;
    im.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
    out.push_back(std::move(im));
  }
  return out;
}

void writeShard(const Shard& shard, const std::string& path) {
  json header;
  header["scenario"] = shard.scenario;
  header["seed"] = shard.seed;
  header["map"] = shard.map;
  json rig = json::array();
  for (const auto& c : shard.rig)
    rig.push_back({{"name", c.name},
                   {"width", c.width},
                   {"height", c.height},
                   {"K", c.K},
                   {"camera_to_ego", c.camera_to_ego}});
  header["rig"] = rig;
  uint64_t offset = 0;
  json samples = json::array();
  for (const auto& s : shard.samples) samples.push_back(sampleJson(s, offset));
  header["samples"] = samples;
  const std::string text = header.dump();

  std::vector<uint8_t> bytes(kMagic, kMagic + 8);
  auto put = [&bytes](const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    bytes.insert(bytes.end(), b, b + n);
  };
  const uint32_t version = kShardVersion;
  const uint64_t len = text.size();
  put(&version, 4);
  put(&len, 8);
  put(text.data(), text.size());
  for (const auto& s : shard.samples) {
    for (const auto& blob : s.jpeg) put(blob.data(), blob.size());
    for (const auto& d : s.depth_cm) put(d.data(), d.size() * 2);
    put(s.drivable.data(), s.drivable.size());
  }
  const uint32_t crc = crc32(bytes.data(), bytes.size());
  put(&crc, 4);
  try {
    writeFileAtomically(path, std::string(bytes.begin(), bytes.end()));
  } catch (const std::runtime_error& e) {
    throw ShardError(e.what());
  }
}

Shard readShard(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ShardError(path + ": cannot open");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  if (bytes.size() < 24 || std::memcmp(bytes.data(), kMagic, 8) != 0)
    throw ShardError(path + ": not an InvDrive shard");
  uint32_t version, stored_crc;
  uint64_t len;
  std::memcpy(&version, &bytes[8], 4);
  if (version < 2 || version > kShardVersion)
    throw ShardError(path + ": shard version " + std::to_string(version) +
                     " is not supported (this build reads versions 2 to " +
                     std::to_string(kShardVersion) + ")");
  std::memcpy(&stored_crc, &bytes[bytes.size() - 4], 4);
  if (crc32(bytes.data(), bytes.size() - 4) != stored_crc)
    throw ShardError(path + ": checksum mismatch (the shard is damaged)");
  std::memcpy(&len, &bytes[12], 8);
  if (20 + len + 4 > bytes.size()) throw ShardError(path + ": truncated header");
  Shard shard;
  try {
    const json header = json::parse(bytes.begin() + 20, bytes.begin() + 20 + long(len));
    const std::vector<uint8_t> blobs(bytes.begin() + 20 + long(len), bytes.end() - 4);
    shard.scenario = header.at("scenario");
    shard.seed = header.at("seed");
    shard.map = header.value("map", "");
    for (const auto& c : header.at("rig")) {
      ShardCamera cam;
      cam.name = c.at("name");
      cam.width = c.at("width");
      cam.height = c.at("height");
      cam.K = c.at("K").get<std::array<double, 9>>();
      cam.camera_to_ego = c.at("camera_to_ego").get<std::array<double, 16>>();
      shard.rig.push_back(cam);
    }
    for (const auto& s : header.at("samples")) shard.samples.push_back(sampleFromJson(s, blobs));
  } catch (const json::exception& e) {
    throw ShardError(path + ": malformed header: " + e.what());
  } catch (const ShardError& e) {
    throw ShardError(path + ": " + e.what());
  }
  return shard;
}

std::vector<std::string> listShards(const std::string& dir) {
  std::vector<std::string> out;
  const fs::path shards = fs::path(dir) / "shards";
  if (!fs::exists(shards)) return out;
  for (const auto& e : fs::directory_iterator(shards))
    if (e.path().extension() == ".shard") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace invd
