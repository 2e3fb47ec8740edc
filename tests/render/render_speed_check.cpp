// Not a test: measures six-camera frames per second and memory on a real map with ~30 agents.
// Build: cmake --build BUILD --target render_speed_check; run: render_speed_check [map] [w h] [n].
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "render/gl_context.h"
#include "render/memory.h"
#include "render/scene_renderer.h"
#include "sim/traffic/map_extraction.h"
#include "sim/world/frames.h"
#include "sim/world/polyline.h"

using namespace invd;

int main(int argc, char** argv) {
  const std::string map = argc > 1 ? argv[1] : INVD_SOURCE_DIR "/maps/arterial.net.xml";
  RenderConfig cfg;
  cfg.width = argc > 3 ? std::atoi(argv[2]) : 176;
  cfg.height = argc > 3 ? std::atoi(argv[3]) : 99;
  const int frames = argc > 4 ? std::atoi(argv[4]) : 500;
  const RoadNetwork net = RoadNetwork::load(map);
  const ExtractedMap m = extractMap(net);
  const size_t rss0 = renderMemory();
  SceneRenderer renderer(cfg);
  const auto t0 = std::chrono::steady_clock::now();
  renderer.setStaticMap(m.elements, m.drivable);
  const double static_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  // The ego 20 m along the first long car lane; agents every 15 m on car lanes within 100 m.
  const NetLane* lane = nullptr;
  for (const auto& e : net.edges())
    for (const auto& l : e.lanes)
      if (!lane && e.isNormal() && l.allows_car && l.length > 80) lane = &l;
  if (!lane) return std::fprintf(stderr, "no long car lane in %s\n", map.c_str()), 1;
  const auto s = arcLengths(lane->shape);
  Scene scene;
  const Vec2 p = pointAt(lane->shape, s, 20);
  scene.ego.pose = {p.x(), p.y(), headingAt(lane->shape, s, 20)};
  scene.ego_box = egoBox(scene.ego.pose, scene.ego_geometry);
  for (const auto& e : net.edges()) {
    if (!e.isNormal()) continue;
    for (const auto& l : e.lanes) {
      if (!l.allows_car) continue;
      const auto ls = arcLengths(l.shape);
      for (double d = 10; d < ls.back() && scene.agents.size() < 30; d += 15) {
        const Vec2 q = pointAt(l.shape, ls, d);
        if ((q - p).norm() > 100 || (q - p).norm() < 7) continue;
        Agent a;
        a.id = "veh" + std::to_string(scene.agents.size());
        const bool big = scene.agents.size() % 7 == 3;
        a.cls = big ? AgentClass::truck : AgentClass::car;
        a.height = big ? 3.2 : 1.5;
        a.box = {q.x(), q.y(), headingAt(l.shape, ls, d), big ? 8.0 : 4.5, big ? 2.5 : 1.8};
        scene.agents.push_back(a);
      }
    }
  }
  StopLine light;
  light.position = egoToWorld(scene.ego.pose, Vec2(40, 0));
  light.state = LightState::red;
  scene.stop_lines.push_back(light);

  const CameraRig rig = cfg.rig();
  std::vector<CameraImage> images;
  renderer.render(scene, rig, &images);  // warm-up: shader compilation
  const auto a = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  for (int i = 0; i < frames; ++i) {
    for (Agent& ag : scene.agents) ag.box.x += 0.05;
    renderer.render(scene, rig, &images);
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
  const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const RenderStats st = renderer.stats();
  std::printf(
      "%s\n%s, %dx%d, %zu agents: %.1f six-camera frames/s (%.2f ms wall, %.2f ms CPU)\nstatic map "
      "%zu vertices in "
      "%zu tiles, built in %.1f ms; drawn %zu vertices in %zu calls a frame\nRSS %.1f MiB (%.1f "
      "MiB before the renderer)\n",
      GlContext::instance().renderer().c_str(), map.c_str(), cfg.width, cfg.height,
      scene.agents.size(), frames / sec, 1000 * sec / frames, 1000 * cpu / frames,
      st.static_vertices, st.static_tiles, static_ms, st.last_vertices_drawn, st.last_draw_calls,
      renderMemory() / 1048576.0, rss0 / 1048576.0);
}
