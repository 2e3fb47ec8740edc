// The SUMO bridge: one running libsumo simulation of a scenario. Spawns background traffic,
// pedestrians and scripted actors, runs scripted events, injects (or lets SUMO drive) the ego
// and exposes a world-frame Scene each tick. libsumo allows one of these per process.
#pragma once

#include <memory>
#include <random>
#include <string>

#include "sim/traffic/map_extraction.h"
#include "sim/traffic/route_path.h"
#include "sim/traffic/scenario.h"

namespace invd {

// How far the ego that SUMO holds may lie from the pose the loop scores, m.
constexpr double kEgoAgreement = 0.1;

// "" when the ego front SUMO holds (position, SUMO angle in degrees) lies within kEgoAgreement
// of the front of the pose the loop scores; otherwise the error naming both, at sim time t.
std::string egoAgreementError(const Vec2& sumo_front, double sumo_angle, const Pose2& loop_pose,
                              const EgoGeometry& geometry, double t);

struct TrafficOptions {
  double step = 0.1;             // s
  bool sumo_drives_ego = false;  // the sumo-expert planner
  bool scene_map = false;        // fill Scene::map (rendering, dataset)
  double agent_radius = 120;     // m around the ego within which agents enter the Scene
  double map_radius = 45;        // m around the ego for Scene::map
};

class TrafficSim {
 public:
  // Starts SUMO on the scenario's network. `spec` must have passed resolveAndCheck.
  TrafficSim(const ScenarioSpec& spec, const RoadNetwork& net, const ExtractedMap& map, int seed,
             const TrafficOptions& options);
  ~TrafficSim();
  TrafficSim(const TrafficSim&) = delete;
  TrafficSim& operator=(const TrafficSim&) = delete;

  const Scene& scene() const { return scene_; }
  const LaidOutRoute& route() const { return route_; }
  // Advances one step. With an ego pose (closed loop), SUMO's ego is moved there first, and
  // after the step the ego SUMO holds must lie within kEgoAgreement of it (std::runtime_error
  // giving both poses otherwise); without (sumo-expert), SUMO drives it. Returns false once the
  // ego has left the network.
  bool step(const EgoState* ego_next);
  // Every scripted event whose time has come: applied (when, to whom) or skipped (why).
  const std::vector<EventOutcome>& eventOutcomes() const { return outcomes_; }
  double egoFrontProgress() const;  // arc length of the ego front along the route path

 private:
  void spawnBackground(bool initial);
  void spawnPedestrian();
  void runEvents();
  // Each applies the event and returns the agent it acted on, or throws EventSkipped.
  std::string eventBrake(const EventSpec& ev);
  std::string eventCutIn(const EventSpec& ev);
  std::string eventPedestrianCrossing(const EventSpec& ev);
  void checkEgoAgreement(const EgoState& ego) const;
  void readScene();
  void readAgents();
  void readLights();
  void trackProgress();
  double uniform();  // [0, 1), identical on every platform

  const ScenarioSpec& spec_;
  const RoadNetwork& net_;
  const ExtractedMap& map_;
  TrafficOptions options_;
  LaidOutRoute route_;
  Scene scene_;
  std::mt19937_64 rng_;
  double t0_ = 0;
  double next_vehicle_time_ = 0, next_pedestrian_time_ = 0;
  size_t next_event_ = 0;
  std::vector<EventSpec> events_;
  std::vector<size_t> event_index_;  // events_[i] is spec.events[event_index_[i]]
  std::vector<EventOutcome> outcomes_;
  std::vector<std::pair<double, std::string>> resumes_;  // (time, vehicle) braked with a hold
  int spawned_ = 0;
  size_t progress_segment_ = 0;
  std::vector<std::string> spawn_edges_, walk_edges_;
};

}  // namespace invd
