// The dataset reader from Python: list_shards(dir) and read_shard(path) -> samples with images.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>

#include "planner/dataset.h"
#include "tools/pybind/bindings.h"
#include "tools/pybind/convert.h"

namespace invd::py {
namespace pb = pybind11;

namespace {

pb::dict sample(const Shard& shard, const DatasetSample& s, bool images) {
  pb::dict d;
  d["time"] = s.time;
  d["speed"] = s.speed;
  d["accel"] = s.accel;
  d["yaw_rate"] = s.yaw_rate;
  d["command"] = toString(s.command);
  d["target"] = pointsArray({s.target}).attr("reshape")(2);
  d["ego_future"] = pointsArray(s.ego_future);
  d["ego_future_valid"] =
      pb::array_t<uint8_t>(ssize_t(s.ego_future_valid.size()), s.ego_future_valid.data());
  d["agents"] = s.agents.size();
  d["map_elements"] = s.map.size();
  if (images) {
    const std::vector<CameraImage> ims = decodeImages(shard, s);
    if (!ims.empty()) {
      pb::array_t<uint8_t> a(
          {ssize_t(ims.size()), ssize_t(ims[0].height), ssize_t(ims[0].width), ssize_t(3)});
      uint8_t* p = a.mutable_data();
      for (const CameraImage& im : ims) {
        if (im.width != ims[0].width || im.height != ims[0].height)
          throw std::runtime_error("shard images differ in size");
        std::memcpy(p, im.rgb.data(), im.rgb.size());
        p += im.rgb.size();
      }
      d["images"] = a;
    }
  }
  return d;
}

}  // namespace

void bindDataset(pb::module_& m) {
  static pb::exception<ShardError> shard_error(m, "ShardError", PyExc_IOError);
  m.def("list_shards", &listShards, pb::arg("dataset_dir"),
        "the shard files of a dataset folder (DIR/shards/*.shard), sorted");
  m.def(
      "read_shard",
      [](const std::string& path, bool images) {
        const Shard shard = readShard(path);
        pb::dict d;
        d["scenario"] = shard.scenario;
        d["seed"] = shard.seed;
        d["map"] = shard.map;
        pb::list cams;
        for (const ShardCamera& c : shard.rig) cams.append(c.name);
        d["cameras"] = cams;
        pb::list samples;
        for (const DatasetSample& s : shard.samples) samples.append(sample(shard, s, images));
        d["samples"] = samples;
        return d;
      },
      pb::arg("path"), pb::arg("images") = true,
      "one rollout's samples: ego status, command, target, the expert's future (6, 2) and, "
      "with images, the six decoded views (6, H, W, 3) uint8");
}

}  // namespace invd::py
