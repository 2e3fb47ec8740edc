#include "sim/loop/video_observer.h"

#include <cstdio>

#include "render/bev_canvas.h"

namespace invd {

VideoObserver::VideoObserver(const std::string& path, SceneRenderer& renderer, const CameraRig& rig,
                             int every)
    : renderer_(renderer),
      rig_(rig),
      video_(path, 10.0 / std::max(1, every)),
      every_(std::max(1, every)) {}

void VideoObserver::operator()(const TickView& v) {
  const TickRecord& r = v.record;
  collisions_ += int(r.new_collisions.size());
  off_road_ticks_ += r.off_road;
  red_lights_ += r.red_light_crossed;
  if (tick_++ % every_ != 0) return;
  renderer_.render(v.scene, rig_, &images_);
  BevMarks marks;
  marks.collision = !r.new_collisions.empty();
  marks.off_road = r.off_road;
  marks.red_light = r.red_light_crossed;
  const cv::Mat bev = drawBev(v.scene, v.plan, BevStyle{}, marks, v.plan_pose);
  char hud[256];
  std::snprintf(hud, sizeof hud,
                "t %5.1f s  v %5.1f km/h  cmd %-8s  planner %6.1f ms  collisions %d  "
                "off-road %.1f s  red lights %d",
                v.scene.time, v.scene.ego.speed * 3.6, toString(v.scene.command), v.plan_ms,
                collisions_, off_road_ticks_ * 0.1, red_lights_);
  video_.addFrame(images_, bev, hud);
}

}  // namespace invd
