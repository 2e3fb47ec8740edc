#include "planner/invdriver/train/batch.h"

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "planner/bev_raster.h"
#include "planner/invdriver/model/perception_noise.h"
#include "sim/world/polyline.h"
#include "sim/world/route_ahead.h"

namespace invd {
namespace {

torch::Tensor points2(const std::vector<Vec2>& pts) {
  auto t = torch::empty({int64_t(pts.size()), 2});
  auto a = t.accessor<float, 2>();
  for (size_t i = 0; i < pts.size(); ++i) {
    a[int64_t(i)][0] = float(pts[i].x());
    a[int64_t(i)][1] = float(pts[i].y());
  }
  return t;
}

double minDistance(const std::vector<Vec2>& pts) {
  double d = 1e18;
  for (const auto& p : pts) d = std::min(d, p.norm());
  return d;
}

// Indices of the first `keep` items by ascending key, ties in original order.
std::vector<size_t> nearest(const std::vector<double>& key, size_t keep) {
  std::vector<size_t> idx(key.size());
  std::iota(idx.begin(), idx.end(), size_t(0));
  std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
  if (idx.size() > keep) idx.resize(keep);
  return idx;
}

}  // namespace

SampleTargets makeTargets(const DatasetSample& s, const InvDriverConfig& cfg) {
  SampleTargets t;
  const int64_t mp = cfg.map_points, np = cfg.motion_points, kp = cfg.plan_points;

  // Map elements.
  std::vector<double> map_key;
  for (const auto& m : s.map) map_key.push_back(m.points.empty() ? 1e18 : minDistance(m.points));
  std::vector<size_t> map_idx;
  for (size_t i : nearest(map_key, size_t(cfg.map_instances)))
    if (s.map[i].points.size() >= 2) map_idx.push_back(i);
  const int64_t nm = int64_t(map_idx.size());
  t.map_labels = torch::empty({nm}, torch::kLong);
  t.map_points = torch::empty({nm, mp, 2});
  t.map_closed = torch::empty({nm}, torch::kBool);
  for (int64_t k = 0; k < nm; ++k) {
    const SampleMapElement& m = s.map[map_idx[size_t(k)]];
    Polyline pts = m.points;
    if (int64_t(pts.size()) != mp)
      pts = m.closed ? resampleClosed(pts, size_t(mp)) : resample(pts, size_t(mp));
    t.map_labels[k] = int64_t(m.cls);
    t.map_points[k] = points2(pts);
    t.map_closed[k] = m.closed;
  }

  // Agents, nearest first.
  std::vector<double> agent_key;
  for (const auto& a : s.agents) agent_key.push_back(a.box.centre().norm());
  const auto agent_idx = nearest(agent_key, size_t(cfg.agent_queries));
  const int64_t na = int64_t(agent_idx.size());
  t.agent_labels = torch::empty({na}, torch::kLong);
  t.agent_boxes = torch::empty({na, 5});
  t.agent_velocity = torch::empty({na, 2});
  t.agent_future = torch::zeros({na, np, 2});
  t.agent_future_valid = torch::zeros({na, np}, torch::kBool);
  {
    auto box = t.agent_boxes.accessor<float, 2>();
    auto vel = t.agent_velocity.accessor<float, 2>();
    auto fut = t.agent_future.accessor<float, 3>();
    auto fv = t.agent_future_valid.accessor<bool, 2>();
    for (int64_t k = 0; k < na; ++k) {
      const SampleAgent& a = s.agents[agent_idx[size_t(k)]];
      t.agent_labels[k] = int64_t(a.cls);
      box[k][0] = float(a.box.x);
      box[k][1] = float(a.box.y);
      box[k][2] = float(a.box.length);
      box[k][3] = float(a.box.width);
      box[k][4] = float(a.box.yaw);
      vel[k][0] = float(a.velocity.x());
      vel[k][1] = float(a.velocity.y());
      const int64_t n = std::min<int64_t>(np, int64_t(a.future.size()));
      for (int64_t j = 0; j < n; ++j) {
        const bool ok = size_t(j) < a.future_valid.size() && a.future_valid[size_t(j)] != 0;
        fv[k][j] = ok;
        if (!ok) continue;
        fut[k][j][0] = float(a.future[size_t(j)].x() - a.box.x);
        fut[k][j][1] = float(a.future[size_t(j)].y() - a.box.y);
      }
    }
  }

  // Ego future.
  t.ego_future = torch::zeros({kp, 2});
  t.ego_future_valid = torch::zeros({kp}, torch::kBool);
  const int64_t ne = std::min<int64_t>(kp, int64_t(s.ego_future.size()));
  for (int64_t j = 0; j < ne; ++j) {
    const bool ok = size_t(j) < s.ego_future_valid.size() && s.ego_future_valid[size_t(j)] != 0;
    t.ego_future_valid[j] = ok;
    if (!ok) continue;
    t.ego_future[j][0] = float(s.ego_future[size_t(j)].x());
    t.ego_future[j][1] = float(s.ego_future[size_t(j)].y());
  }
  t.command = int64_t(s.command);
  return t;
}

namespace {

// (3, 256): each byte's normalised value per channel, (byte / 255 - mean) / std, computed by the
// operations that once ran on every pixel (OpenCV's scaling, then LibTorch's subtract and
// divide), so that a lookup gives the same floats. Immutable once built.
const torch::Tensor& normalisedBytes() {
  static const torch::Tensor table = [] {
    cv::Mat bytes(1, 256, CV_8UC3);
    for (int v = 0; v < 256; ++v) bytes.at<cv::Vec3b>(0, v) = cv::Vec3b::all(uint8_t(v));
    cv::Mat f;
    bytes.convertTo(f, CV_32FC3, 1.0 / 255.0);
    const auto hwc = torch::from_blob(f.data, {256, 3}, torch::kFloat);
    const auto mean = torch::tensor({kImageMean[0], kImageMean[1], kImageMean[2]});
    const auto stdv = torch::tensor({kImageStd[0], kImageStd[1], kImageStd[2]});
    return ((hwc - mean) / stdv).t().contiguous();
  }();
  return table;
}

}  // namespace

torch::Tensor imageTensor(const CameraImage& im, int64_t w, int64_t h) {
  cv::Mat rgb(im.height, im.width, CV_8UC3, const_cast<uint8_t*>(im.rgb.data()));
  cv::Mat sized = rgb;
  if (im.width != w || im.height != h)
    cv::resize(rgb, sized, cv::Size(int(w), int(h)), 0, 0,
               (w < im.width && h < im.height) ? cv::INTER_AREA : cv::INTER_LINEAR);
  if (!sized.isContinuous()) sized = sized.clone();
  // One pass from the interleaved bytes to the (3, H, W) planes through the byte table.
  auto chw = torch::empty({3, h, w}, torch::kFloat);
  const float* table = normalisedBytes().data_ptr<float>();
  const uint8_t* src = sized.ptr<uint8_t>();
  float* dst = chw.data_ptr<float>();
  const int64_t pixels = h * w;
  for (int64_t c = 0; c < 3; ++c) {
    const float* lut = table + c * 256;
    float* plane = dst + c * pixels;
    for (int64_t i = 0; i < pixels; ++i) plane[i] = lut[src[3 * i + c]];
  }
  return chw;  // (3, H, W)
}

std::pair<torch::Tensor, torch::Tensor> cameraMatrices(const double* K, const double* camera_to_ego,
                                                       double image_w, double image_h,
                                                       const InvDriverConfig& cfg) {
  // The pixel grid's origin is the top-left corner, so cx, cy scale like fx, fy.
  const double sx = double(cfg.image_width) / image_w, sy = double(cfg.image_height) / image_h;
  auto k = torch::zeros({3, 3});
  auto e = torch::zeros({4, 4});
  auto ka = k.accessor<float, 2>();
  auto ea = e.accessor<float, 2>();
  for (int q = 0; q < 3; ++q) {
    ka[0][q] = float(K[q] * sx);
    ka[1][q] = float(K[3 + q] * sy);
    ka[2][q] = float(K[6 + q]);
  }
  Eigen::Matrix4d c2e;
  for (int r = 0; r < 4; ++r)
    for (int q = 0; q < 4; ++q) c2e(r, q) = camera_to_ego[4 * r + q];
  const Eigen::Matrix4d e2c = c2e.inverse();
  for (int r = 0; r < 4; ++r)
    for (int q = 0; q < 4; ++q) ea[r][q] = float(e2c(r, q));
  return {k, e};
}

CameraTensors cameraTensors(const Shard& shard, const DatasetSample& sample,
                            const InvDriverConfig& cfg) {
  const int64_t c = cfg.num_cameras, h = cfg.image_height, w = cfg.image_width;
  if (int64_t(shard.rig.size()) != c || int64_t(sample.jpeg.size()) != c)
    throw ShardError("shard of " + shard.scenario + " has " + std::to_string(shard.rig.size()) +
                     " cameras and " + std::to_string(sample.jpeg.size()) +
                     " images per sample; the model expects " + std::to_string(c));
  const auto images = decodeImages(shard, sample);
  CameraTensors out;
  out.images = torch::empty({c, 3, h, w});
  out.intrinsics = torch::zeros({c, 3, 3});
  out.extrinsics = torch::zeros({c, 4, 4});
  for (int64_t i = 0; i < c; ++i) {
    const CameraImage& im = images[size_t(i)];
    const ShardCamera& cam = shard.rig[size_t(i)];
    out.images[i] = imageTensor(im, w, h);
    const auto [k, e] =
        cameraMatrices(cam.K.data(), cam.camera_to_ego.data(), cam.width > 0 ? cam.width : im.width,
                       cam.height > 0 ? cam.height : im.height, cfg);
    out.intrinsics[i] = k;
    out.extrinsics[i] = e;
  }
  return out;
}

torch::Tensor routeTensor(const std::vector<Vec2>& route, const std::string& where) {
  if (route.size() != size_t(kRouteAheadPoints))
    throw ShardError(where + ": the model reads the route ahead (route_points), which has " +
                     std::to_string(route.size()) + " of " + std::to_string(kRouteAheadPoints) +
                     " points here; samples recorded before shard version 4 have none");
  std::vector<float> xy;
  for (const Vec2& p : route) xy.insert(xy.end(), {float(p.x()), float(p.y())});
  return torch::tensor(xy).view({kRouteAheadPoints, 2});
}

ModelInput observationInput(const Observation& obs, const CameraRig& rig,
                            const InvDriverConfig& cfg) {
  const int64_t c = int64_t(rig.cameras.size());
  ModelInput in;
  in.images = torch::empty({1, c, 3, cfg.image_height, cfg.image_width});
  in.intrinsics = torch::zeros({1, c, 3, 3});
  in.extrinsics = torch::zeros({1, c, 4, 4});
  for (int64_t i = 0; i < c; ++i) {
    const Camera& cam = rig.cameras[size_t(i)];
    const CameraImage* img = nullptr;
    for (const auto& im : obs.images)
      if (im.camera == cam.name) img = &im;
    if (!img && obs.images.size() == rig.cameras.size() && obs.images[size_t(i)].camera.empty())
      img = &obs.images[size_t(i)];  // unnamed images: rig order
    if (!img) throw std::invalid_argument("InvDriverPlanner: no image for camera " + cam.name);
    if (img->width != cam.width || img->height != cam.height ||
        img->rgb.size() != size_t(img->width) * size_t(img->height) * 3)
      throw std::invalid_argument("InvDriverPlanner: image " + cam.name + " is " +
                                  std::to_string(img->width) + "x" + std::to_string(img->height) +
                                  ", the rig says " + std::to_string(cam.width) + "x" +
                                  std::to_string(cam.height));
    in.images[0][i] = imageTensor(*img, cfg.image_width, cfg.image_height);
    const Eigen::Matrix3d K = cam.K();
    const Eigen::Matrix4d T = cam.cameraToEgo();
    double k[9], t[16];
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) k[3 * r + q] = K(r, q);
    for (int r = 0; r < 4; ++r)
      for (int q = 0; q < 4; ++q) t[4 * r + q] = T(r, q);
    const auto [km, em] = cameraMatrices(k, t, cam.width, cam.height, cfg);
    in.intrinsics[0][i] = km;
    in.extrinsics[0][i] = em;
  }
  in.ego_status =
      torch::tensor({float(obs.speed), float(obs.accel), float(obs.yaw_rate)}).view({1, 3});
  in.command = torch::full({1}, int64_t(obs.command), torch::kLong);
  in.target = torch::tensor({float(obs.target.x()), float(obs.target.y())}).view({1, 2});
  if (cfg.route_points) in.route = routeTensor(obs.route, "the observation").unsqueeze(0);
  return in;
}

