#include "sim/traffic/traffic_sim.h"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "sim/world/frames.h"
#include "sim/world/polyline.h"

namespace invd {
namespace {

const char* kEgo = "ego";
bool g_running = false;  // libsumo holds one simulation per process

struct TypeInfo {
  const char* id;
  const char* base;
  const char* vclass;
  double length, width, height, max_speed, accel;
  AgentClass cls;
};
const TypeInfo kTypes[] = {
    {"car", "DEFAULT_VEHTYPE", "passenger", 4.5, 1.8, 1.5, 33.3, 2.6, AgentClass::car},
    {"truck", "DEFAULT_VEHTYPE", "truck", 8.0, 2.4, 3.2, 25.0, 1.3, AgentClass::truck},
    {"bus", "DEFAULT_VEHTYPE", "bus", 12.0, 2.5, 3.0, 22.0, 1.2, AgentClass::bus},
    {"motorcycle", "DEFAULT_VEHTYPE", "motorcycle", 2.2, 0.9, 1.5, 33.3, 3.5,
     AgentClass::motorcycle},
    {"bicycle", "DEFAULT_BIKETYPE", "bicycle", 1.8, 0.65, 1.7, 6.0, 1.2, AgentClass::bicycle},
};

const TypeInfo* typeInfo(const std::string& type_id) {
  for (const auto& t : kTypes)
    if (type_id == t.id) return &t;
  return nullptr;
}

void defineTypes() {
  for (const auto& t : kTypes) {
    libsumo::VehicleType::copy(t.base, t.id);
    libsumo::VehicleType::setVehicleClass(t.id, t.vclass);
    libsumo::VehicleType::setLength(t.id, t.length);
    libsumo::VehicleType::setWidth(t.id, t.width);
    libsumo::VehicleType::setHeight(t.id, t.height);
    libsumo::VehicleType::setMaxSpeed(t.id, t.max_speed);
    libsumo::VehicleType::setAccel(t.id, t.accel);
  }
  EgoGeometry g;
  libsumo::VehicleType::copy("DEFAULT_VEHTYPE", kEgo);
  libsumo::VehicleType::setLength(kEgo, g.length);
  libsumo::VehicleType::setWidth(kEgo, g.width);
  libsumo::VehicleType::setHeight(kEgo, g.height);
  libsumo::VehicleType::setImperfection(kEgo, 0.0);
}

LightState lightFromChar(char c) {
  switch (c) {
    case 'r':
    case 'u':
      return LightState::red;
    case 'y':
    case 'Y':
      return LightState::yellow;
    case 'g':
    case 'G':
    case 's':
      return LightState::green;
    default:
      return LightState::none;
  }
}

std::string num(double v) { return std::to_string(v); }

// Why an event could not apply.
struct EventSkipped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

bool vehicleExists(const std::string& id) {
  const auto ids = libsumo::Vehicle::getIDList();
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace

TrafficSim::TrafficSim(const ScenarioSpec& spec, const RoadNetwork& net, const ExtractedMap& map,
                       int seed, const TrafficOptions& options)
    : spec_(spec), net_(net), map_(map), options_(options), rng_(uint64_t(seed) * 7919 + 17) {
  if (g_running) throw std::logic_error("one TrafficSim per process (libsumo)");
  route_ = layOutRoute(net, spec.ego.route.edges, spec.ego.depart_lane);
  if (spec.ego.arrival_pos >= 0) {
    const double last = net.edge(spec.ego.route.edges.back())->length();
    trimPath(route_.path, route_.path.length() - last + spec.ego.arrival_pos);
  }
  scene_.route = &route_.path;
  for (size_t i = 0; i < spec.events.size(); ++i) event_index_.push_back(i);
  std::stable_sort(event_index_.begin(), event_index_.end(),
                   [&spec](size_t a, size_t b) { return spec.events[a].at < spec.events[b].at; });
  for (size_t i : event_index_) events_.push_back(spec.events[i]);
  // Background traffic starts and ends on edges near the ego route.
  for (const auto& e : net.edges()) {
    if (!e.isNormal() || e.lanes.empty() || e.lanes[0].shape.empty()) continue;
    const Vec2 p = e.lanes[0].shape.front();
    const auto pr = project(route_.path.points, route_.path.s, p);
    if (std::abs(pr.lateral) > spec.traffic.spawn_radius) continue;
    if (e.carLaneCount() > 0) spawn_edges_.push_back(e.id);
    for (const auto& l : e.lanes)
      if (l.allows_pedestrian && !l.allows_car) {
        walk_edges_.push_back(e.id);
        break;
      }
  }
  g_running = true;
  try {
    libsumo::Simulation::start({"sumo",
                                "-n",
                                net.path(),
                                "--step-length",
                                num(options.step),
                                "--seed",
                                std::to_string(seed),
                                "--no-step-log",
                                "true",
                                "--no-warnings",
                                "true",
                                "--collision.action",
                                "none",
                                "--time-to-teleport",
                                "-1",
                                "--lanechange.duration",
                                "2",
                                "--ignore-route-errors",
                                "true",
                                "--begin",
                                "0"});
    defineTypes();
    libsumo::Route::add("ego_route", route_.path.edges);
    libsumo::Vehicle::add(kEgo, "ego_route", kEgo, "now", std::to_string(spec.ego.depart_lane),
                          num(spec.ego.depart_pos), num(spec.ego.depart_speed), "current",
                          spec.ego.arrival_pos >= 0 ? num(spec.ego.arrival_pos) : "max");
    for (const auto& a : spec.actors) {
      libsumo::Route::add("route_" + a.id, a.route.edges);
      libsumo::Vehicle::add(a.id, "route_" + a.id, a.type, "now", std::to_string(a.depart_lane),
                            num(a.depart_pos), num(a.depart_speed));
      if (a.max_speed > 0) libsumo::Vehicle::setMaxSpeed(a.id, a.max_speed);
    }
    libsumo::Simulation::step();
    const auto ids = libsumo::Vehicle::getIDList();
    if (std::find(ids.begin(), ids.end(), kEgo) == ids.end())
      throw std::runtime_error(spec.file + ": ego: SUMO could not insert the ego at depart_pos " +
                               num(spec.ego.depart_pos));
    if (!options.sumo_drives_ego) {
      libsumo::Vehicle::setSpeedMode(kEgo, 0);
      libsumo::Vehicle::setLaneChangeMode(kEgo, 0);
    }
    t0_ = libsumo::Simulation::getTime();
    for (int i = 0; i < spec.traffic.initial_vehicles; ++i) spawnBackground(true);
    readScene();
  } catch (const libsumo::TraCIException& e) {
    libsumo::Simulation::close();
    g_running = false;
    throw std::runtime_error(std::string("SUMO: ") + e.what());
  } catch (...) {
    libsumo::Simulation::close();
    g_running = false;
    throw;
  }
}

TrafficSim::~TrafficSim() {
  try {
    libsumo::Simulation::close();
  } catch (...) {
  }
  g_running = false;
}

double TrafficSim::uniform() { return double(rng_() >> 11) * 0x1.0p-53; }

void TrafficSim::spawnBackground(bool initial) {
  if (spawn_edges_.empty()) return;
  for (int attempt = 0; attempt < 10; ++attempt) {
    const std::string& from = spawn_edges_[size_t(uniform() * spawn_edges_.size())];
    const std::string& to = spawn_edges_[size_t(uniform() * spawn_edges_.size())];
    const double pick = uniform();
    std::string type = pick < 0.86   ? "car"
                       : pick < 0.93 ? "truck"
                       : pick < 0.96 ? "bus"
                       : pick < 0.98 ? "motorcycle"
                                     : "bicycle";
    auto r = libsumo::Simulation::findRoute(from, to, type);
    if (r.edges.empty() && type != "car") {
      type = "car";
      r = libsumo::Simulation::findRoute(from, to, type);
    }
    if (r.edges.empty()) continue;
    const NetEdge* e = net_.edge(from);
    double pos = 0;
    if (initial) {
      pos = uniform() * e->length();
      const bool near_ego =
          from == spec_.ego.route.edges.front() && std::abs(pos - spec_.ego.depart_pos) < 25.0;
      if (near_ego || e->length() < 10) continue;
    }
    const std::string id = "bg" + std::to_string(spawned_++);
    libsumo::Route::add("r_" + id, r.edges);
    libsumo::Vehicle::add(id, "r_" + id, type, "now", initial ? "random" : "best", num(pos), "max");
    return;
  }
}

void TrafficSim::spawnPedestrian() {
  if (walk_edges_.empty()) return;
  for (int attempt = 0; attempt < 10; ++attempt) {
    const std::string& from = walk_edges_[size_t(uniform() * walk_edges_.size())];
    const std::string& to = walk_edges_[size_t(uniform() * walk_edges_.size())];
    if (from == to) continue;
    const double pos = uniform() * net_.edge(from)->length();
    const auto stages = libsumo::Simulation::findIntermodalRoute(from, to, "", -1, 0, -1, -1, pos);
    if (stages.empty() || stages.front().edges.empty()) continue;
    const std::string id = "ped" + std::to_string(spawned_++);
    libsumo::Person::add(id, from, pos);
    for (const auto& s : stages) libsumo::Person::appendStage(id, s);
    return;
  }
}

bool TrafficSim::step(const EgoState* ego_next) {
  const double mean_vehicle_gap =
      spec_.traffic.vehicles_per_hour > 0 ? 3600.0 / spec_.traffic.vehicles_per_hour : -1;
  const double mean_ped_gap =
      spec_.traffic.pedestrians_per_hour > 0 ? 3600.0 / spec_.traffic.pedestrians_per_hour : -1;
  try {
    while (mean_vehicle_gap > 0 && next_vehicle_time_ <= scene_.time) {
      spawnBackground(false);
      next_vehicle_time_ += -std::log(1.0 - uniform()) * mean_vehicle_gap;
    }
    while (mean_ped_gap > 0 && next_pedestrian_time_ <= scene_.time) {
      spawnPedestrian();
      next_pedestrian_time_ += -std::log(1.0 - uniform()) * mean_ped_gap;
    }
    runEvents();
    for (auto it = resumes_.begin(); it != resumes_.end();) {
      if (it->first > scene_.time + 1e-9) {
        ++it;
        continue;
      }
      const auto ids = libsumo::Vehicle::getIDList();
      if (std::find(ids.begin(), ids.end(), it->second) != ids.end())
        libsumo::Vehicle::setSpeed(it->second, -1);  // back to SUMO's own driving
      it = resumes_.erase(it);
    }
    if (ego_next) {
      const EgoGeometry& g = scene_.ego_geometry;
      const Vec2 front = egoToWorld(ego_next->pose, Vec2(g.frontOffset(), 0));
      libsumo::Vehicle::moveToXY(kEgo, "", -1, front.x(), front.y(),
                                 yawToSumoAngle(ego_next->pose.yaw), 2);
      libsumo::Vehicle::setSpeed(kEgo, std::max(0.0, ego_next->speed));
      scene_.ego = *ego_next;
    }
    libsumo::Simulation::step();
    if (!vehicleExists(kEgo)) return false;
    if (ego_next) checkEgoAgreement(*ego_next);
    readScene();
  } catch (const libsumo::TraCIException& e) {
    throw std::runtime_error(std::string("SUMO: ") + e.what());
  }
  return true;
}

std::string egoAgreementError(const Vec2& sumo_front, double sumo_angle, const Pose2& loop_pose,
                              const EgoGeometry& geometry, double t) {
  const Vec2 front = egoToWorld(loop_pose, Vec2(geometry.frontOffset(), 0));
  const double gap = (sumo_front - front).norm();
  if (gap <= kEgoAgreement) return "";
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "two egos: at t=%.1f s SUMO holds the ego front at (%.3f, %.3f, %.1f deg) but the "
                "loop scores it at (%.3f, %.3f, %.1f deg), %.3f m apart",
                t, sumo_front.x(), sumo_front.y(), sumo_angle, front.x(), front.y(),
                yawToSumoAngle(loop_pose.yaw), gap);
  return buf;
}

void TrafficSim::checkEgoAgreement(const EgoState& ego) const {
  const auto p = libsumo::Vehicle::getPosition(kEgo);
  const std::string error =
      egoAgreementError(Vec2(p.x, p.y), libsumo::Vehicle::getAngle(kEgo), ego.pose,
                        scene_.ego_geometry, scene_.time + options_.step);
  if (!error.empty()) throw std::runtime_error(error);
}

void TrafficSim::runEvents() {
  while (next_event_ < events_.size() && events_[next_event_].at <= scene_.time + 1e-9) {
    const EventSpec& ev = events_[next_event_];
    EventOutcome o;
    o.index = event_index_[next_event_++];
    o.type = ev.type;
    o.at = ev.at;
    o.time = scene_.time;
    try {
      if (ev.type == "brake")
        o.agent = eventBrake(ev);
      else if (ev.type == "cut_in")
        o.agent = eventCutIn(ev);
      else if (ev.type == "pedestrian_crossing")
        o.agent = eventPedestrianCrossing(ev);
      else
        throw EventSkipped("unknown event type");
      o.applied = true;
    } catch (const EventSkipped& e) {
      o.reason = e.what();
    }
    outcomes_.push_back(std::move(o));
  }
}

std::string TrafficSim::eventBrake(const EventSpec& ev) {
  std::string target = ev.target;
  if (target == "lead") {
    target = libsumo::Vehicle::getLeader(kEgo, 150).first;
    if (target.empty()) throw EventSkipped("no leader within 150 m of the ego");
  }
  if (!vehicleExists(target)) throw EventSkipped("actor '" + target + "' is not on the road");
  libsumo::Vehicle::setDecel(target, ev.decel);
  libsumo::Vehicle::setEmergencyDecel(target, std::max(ev.decel, 9.0));
  const double v = libsumo::Vehicle::getSpeed(target);
  libsumo::Vehicle::slowDown(target, 0.0, std::max(0.1, v / ev.decel));
  libsumo::Vehicle::setSpeed(target, 0.0);
  if (ev.hold >= 0) resumes_.push_back({scene_.time + v / ev.decel + ev.hold, target});
  return target;
}

std::string TrafficSim::eventCutIn(const EventSpec& ev) {
  if (!vehicleExists(ev.target)) throw EventSkipped("actor '" + ev.target + "' is not on the road");
  const std::string ego_edge = libsumo::Vehicle::getRoadID(kEgo);
  const std::string target_edge = libsumo::Vehicle::getRoadID(ev.target);
  if (target_edge != ego_edge)
    throw EventSkipped("actor '" + ev.target + "' is on edge '" + target_edge + "', the ego on '" +
                       ego_edge + "'");
  libsumo::Vehicle::setLaneChangeMode(ev.target, 0);
  libsumo::Vehicle::changeLane(ev.target, libsumo::Vehicle::getLaneIndex(kEgo), 5.0);
  return ev.target;
}

std::string TrafficSim::eventPedestrianCrossing(const EventSpec& ev) {
  // The crossing: the given one, or the first crossing of a route edge ahead of the ego front.
  const NetEdge* crossing = ev.crossing == "auto" ? nullptr : net_.edge(ev.crossing);
  const double front_s = egoFrontProgress();
  if (!crossing) {
    double best = 1e18;
    for (const auto& e : net_.edges()) {
      if (e.function != "crossing" || e.lanes.empty()) continue;
      bool on_route = false;
      for (const auto& c : e.crossing_edges)
        on_route |= std::count(route_.path.edges.begin(), route_.path.edges.end(), c) > 0;
      if (!on_route) continue;
      const Polyline& sh = e.lanes[0].shape;
      const Vec2 mid = 0.5 * (sh.front() + sh.back());
      const auto pr = project(route_.path.points, route_.path.s, mid);
      if (pr.s > front_s + 3 && pr.s < best && std::abs(pr.lateral) < 15) {
        best = pr.s;
        crossing = &e;
      }
    }
  }
  if (!crossing || crossing->crossing_edges.empty())
    throw EventSkipped("no crossing of a route edge ahead of the ego");
  // Walk from the sidewalk of one crossed edge to the other's, next to the crossing's junction.
  const std::string junction = crossing->id.substr(1, crossing->id.rfind("_c") - 1);
  const auto& crossed = crossing->crossing_edges;
  const std::string from = crossed.front(), to = crossed.size() > 1 ? crossed.back() : from;
  const NetEdge* fe = net_.edge(from);
  const NetEdge* te = net_.edge(to);
  if (!fe || !te) throw EventSkipped("crossing '" + crossing->id + "' has no sidewalk edges");
  const double from_pos = fe->to == junction ? std::max(0.0, fe->length() - 1.0) : 1.0;
  const double to_pos = te->from == junction ? 1.0 : std::max(0.0, te->length() - 1.0);
  const auto stages =
      libsumo::Simulation::findIntermodalRoute(from, to, "", -1, 0, ev.speed, -1, from_pos, to_pos);
  if (stages.empty())
    throw EventSkipped("no walk from '" + from + "' to '" + to + "' over '" + crossing->id + "'");
  const std::string id = "crossing_ped" + std::to_string(spawned_++);
  libsumo::Person::add(id, from, from_pos);
  for (const auto& s : stages) libsumo::Person::appendStage(id, s);
  libsumo::Person::setSpeed(id, ev.speed);
  return id;
}

void TrafficSim::readScene() {
  scene_.time = libsumo::Simulation::getTime() - t0_;
  const EgoGeometry& g = scene_.ego_geometry;
  if (options_.sumo_drives_ego) {
    const auto p = libsumo::Vehicle::getPosition(kEgo);
    const double yaw = sumoAngleToYaw(libsumo::Vehicle::getAngle(kEgo));
    const double prev_yaw = scene_.ego.pose.yaw;
    const Vec2 rear = Vec2(p.x, p.y) - g.frontOffset() * Vec2(std::cos(yaw), std::sin(yaw));
    scene_.ego.pose = {rear.x(), rear.y(), yaw};
    scene_.ego.speed = libsumo::Vehicle::getSpeed(kEgo);
    scene_.ego.accel = libsumo::Vehicle::getAcceleration(kEgo);
    scene_.ego.yaw_rate = scene_.time > 0 ? wrapAngle(yaw - prev_yaw) / options_.step : 0.0;
  } else if (scene_.time <= 0) {  // first scene: the inserted pose
    const auto p = libsumo::Vehicle::getPosition(kEgo);
    const double yaw = sumoAngleToYaw(libsumo::Vehicle::getAngle(kEgo));
    const Vec2 rear = Vec2(p.x, p.y) - g.frontOffset() * Vec2(std::cos(yaw), std::sin(yaw));
    scene_.ego.pose = {rear.x(), rear.y(), yaw};
    scene_.ego.speed = libsumo::Vehicle::getSpeed(kEgo);
  }
  scene_.ego_box = egoBox(scene_.ego.pose, g);
  trackProgress();
  readAgents();
  readLights();
  if (options_.scene_map) scene_.map = map_.near(scene_.ego.pose.position(), options_.map_radius);
}

void TrafficSim::readAgents() {
  scene_.agents.clear();
  const Vec2 ego = scene_.ego.pose.position();
  const double r2 = options_.agent_radius * options_.agent_radius;
  for (const auto& id : libsumo::Vehicle::getIDList()) {
    if (id == kEgo) continue;
    const auto p = libsumo::Vehicle::getPosition(id);
    const Vec2 front(p.x, p.y);
    if ((front - ego).squaredNorm() > r2) continue;
    Agent a;
    a.id = id;
    const double yaw = sumoAngleToYaw(libsumo::Vehicle::getAngle(id));
    const Vec2 dir(std::cos(yaw), std::sin(yaw));
    const std::string type = libsumo::Vehicle::getTypeID(id);
    const TypeInfo* t = typeInfo(type);
    a.cls = t ? t->cls : AgentClass::car;
    a.height = t ? t->height : 1.5;
    const double len = libsumo::Vehicle::getLength(id);
    const Vec2 c = front - 0.5 * len * dir;
    a.box = {c.x(), c.y(), yaw, len, libsumo::Vehicle::getWidth(id)};
    a.speed = libsumo::Vehicle::getSpeed(id);
    a.velocity = a.speed * dir;
    a.accel = libsumo::Vehicle::getAcceleration(id);
    scene_.agents.push_back(std::move(a));
  }
  for (const auto& id : libsumo::Person::getIDList()) {
    const auto p = libsumo::Person::getPosition(id);
    const Vec2 c(p.x, p.y);
    if ((c - ego).squaredNorm() > r2) continue;
    Agent a;
    a.id = id;
    a.cls = AgentClass::pedestrian;
    a.height = 1.75;
    const double yaw = sumoAngleToYaw(libsumo::Person::getAngle(id));
    a.box = {c.x(), c.y(), yaw, 0.5, 0.6};
    a.speed = libsumo::Person::getSpeed(id);
    a.velocity = a.speed * Vec2(std::cos(yaw), std::sin(yaw));
    scene_.agents.push_back(std::move(a));
  }
}

void TrafficSim::readLights() {
  scene_.stop_lines.clear();
  std::map<std::string, std::string> states;
  const double s = scene_.route_progress;
  for (const auto& sig : route_.signals) {
    if (sig.s < s - 10 || sig.s > s + 150) continue;
    auto it = states.find(sig.tls);
    if (it == states.end())
      it = states.emplace(sig.tls, libsumo::TrafficLight::getRedYellowGreenState(sig.tls)).first;
    StopLine sl;
    sl.s = sig.s;
    sl.position = pointAt(route_.path.points, route_.path.s, sig.s);
    sl.state = sig.link_index >= 0 && sig.link_index < int(it->second.size())
                   ? lightFromChar(it->second[sig.link_index])
                   : LightState::none;
    scene_.stop_lines.push_back(sl);
  }
}

void TrafficSim::trackProgress() {
  const RoutePath& path = route_.path;
  const Vec2 p = scene_.ego.pose.position();
  // Search near the last match first so loops and roundabouts do not make progress jump.
  const size_t first = progress_segment_ > 3 ? progress_segment_ - 3 : 0;
  auto pr = project(path.points, path.s, p, first, std::min(path.points.size() - 1, first + 60));
  if (std::abs(pr.lateral) > 8.0) pr = project(path.points, path.s, p);
  progress_segment_ = pr.segment;
  scene_.route_progress = pr.s;
  const size_t seg = std::min(pr.segment, path.speed_limit.size() - 1);
  scene_.speed_limit = path.speed_limit[seg];
  scene_.command = commandAt(path, egoFrontProgress(), 20.0 + 2.0 * scene_.ego.speed);
  scene_.target = targetPointAt(path, scene_.route_progress);
}

double TrafficSim::egoFrontProgress() const {
  return scene_.route_progress + scene_.ego_geometry.frontOffset();
}

}  // namespace invd
