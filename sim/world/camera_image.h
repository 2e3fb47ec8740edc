// One rendered camera view: what the renderer produces and an image planner reads.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace invd {

struct CameraImage {
  std::string camera;  // CAM_FRONT, ...
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // height * width * 3, row-major
};

// Per-pixel depth along a camera's optical axis (metres, camera z forward), rows top first as in
// CameraImage; 0 where nothing was drawn nearer than the far plane (the sky).
struct CameraDepth {
  std::string camera;
  int width = 0, height = 0;
  std::vector<float> metres;  // height * width, row-major
};

}  // namespace invd