GroundTruthScene groundTruthScene(const std::vector<SampleTargets>& perceived,
                                  const InvDriverConfig& cfg) {
  // Slots for the batch's largest scene (at least one), at most the config's M_I and N_O: the
  // scenes here hold a few agents and map elements, and empty slots cost as much as full ones.
  const int64_t n = int64_t(perceived.size());
  int64_t mi = 1, na = 1;
  for (const SampleTargets& t : perceived) {
    mi = std::max<int64_t>(mi, t.map_labels.numel());
    na = std::max<int64_t>(na, t.agent_labels.numel());
  }
  mi = std::min<int64_t>(mi, cfg.map_instances);
  na = std::min<int64_t>(na, cfg.agent_queries);
  GroundTruthScene g;
  g.map_points = torch::zeros({n, mi, cfg.map_points, 2});
  g.map_labels = torch::full({n, mi}, int64_t(-1), torch::kLong);
  g.agent_boxes = torch::zeros({n, na, 8});
  g.agent_labels = torch::full({n, na}, int64_t(-1), torch::kLong);
  for (int64_t i = 0; i < n; ++i) {
    const SampleTargets& t = perceived[size_t(i)];
    const int64_t nm = std::min<int64_t>(mi, t.map_labels.numel());
    if (nm > 0) {
      g.map_points[i].narrow(0, 0, nm).copy_(t.map_points.narrow(0, 0, nm));
      g.map_labels[i].narrow(0, 0, nm).copy_(t.map_labels.narrow(0, 0, nm));
    }
    const int64_t k = std::min<int64_t>(na, t.agent_labels.numel());
    if (k > 0) {
      g.agent_boxes[i].narrow(0, 0, k).copy_(
          encodeBoxes(t.agent_boxes.narrow(0, 0, k), t.agent_velocity.narrow(0, 0, k)));
      g.agent_labels[i].narrow(0, 0, k).copy_(t.agent_labels.narrow(0, 0, k));
    }
  }
  return g;
}

