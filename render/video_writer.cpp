#include "render/video_writer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace invd {
namespace {

constexpr const char* kLayout[6] = {"CAM_FRONT_LEFT", "CAM_FRONT", "CAM_FRONT_RIGHT",
                                    "CAM_BACK_LEFT",  "CAM_BACK",  "CAM_BACK_RIGHT"};

cv::Mat toBgr(const CameraImage& im) {
  if (im.width <= 0 || im.height <= 0 || im.rgb.size() != size_t(im.width) * im.height * 3)
    throw std::invalid_argument("video: camera image '" + im.camera + "' has a bad size");
  cv::Mat rgb(im.height, im.width, CV_8UC3, const_cast<uint8_t*>(im.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace

cv::Mat composeFrame(const std::vector<CameraImage>& six, const cv::Mat& bev,
                     const std::string& hud, const VideoOptions& opt) {
  if (six.empty()) throw std::invalid_argument("video: no camera images");
  const int w = six[0].width, h = six[0].height;
  const int s = opt.camera_scale > 0 ? opt.camera_scale : std::max(1, (320 + w - 1) / w);
  const int tw = w * s, th = h * s;
  const int block_w = 3 * tw, block_h = 2 * th;
  cv::Mat bev_scaled;
  if (!bev.empty()) {
    const int bw = std::max(1, int(std::lround(double(bev.cols) * block_h / bev.rows)));
    cv::resize(bev, bev_scaled, {bw, block_h}, 0, 0, cv::INTER_AREA);
  }
  int W = block_w + bev_scaled.cols, H = block_h + opt.hud_height;
  W += W % 2, H += H % 2;
  cv::Mat frame(H, W, CV_8UC3, cv::Scalar(20, 20, 20));
  for (size_t i = 0; i < six.size() && i < 6; ++i) {
    size_t slot = i;
    for (size_t k = 0; k < 6; ++k)
      if (six[i].camera == kLayout[k]) slot = k;
    cv::Mat tile;
    cv::resize(toBgr(six[i]), tile, {tw, th}, 0, 0, cv::INTER_NEAREST);
    const cv::Rect roi(int(slot % 3) * tw, int(slot / 3) * th, tw, th);
    tile.copyTo(frame(roi));
    if (opt.label_cameras)
      cv::putText(frame, six[i].camera, {roi.x + 4, roi.y + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  if (!bev_scaled.empty()) bev_scaled.copyTo(frame(cv::Rect(block_w, 0, bev_scaled.cols, block_h)));
  if (opt.hud_height > 0 && !hud.empty())
    cv::putText(frame, hud, {6, block_h + opt.hud_height - 9}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
  return frame;
}

struct RolloutVideo::Impl {
  std::string path, codec;
  double fps;
  VideoOptions options;
  cv::VideoWriter writer;
  cv::Size size;
  int frames = 0;
  bool closed = false;
};

RolloutVideo::RolloutVideo(const std::string& path, double fps, const VideoOptions& options)
    : impl_(new Impl{path, "", fps, options, {}, {}, 0, false}) {
  if (!(fps > 0)) throw std::invalid_argument("video: fps must be > 0");
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

RolloutVideo::~RolloutVideo() { close(); }

void RolloutVideo::addFrame(const std::vector<CameraImage>& six, const cv::Mat& bev,
                            const std::string& hud) {
  addFrame(composeFrame(six, bev, hud, impl_->options));
}

void RolloutVideo::addFrame(const cv::Mat& composed) {
  Impl& v = *impl_;
  if (v.closed) throw std::logic_error("video: frame added after close(): " + v.path);
  if (!v.writer.isOpened()) {
    v.size = {composed.cols + composed.cols % 2, composed.rows + composed.rows % 2};
    std::string tried;
    for (int backend : {int(cv::CAP_FFMPEG), int(cv::CAP_ANY)}) {
      for (const std::string& c : v.options.codecs) {
        if (c.size() != 4) continue;
        const int fourcc = cv::VideoWriter::fourcc(c[0], c[1], c[2], c[3]);
        if (v.writer.open(v.path, backend, fourcc, v.fps, v.size)) {
          v.codec = c;
          break;
        }
        if (backend == cv::CAP_FFMPEG) tried += (tried.empty() ? "" : ", ") + c;
      }
      if (v.writer.isOpened()) break;
    }
    if (!v.writer.isOpened())
      throw std::runtime_error("video: cannot write " + v.path + " (tried " + tried + ")");
  }
  if (composed.size() == v.size) {
    v.writer.write(composed);
  } else {
    cv::Mat resized;
    cv::resize(composed, resized, v.size, 0, 0, cv::INTER_AREA);
    v.writer.write(resized);
  }
  ++v.frames;
}

void RolloutVideo::close() {
  if (!impl_ || impl_->closed) return;
  impl_->writer.release();
  impl_->closed = true;
}

const std::string& RolloutVideo::path() const { return impl_->path; }
const std::string& RolloutVideo::codec() const { return impl_->codec; }
int RolloutVideo::frames() const { return impl_->frames; }
cv::Size RolloutVideo::frameSize() const { return impl_->size; }

}  // namespace invd
