#include "tools/suite/run_one.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>

#include "sim/loop/run_result.h"
#include "sim/loop/scenario_runner.h"
#include "sim/loop/video_observer.h"
#include "sim/traffic/map_extraction.h"
#include "sim/traffic/route_path.h"
#include "tools/report/results.h"
#include "tools/report/run_trace.h"

namespace invd {
namespace fs = std::filesystem;

RenderConfig renderConfigFor(const ScenarioSpec& spec, const CameraRig& rig) {
  RenderConfig rc;
  rc.width = rc.height = 0;
  for (const Camera& c : rig.cameras) {  // the renderer checks the largest camera's size
    rc.width = std::max(rc.width, c.width);
    rc.height = std::max(rc.height, c.height);
  }
  rc.sun_elevation = spec.render.sun_elevation;
  rc.sun_azimuth = spec.render.sun_azimuth;
  rc.fog = spec.render.fog;
  rc.brightness = spec.render.brightness;
  return rc;
}

namespace {

void writeLogLine(std::ofstream& log, const Scene& s, const Plan* plan, const TickRecord& t) {
  nlohmann::json j;
  j["t"] = std::round(s.time * 1000) / 1000;
  j["ego"] = {s.ego.pose.x, s.ego.pose.y, s.ego.pose.yaw, s.ego.speed};
  j["progress"] = t.route_progress;
  j["off_road"] = t.off_road;
  j["wrong_way"] = t.wrong_way;
  j["in_corridor"] = t.in_corridor;
  nlohmann::json agents = nlohmann::json::array();
  for (const auto& a : s.agents)
    agents.push_back(
        {a.id, toString(a.cls), a.box.x, a.box.y, a.box.yaw, a.box.length, a.box.width, a.speed});
  j["agents"] = agents;
  j["command"] = toString(s.command);
  if (plan && !plan->modes.empty())
    for (const auto& p : plan->best().points) j["plan"].push_back({p.x(), p.y()});
  for (const auto& c : t.new_collisions)
    j["collisions"].push_back({c.agent_id, c.at_fault, c.kind});
  log << j.dump() << "\n";
}

}  // namespace

int runOne(const ScenarioSpec& spec, const RoadNetwork& net, Planner& planner,
           const RunOneOptions& a) {
  const int seed = a.seed >= 0 ? a.seed : spec.seed;
  const ExtractedMap map = extractMap(net);
  RunContext ctx{spec, net, map, seed, a.loop, a.video};
  const std::string stem = spec.name + "__s" + std::to_string(seed);
  const fs::path out_root =
      a.out.empty() ? fs::path("out") : fs::path(a.out).parent_path().parent_path();
  std::ofstream log;
  if (a.log) {
    fs::create_directories(out_root / "logs");
    log.open(out_root / "logs" / (stem + ".jsonl"));
  }
  std::unique_ptr<SceneRenderer> renderer;
  std::unique_ptr<VideoObserver> video;
  if (a.video || planner.needsImages()) {
    try {
      renderer = std::make_unique<SceneRenderer>(renderConfigFor(spec, a.rig));
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      return 2;
    }
    renderer->setStaticMap(map.elements, map.drivable);
    ctx.cameras = [&renderer, &a](const Scene& s) { return renderer->render(s, a.rig); };
    if (a.video)
      video = std::make_unique<VideoObserver>((out_root / "videos" / (stem + ".mp4")).string(),
                                              *renderer, a.rig, a.video_every);
  }
  const TickObserver observer = [&](const TickView& v) {
    if (log.is_open()) writeLogLine(log, v.scene, v.plan, v.record);
    if (video) (*video)(v);
  };
  const ScenarioRun run = runScenario(ctx, planner, observer);
  if (video) {
    video->close();
    spdlog::info("video: {} frames ({})", video->frames(), video->codec());
  }
  nlohmann::json result = scenarioResult(spec.name, seed, run);
  result["privileged"] = planner.privileged();
  result["classes"] = scenarioClasses(spec, net);
  if (!a.out.empty() && !run.record.ticks.empty()) {  // before the result, which says "done"
    try {
      const Polyline route =
          layOutRoute(net, spec.ego.route.edges, spec.ego.depart_lane).path.points;
      writeTraceFiles(out_root.empty() ? "." : out_root.string(), stem, run.record, map.drivable,
                      map.elements, route);
    } catch (const std::exception& e) {
      spdlog::warn("trace: {}", e.what());
    }
  }
  if (!a.out.empty()) {
    if (fs::path(a.out).has_parent_path()) fs::create_directories(fs::path(a.out).parent_path());
    writeFileAtomically(a.out, result.dump(2) + "\n");
  } else {
    std::printf("%s\n", result.dump(2).c_str());
  }
  if (run.status != "ok") spdlog::error("{}: {}", spec.name, run.error);
  return run.status == "ok" ? 0 : 1;
}

}  // namespace invd