namespace {

// The targets with the perceived scene's agents (ground-truth perception under noise).
SampleTargets withPerceivedAgents(SampleTargets t, const SampleTargets& perceived) {
  t.agent_labels = perceived.agent_labels;
  t.agent_boxes = perceived.agent_boxes;
  t.agent_velocity = perceived.agent_velocity;
  t.agent_future = perceived.agent_future;
  t.agent_future_valid = perceived.agent_future_valid;
  return t;
}

}  // namespace

ModelInput groundTruthInput(const DatasetSample& scene, const InvDriverConfig& cfg,
                            uint64_t noise_key) {
  ModelInput in;
  in.ego_status =
      torch::tensor({float(scene.speed), float(scene.accel), float(scene.yaw_rate)}).view({1, 3});
  in.command = torch::full({1}, int64_t(scene.command), torch::kLong);
  in.target = torch::tensor({float(scene.target.x()), float(scene.target.y())}).view({1, 2});
  if (cfg.route_points) in.route = routeTensor(scene.route, "the scene").unsqueeze(0);
  in.gt = groundTruthScene({makeTargets(perceiveWithNoise(scene, cfg.noise, noise_key), cfg)}, cfg);
  return in;
}

torch::Tensor depthTargets(const Shard& shard, const DatasetSample& s, const InvDriverConfig& cfg) {
  const auto cells = [](int64_t pixels) { return (pixels + 7) / 8; };
  const int64_t w = cells(cfg.image_width), h = cells(cfg.image_height);
  const std::string where = "shard " + shard.scenario + " seed " + std::to_string(shard.seed) +
                            " at " + std::to_string(s.time) + " s";
  if (s.depth_cm.empty())
    throw ShardError(where +
                     ": the depth head trains on depth (loss.depth), which this sample "
                     "does not carry (record it again: shard version 3 or later)");
  if (int64_t(s.depth_cm.size()) != cfg.num_cameras || s.depth_w != w || s.depth_h != h)
    throw ShardError(where + ": depth of " + std::to_string(s.depth_cm.size()) + " cameras at " +
                     std::to_string(s.depth_w) + " x " + std::to_string(s.depth_h) +
                     " cells; the model's stride-8 grid is " + std::to_string(cfg.num_cameras) +
                     " x " + std::to_string(w) + " x " + std::to_string(h));
  auto out = torch::empty({cfg.num_cameras, h, w});
  auto* dst = out.data_ptr<float>();
  for (const auto& cam : s.depth_cm)
    for (uint16_t cm : cam) *dst++ = float(cm) * 0.01f;
  return out;
}

