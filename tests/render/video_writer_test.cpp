#include "render/video_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace invd {
namespace {

std::vector<CameraImage> solidCameras(uint8_t r, uint8_t g, uint8_t b, int w = 176, int h = 99) {
  const char* names[] = {"CAM_FRONT_LEFT", "CAM_FRONT", "CAM_FRONT_RIGHT",
                         "CAM_BACK_LEFT",  "CAM_BACK",  "CAM_BACK_RIGHT"};
  std::vector<CameraImage> out;
  for (const char* n : names) {
    CameraImage im{n, w, h, {}};
    for (int i = 0; i < w * h; ++i) im.rgb.insert(im.rgb.end(), {r, g, b});
    out.push_back(im);
  }
  return out;
}

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "invd_render_test";
  return (dir / name).string();
}

TEST(ComposeFrame, NuScenesLayoutBevRightEvenSize) {
  auto six = solidCameras(0, 0, 0, 175, 99);  // odd sizes
  six[1].rgb.assign(six[1].rgb.size(), 255);  // CAM_FRONT white: top middle
  for (size_t i = 0; i < six[4].rgb.size(); i += 3)
    six[4].rgb[i] = 255;  // CAM_BACK red: bottom middle
  const cv::Mat bev(480, 240, CV_8UC3, cv::Scalar(0, 255, 0));
  VideoOptions opt;
  opt.label_cameras = false;
  const cv::Mat f = composeFrame(six, bev, "hud", opt);
  EXPECT_EQ(f.cols % 2, 0);
  EXPECT_EQ(f.rows % 2, 0);
  const int tw = 175 * 2, th = 99 * 2;  // auto scale: 2x makes >= 320 px
  EXPECT_EQ(f.at<cv::Vec3b>(th / 2, tw + tw / 2), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(f.at<cv::Vec3b>(th + th / 2, tw + tw / 2), cv::Vec3b(0, 0, 255));  // BGR red
  EXPECT_EQ(f.at<cv::Vec3b>(th, 3 * tw + 10), cv::Vec3b(0, 255, 0));           // BEV to the right
  EXPECT_EQ(f.rows, 2 * th + opt.hud_height);
}

TEST(RolloutVideo, WritesFramesThatReadBack) {
  const std::string path = tempPath("rollout.mp4");
  std::filesystem::remove(path);
  const cv::Mat bev(480, 240, CV_8UC3, cv::Scalar(40, 160, 220));
  {
    RolloutVideo video(path, 10);
    for (int i = 0; i < 12; ++i)
      video.addFrame(solidCameras(200, 60, 30), bev, "t=" + std::to_string(i));
    EXPECT_EQ(video.frames(), 12);
    EXPECT_TRUE(video.codec() == "avc1" || video.codec() == "mp4v") << video.codec();
    std::cout << "codec " << video.codec() << ", frame " << video.frameSize() << "\n";
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  cv::VideoCapture cap(path);
  ASSERT_TRUE(cap.isOpened());
  int n = 0;
  cv::Mat frame, last;
  while (cap.read(frame)) {
    ++n;
    last = frame.clone();
  }
  EXPECT_NEAR(n, 12, 1);
  ASSERT_FALSE(last.empty());
  // Mean colour of the middle of CAM_FRONT (BGR 30, 60, 200) and of the BEV.
  const cv::Scalar cam = cv::mean(last(cv::Rect(400, 40, 250, 100)));
  EXPECT_NEAR(cam[0], 30, 12);
  EXPECT_NEAR(cam[1], 60, 12);
  EXPECT_NEAR(cam[2], 200, 12);
  const cv::Scalar b = cv::mean(last(cv::Rect(3 * 352 + 40, 100, 100, 200)));
  EXPECT_NEAR(b[0], 40, 12);
  EXPECT_NEAR(b[1], 160, 12);
  EXPECT_NEAR(b[2], 220, 12);
}

TEST(RolloutVideo, UnwritablePathThrows) {
  RolloutVideo video("/proc/invd_no_such_dir_x.mp4", 10);
  EXPECT_THROW(video.addFrame(solidCameras(1, 2, 3), cv::Mat(), ""), std::runtime_error);
}

}  // namespace
}  // namespace invd
