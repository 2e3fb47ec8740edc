#include "tools/report/run_trace.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "render/path_thumbnail.h"
#include "sim/world/atomic_file.h"

namespace invd {

namespace {

double round3(double v) { return std::isfinite(v) ? std::round(v * 1000) / 1000 : 0.0; }

nlohmann::json column(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(round3(x));
  return out;
}

std::vector<double> readColumn(const nlohmann::json& j, const char* key, size_t n) {
  std::vector<double> v = j.at(key).get<std::vector<double>>();
  if (v.size() != n)
    throw std::runtime_error(std::string("trace: column ") + key + " has " +
                             std::to_string(v.size()) + " entries, t has " + std::to_string(n));
  return v;
}

}  // namespace

RunTrace traceOf(const RunRecord& rec) {
  RunTrace tr;
  tr.ended_by = rec.ended_by;
  const auto& ticks = rec.ticks;
  bool off_road = false, wrong_way = false;
  size_t left_corridor = ticks.size();  // first tick of the current stretch outside it
  for (size_t i = 0; i < ticks.size(); ++i) {
    const TickRecord& k = ticks[i];
    tr.t.push_back(k.time);
    tr.x.push_back(k.ego_pose.x);
    tr.y.push_back(k.ego_pose.y);
    tr.yaw.push_back(k.ego_pose.yaw);
    tr.speed.push_back(k.speed);
    tr.speed_limit.push_back(std::isfinite(k.speed_limit) ? k.speed_limit : 0.0);
    const double dt = i > 0 ? k.time - ticks[i - 1].time : 0.0;
    tr.accel.push_back(dt > 0 ? (k.speed - ticks[i - 1].speed) / dt : 0.0);
    auto mark = [&](const char* type, const std::string& detail = "") {
      tr.markers.push_back({type, k.time, k.ego_pose.x, k.ego_pose.y, detail});
    };
    for (const CollisionEvent& c : k.new_collisions)
      mark("collision", c.agent_id + " (" + toString(c.agent_class) + ", " +
                            (c.at_fault ? "at fault" : "not at fault") + ")");
    if (k.off_road && !off_road) mark("off_road");
    if (k.red_light_crossed) mark("red_light");
    if (k.wrong_way && !wrong_way) mark("wrong_way");
    off_road = k.off_road;
    wrong_way = k.wrong_way;
    if (k.in_corridor)
      left_corridor = ticks.size();
    else if (left_corridor == ticks.size())
      left_corridor = i;
  }
  if (rec.ended_by == "route_deviation" && left_corridor < ticks.size()) {
    const TickRecord& k = ticks[left_corridor];
    TraceMarker m{"route_deviation", k.time, k.ego_pose.x, k.ego_pose.y, ""};
    size_t at = 0;  // keep time order
    while (at < tr.markers.size() && tr.markers[at].t <= m.t) ++at;
    tr.markers.insert(tr.markers.begin() + long(at), m);
  }
  return tr;
}

nlohmann::json traceJson(const RunTrace& tr) {
  nlohmann::json j;
  j["ended_by"] = tr.ended_by;
  j["t"] = column(tr.t);
  j["x"] = column(tr.x);
  j["y"] = column(tr.y);
  j["yaw"] = column(tr.yaw);
  j["speed"] = column(tr.speed);
  j["accel"] = column(tr.accel);
  j["speed_limit"] = column(tr.speed_limit);
  nlohmann::json markers = nlohmann::json::array();
  for (const TraceMarker& m : tr.markers) {
    nlohmann::json mj{{"type", m.type}, {"t", round3(m.t)}, {"x", round3(m.x)}, {"y", round3(m.y)}};
    if (!m.detail.empty()) mj["detail"] = m.detail;
    markers.push_back(mj);
  }
  j["markers"] = markers;
  return j;
}

RunTrace traceFromJson(const nlohmann::json& j) {
  try {
    RunTrace tr;
    tr.ended_by = j.value("ended_by", std::string());
    tr.t = j.at("t").get<std::vector<double>>();
    const size_t n = tr.t.size();
    tr.x = readColumn(j, "x", n);
    tr.y = readColumn(j, "y", n);
    tr.yaw = readColumn(j, "yaw", n);
    tr.speed = readColumn(j, "speed", n);
    tr.accel = readColumn(j, "accel", n);
    tr.speed_limit = readColumn(j, "speed_limit", n);
    for (const auto& m : j.value("markers", nlohmann::json::array()))
      tr.markers.push_back({m.at("type").get<std::string>(), m.at("t").get<double>(),
                            m.at("x").get<double>(), m.at("y").get<double>(),
                            m.value("detail", std::string())});
    return tr;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("trace: ") + e.what());
  }
}

std::string tracePath(const std::string& dir, const std::string& stem) {
  return dir + "/traces/" + stem + ".json";
}

std::string thumbnailPath(const std::string& dir, const std::string& stem) {
  return dir + "/report_files/" + stem + ".bev.png";
}

void writeTraceFiles(const std::string& dir, const std::string& stem, const RunRecord& record,
                     const DrivableArea& drivable, const std::vector<MapElement>& elements,
                     const Polyline& route) {
  const RunTrace tr = traceOf(record);
  std::vector<Vec2> path;
  for (size_t i = 0; i < tr.t.size(); ++i) path.emplace_back(tr.x[i], tr.y[i]);
  size_t first = 0;  // the route point nearest the start of the drive
  if (!path.empty())
    for (size_t i = 1; i < route.size(); ++i)
      if ((route[i] - path.front()).squaredNorm() < (route[first] - path.front()).squaredNorm())
        first = i;
  const Polyline ahead(route.begin() + long(first), route.end());
  std::vector<PathMarker> markers;
  for (const TraceMarker& m : tr.markers) markers.push_back({Vec2(m.x, m.y), m.type});
  std::filesystem::create_directories(dir + "/traces");
  std::filesystem::create_directories(dir + "/report_files");
  writeFileAtomically(tracePath(dir, stem), traceJson(tr).dump() + "\n");
  writeFileAtomically(thumbnailPath(dir, stem),
                      encodePng(drawPathThumbnail(drivable, elements, path, markers, ahead)));
}

}  // namespace invd