BevGrid modelBevGrid(const InvDriverConfig& cfg) {
  BevGrid g;
  g.width = cfg.bev_size_x;
  g.height = cfg.bev_size_y;
  g.x_min = cfg.range_x_min;
  g.x_max = cfg.range_x_max;
  g.y_min = cfg.range_y_min;
  g.y_max = cfg.range_y_max;
  return g;
}

void addBevTargets(const DatasetSample& s, const InvDriverConfig& cfg, SampleTargets* t) {
  const BevGrid g = modelBevGrid(cfg);
  const BevRaster r = rasterize(s, g);
  const int64_t h = g.height, w = g.width;
  t->bev_rasters = torch::empty({kBevRasterChannels, h, w});
  t->bev_known = torch::empty({kBevRasterChannels}, torch::kBool);
  for (int c = 0; c < kBevRasterChannels; ++c) {
    const auto& cells = r.cells[size_t(c)];
    t->bev_rasters[c].copy_(
        torch::from_blob(const_cast<uint8_t*>(cells.data()), {h, w}, torch::kUInt8));
    t->bev_known[c] = r.known[size_t(c)];
  }
  t->bev_heatmap =
      torch::from_blob(const_cast<float*>(r.heatmap.data()), {1, h, w}, torch::kFloat).clone();
  t->bev_boxes =
      torch::from_blob(const_cast<float*>(r.boxes.data()), {h, w, kBevBoxCode}, torch::kFloat)
          .permute({2, 0, 1})
          .contiguous();
  t->bev_peaks = torch::from_blob(const_cast<uint8_t*>(r.peaks.data()), {h, w}, torch::kUInt8)
                     .to(torch::kBool);
}

