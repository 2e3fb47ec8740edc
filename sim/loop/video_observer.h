// Records a closed-loop run as video: the six camera views, the BEV canvas with the plan and a
// HUD line (time, speed, command, planner latency, running infractions) every few ticks.
#pragma once

#include <memory>
#include <string>

#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "sim/loop/scenario_runner.h"

namespace invd {

class VideoObserver {
 public:
  // `every`: keep one tick in `every` (frame rate = 10 / every at 0.1 s steps).
  VideoObserver(const std::string& path, SceneRenderer& renderer, const CameraRig& rig,
                int every = 1);
  void operator()(const TickView& view);
  int frames() const { return video_.frames(); }
  const std::string& codec() const { return video_.codec(); }
  void close() { video_.close(); }

 private:
  SceneRenderer& renderer_;
  CameraRig rig_;
  RolloutVideo video_;
  int every_, tick_ = 0;
  int collisions_ = 0, off_road_ticks_ = 0, red_lights_ = 0;
  std::vector<CameraImage> images_;
};

}  // namespace invd
