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

}  // namespace invd