Batch makeBatch(const std::vector<SampleRef>& samples, const InvDriverConfig& cfg,
                bool with_images) {
  Batch b;
  const int64_t n = int64_t(samples.size());
  std::vector<SampleTargets> perceived;
  const bool gt = groundTruthPerception(cfg);
  b.input.ego_status = torch::empty({n, 3});
  b.input.command = torch::empty({n}, torch::kLong);
  b.input.target = torch::empty({n, 2});
  if (cfg.route_points) b.input.route = torch::empty({n, kRouteAheadPoints, 2});
  for (int64_t i = 0; i < n; ++i) {
    const Shard& shard = *samples[size_t(i)].first;
    const DatasetSample& s = *samples[size_t(i)].second;
    b.input.ego_status[i][0] = s.speed;
    b.input.ego_status[i][1] = s.accel;
    b.input.ego_status[i][2] = s.yaw_rate;
    b.input.command[i] = int64_t(s.command);
    b.input.target[i][0] = s.target.x();
    b.input.target[i][1] = s.target.y();
    if (cfg.route_points)
      b.input.route[i] =
          routeTensor(s.route, "shard " + shard.scenario + " seed " + std::to_string(shard.seed) +
                                   " at " + std::to_string(s.time) + " s");
    b.targets.push_back(makeTargets(s, cfg));
    if (with_images && cfg.loss.depth > 0) b.targets.back().depth = depthTargets(shard, s, cfg);
    if (cfg.bev_heads) addBevTargets(s, cfg, &b.targets.back());
    if (gt) {
      if (!anyNoise(cfg.noise)) {
        perceived.push_back(b.targets.back());
      } else {
        perceived.push_back(makeTargets(
            perceiveWithNoise(s, cfg.noise, noiseKey(shard.scenario, shard.seed, s.time)), cfg));
        b.targets.back() = withPerceivedAgents(b.targets.back(), perceived.back());
      }
    }
  }
  if (gt) b.input.gt = groundTruthScene(perceived, cfg);
  if (with_images && n > 0) addCameraInputs(samples, cfg, &b.input);
  return b;
}

void addCameraInputs(const std::vector<SampleRef>& samples, const InvDriverConfig& cfg,
                     ModelInput* input) {
  std::vector<torch::Tensor> images, intr, extr;
  for (const auto& [shard, sample] : samples) {
    CameraTensors cams = cameraTensors(*shard, *sample, cfg);
    images.push_back(cams.images);
    intr.push_back(cams.intrinsics);
    extr.push_back(cams.extrinsics);
  }
  input->images = torch::stack(images);
  input->intrinsics = torch::stack(intr);
  input->extrinsics = torch::stack(extr);
}

}  // namespace invd
