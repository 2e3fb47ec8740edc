// Rollout video: each frame shows the six cameras in nuScenes layout (front-left, front,
// front-right over back-left, back, back-right), the BEV canvas to the right and a HUD line.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/world/camera_image.h"

namespace invd {

struct VideoOptions {
  int camera_scale =
      0;                // integer upscaling of the camera images; 0: the least that makes >= 320 px
  int hud_height = 28;  // pixels of HUD strip under the pictures (0: none)
  bool label_cameras = true;
  std::vector<std::string> codecs = {"avc1", "mp4v"};  // tried in order
};

// One composed frame (BGR, even width and height).
cv::Mat composeFrame(const std::vector<CameraImage>& six, const cv::Mat& bev,
                     const std::string& hud, const VideoOptions& options = {});

class RolloutVideo {
 public:
  // Creates the parent folder; the file is opened at the first frame, whose size fixes the video's
  // (later frames are resized to it). Throws std::runtime_error if no codec can write `path`.
  RolloutVideo(const std::string& path, double fps, const VideoOptions& options = {});
  ~RolloutVideo();  // closes
  RolloutVideo(const RolloutVideo&) = delete;
  RolloutVideo& operator=(const RolloutVideo&) = delete;

  void addFrame(const std::vector<CameraImage>& six, const cv::Mat& bev, const std::string& hud);
  void addFrame(const cv::Mat& composed);  // BGR
  void close();                            // finishes the file; further frames are an error

  const std::string& path() const;
  const std::string& codec() const;  // the fourcc in use ("" before the first frame)
  int frames() const;
  cv::Size frameSize() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace invd
