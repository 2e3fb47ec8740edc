#include "tools/pybind/convert.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <stdexcept>

namespace invd::py {
namespace pb = pybind11;

namespace {

pb::array_t<double> matrices(const CameraRig& rig, int n) {
  pb::array_t<double> out({ssize_t(rig.cameras.size()), ssize_t(n), ssize_t(n)});
  double* d = out.mutable_data();
  for (const Camera& c : rig.cameras) {
    const Eigen::MatrixXd m = n == 3 ? Eigen::MatrixXd(c.K()) : Eigen::MatrixXd(c.cameraToEgo());
    for (int r = 0; r < n; ++r)
      for (int k = 0; k < n; ++k) *d++ = m(r, k);
  }
  return out;
}

pb::array_t<double> vec2(const Vec2& v) {
  pb::array_t<double> a(2);
  a.mutable_data()[0] = v.x();
  a.mutable_data()[1] = v.y();
  return a;
}

std::vector<Vec2> points(pb::handle obj) {
  const auto a = pb::array_t<double, pb::array::c_style | pb::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 2 || a.shape(1) != 2)
    throw std::invalid_argument("a trajectory must be an (N, 2) array of ego-frame points");
  std::vector<Vec2> pts;
  for (ssize_t i = 0; i < a.shape(0); ++i) pts.emplace_back(a.at(i, 0), a.at(i, 1));
  return pts;
}

std::vector<Trajectory> modes(pb::handle obj) {
  std::vector<Trajectory> out;
  if (pb::isinstance<pb::list>(obj) || pb::isinstance<pb::tuple>(obj)) {
    for (pb::handle m : obj) out.push_back({points(m), 0.0});
    return out;
  }
  const auto a = pb::array_t<double, pb::array::c_style | pb::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 3 || a.shape(2) != 2)
    throw std::invalid_argument("modes must be a (K, N, 2) array or a list of (N, 2) arrays");
  for (ssize_t k = 0; k < a.shape(0); ++k) {
    Trajectory t;
    for (ssize_t i = 0; i < a.shape(1); ++i) t.points.emplace_back(a.at(k, i, 0), a.at(k, i, 1));
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

pb::array_t<double> pointsArray(const std::vector<Vec2>& pts) {
  pb::array_t<double> a({ssize_t(pts.size()), ssize_t(2)});
  for (size_t i = 0; i < pts.size(); ++i) {
    a.mutable_at(ssize_t(i), 0) = pts[i].x();
    a.mutable_at(ssize_t(i), 1) = pts[i].y();
  }
  return a;
}

pb::dict observation(const Observation& obs, const CameraRig& rig) {
  pb::dict d;
  d["time"] = obs.time;
  if (obs.images.empty()) {
    d["images"] = pb::none();
  } else {
    const CameraImage& first = obs.images.front();
    pb::array_t<uint8_t> im(
        {ssize_t(obs.images.size()), ssize_t(first.height), ssize_t(first.width), ssize_t(3)});
    uint8_t* p = im.mutable_data();
    for (const CameraImage& c : obs.images) {
      if (c.width != first.width || c.height != first.height)
        throw std::runtime_error("camera images differ in size");
      std::memcpy(p, c.rgb.data(), c.rgb.size());
      p += c.rgb.size();
    }
    d["images"] = im;
  }
  pb::list names;
  for (const Camera& c : rig.cameras) names.append(c.name);
  d["cameras"] = names;
  pb::dict r;
  r["K"] = matrices(rig, 3);
  r["camera_to_ego"] = matrices(rig, 4);
  d["rig"] = r;
  d["speed"] = obs.speed;
  d["accel"] = obs.accel;
  d["yaw_rate"] = obs.yaw_rate;
  d["command"] = toString(obs.command);
  d["target"] = vec2(obs.target);
  d["route"] = pointsArray(obs.route);
  return d;
}

pb::dict tick(const TickRecord& t) {
  pb::dict d;
  d["time"] = t.time;
  d["ego"] = pb::make_tuple(t.ego_pose.x, t.ego_pose.y, t.ego_pose.yaw);
  d["speed"] = t.speed;
  d["route_progress"] = t.route_progress;
  d["speed_limit"] = t.speed_limit;
  d["off_road"] = t.off_road;
  d["in_corridor"] = t.in_corridor;
  d["wrong_way"] = t.wrong_way;
  d["red_light_crossed"] = t.red_light_crossed;
  d["ttc"] = t.ttc;
  pb::list cs;
  for (const CollisionEvent& c : t.new_collisions) {
    pb::dict e;
    e["agent"] = c.agent_id;
    e["class"] = toString(c.agent_class);
    e["at_fault"] = c.at_fault;
    e["kind"] = c.kind;
    cs.append(e);
  }
  d["collisions"] = cs;
  return d;
}

pb::dict scene(const Scene& s) {
  pb::dict d;
  d["time"] = s.time;
  pb::dict ego;
  ego["pose"] = pb::make_tuple(s.ego.pose.x, s.ego.pose.y, s.ego.pose.yaw);
  ego["speed"] = s.ego.speed;
  ego["accel"] = s.ego.accel;
  ego["yaw_rate"] = s.ego.yaw_rate;
  ego["box"] =
      pb::make_tuple(s.ego_box.x, s.ego_box.y, s.ego_box.yaw, s.ego_box.length, s.ego_box.width);
  d["ego"] = ego;
  pb::list agents;
  for (const Agent& a : s.agents) {
    pb::dict e;
    e["id"] = a.id;
    e["class"] = toString(a.cls);
    e["box"] = pb::make_tuple(a.box.x, a.box.y, a.box.yaw, a.box.length, a.box.width);
    e["speed"] = a.speed;
    e["velocity"] = vec2(a.velocity);
    agents.append(e);
  }
  d["agents"] = agents;
  pb::list lights;
  for (const StopLine& l : s.stop_lines) {
    pb::dict e;
    e["s"] = l.s;
    e["position"] = vec2(l.position);
    e["state"] = toString(l.state);
    lights.append(e);
  }
  d["stop_lines"] = lights;
  d["route_progress"] = s.route_progress;
  d["speed_limit"] = s.speed_limit;
  d["command"] = toString(s.command);
  d["target"] = vec2(s.target);
  return d;
}

Plan plan(pb::handle obj) {
  Plan p;
  if (pb::isinstance<pb::dict>(obj)) {
    const pb::dict d = pb::reinterpret_borrow<pb::dict>(obj);
    if (!d.contains("modes")) throw std::invalid_argument("a plan dict needs \"modes\"");
    p.modes = modes(d["modes"]);
    if (d.contains("chosen")) p.chosen = d["chosen"].cast<int>();
    if (d.contains("dt")) p.dt = d["dt"].cast<double>();
    if (d.contains("stop")) p.stop = d["stop"].cast<bool>();
    if (d.contains("scores")) {
      const auto s = d["scores"].cast<std::vector<double>>();
      if (s.size() != p.modes.size()) throw std::invalid_argument("one score per mode");
      for (size_t k = 0; k < s.size(); ++k) p.modes[k].score = s[k];
    }
  } else if (pb::isinstance<pb::tuple>(obj) && pb::len(obj) == 2 &&
             pb::isinstance<pb::int_>(obj[pb::int_(1)])) {
    p.modes = modes(obj[pb::int_(0)]);
    p.chosen = obj[pb::int_(1)].cast<int>();
  } else {
    p.modes.push_back({points(obj), 1.0});
  }
  return p;
}

pb::object fromJson(const nlohmann::json& j) {
  return pb::module_::import("json").attr("loads")(j.dump());
}

nlohmann::json toJson(pb::handle obj) {
  return nlohmann::json::parse(pb::module_::import("json").attr("dumps")(obj).cast<std::string>());
}

void flushStreams() {
  const pb::module_ sys = pb::module_::import("sys");
  for (const char* s : {"stdout", "stderr"}) {
    const pb::object f = sys.attr(s);
    if (!f.is_none() && pb::hasattr(f, "flush")) f.attr("flush")();
  }
}

}  // namespace invd::py
