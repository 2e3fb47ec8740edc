// One preprocessing: the same scene gives the same model input through the training path (a
// recorded sample, JPEG in a shard) and the inference path (an Observation), JPEG aside.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <random>

#include "planner/invdriver/train/batch.h"

namespace invd {
namespace {

// Six images with structure (gradients and a little noise) at the rig's size.
std::vector<CameraImage> views(const CameraRig& rig, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(0, 3);  // mild: JPEG blurs strong pixel noise
  std::vector<CameraImage> out;
  for (const Camera& cam : rig.cameras) {
    CameraImage im{cam.name, cam.width, cam.height, {}};
    for (int y = 0; y < cam.height; ++y)
      for (int x = 0; x < cam.width; ++x) {
        im.rgb.push_back(uint8_t((x * 255) / cam.width));
        im.rgb.push_back(uint8_t((y * 200) / cam.height + noise(rng)));
        im.rgb.push_back(uint8_t(90 + noise(rng)));
      }
    out.push_back(std::move(im));
  }
  return out;
}

// What the dataset recorder writes for this rig and these images.
Shard shardOf(const CameraRig& rig, const std::vector<CameraImage>& images, int quality) {
  Shard shard;
  shard.scenario = "preprocess";
  for (const Camera& c : rig.cameras) {
    ShardCamera sc{c.name, c.width, c.height, {}, {}};
    const Eigen::Matrix3d K = c.K();
    const Eigen::Matrix4d T = c.cameraToEgo();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) sc.K[size_t(r * 3 + k)] = K(r, k);
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) sc.camera_to_ego[size_t(r * 4 + k)] = T(r, k);
    shard.rig.push_back(sc);
  }
  DatasetSample s;
  s.speed = 7.5;
  s.accel = -0.4;
  s.yaw_rate = 0.05;
  s.command = Command::left;
  s.target = {28.5, -6.25};
  for (const auto& im : images) s.jpeg.push_back(encodeJpeg(im, quality));
  shard.samples.push_back(s);
  return shard;
}

void expectSameInput(int width, int height) {
  SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
  const InvDriverConfig cfg;  // 176 x 99 model input
  const CameraRig rig = CameraRig::nuscenes(width, height);
  const auto images = views(rig, 3);
  const Shard shard = shardOf(rig, images, 100);
  const Batch train = makeBatch({{&shard, &shard.samples[0]}}, cfg);

  Observation obs;
  obs.speed = 7.5;
  obs.accel = -0.4;
  obs.yaw_rate = 0.05;
  obs.command = Command::left;
  obs.target = {28.5, -6.25};
  obs.images = images;
  const ModelInput live = observationInput(obs, rig, cfg);

  EXPECT_TRUE(torch::allclose(train.input.intrinsics, live.intrinsics, 1e-5, 1e-4));
  EXPECT_TRUE(torch::allclose(train.input.extrinsics, live.extrinsics, 1e-5, 1e-5));
  EXPECT_TRUE(torch::equal(train.input.ego_status, live.ego_status));
  EXPECT_TRUE(torch::equal(train.input.command, live.command));
  EXPECT_TRUE(torch::equal(train.input.target, live.target));
  ASSERT_EQ(train.input.images.sizes(), live.images.sizes());
  // JPEG at quality 100 moves pixels by a few levels (one level is 0.017 after normalising).
  const double mean_diff = (train.input.images - live.images).abs().mean().item<double>();
  EXPECT_LT(mean_diff, 0.05);
  // The decoded JPEG pixels through the inference path: exactly the training tensor.
  Observation decoded = obs;
  decoded.images = decodeImages(shard, shard.samples[0]);
  for (size_t i = 0; i < decoded.images.size(); ++i) decoded.images[i].camera = images[i].camera;
  EXPECT_TRUE(torch::equal(train.input.images, observationInput(decoded, rig, cfg).images));
}

TEST(Preprocess, TrainingAndInferenceBuildTheSameInput) {
  expectSameInput(176, 99);   // the model's own size: no resize
  expectSameInput(352, 198);  // shrunk to it
}

TEST(Preprocess, ImagesAreImageNetNormalised) {
  CameraImage grey{"CAM_FRONT", 4, 2, std::vector<uint8_t>(4 * 2 * 3, 124)};  // 0.486
  const auto t = imageTensor(grey, 4, 2);
  ASSERT_EQ(t.sizes(), (std::vector<int64_t>{3, 2, 4}));
  EXPECT_NEAR(t[0][0][0].item<double>(), (124 / 255.0 - 0.485) / 0.229, 1e-5);
  EXPECT_NEAR(t[2][1][3].item<double>(), (124 / 255.0 - 0.406) / 0.225, 1e-5);
}

TEST(Preprocess, EveryByteGivesThePerPixelArithmeticsFloat) {
  // A random image at the model's size: the table lookup gives, bit for bit, what scaling every
  // byte by 1/255 in float, subtracting the mean and dividing by the deviation gives.
  const int w = 176, h = 99;
  torch::manual_seed(31);
  const auto bytes = torch::randint(0, 256, {h, w, 3}, torch::kUInt8);
  CameraImage im{
      "CAM_FRONT", w, h,
      std::vector<uint8_t>(bytes.data_ptr<uint8_t>(), bytes.data_ptr<uint8_t>() + h * w * 3)};
  const auto mean = torch::tensor({kImageMean[0], kImageMean[1], kImageMean[2]});
  const auto stdv = torch::tensor({kImageStd[0], kImageStd[1], kImageStd[2]});
  const auto want = ((bytes.to(torch::kFloat) * (1.0 / 255.0) - mean) / stdv).permute({2, 0, 1});
  const auto got = imageTensor(im, w, h);
  EXPECT_TRUE(torch::equal(got, want.contiguous())) << (got - want).abs().max().item<double>();
  EXPECT_EQ(got[1][98][175].item<float>(), want[1][98][175].item<float>());
}

}  // namespace
}  // namespace invd
