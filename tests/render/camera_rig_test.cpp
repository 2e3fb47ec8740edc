#include "sim/world/camera_rig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/world/frames.h"

namespace invd {
namespace {

TEST(CameraRig, NuScenesOrderAndScaledIntrinsics) {
  const CameraRig rig = CameraRig::nuscenes();
  ASSERT_EQ(rig.cameras.size(), 6u);
  const char* order[] = {"CAM_FRONT_LEFT", "CAM_FRONT", "CAM_FRONT_RIGHT",
                         "CAM_BACK_LEFT",  "CAM_BACK",  "CAM_BACK_RIGHT"};
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(rig.cameras[i].name, order[i]);
  const Camera& front = *rig.find("CAM_FRONT");
  EXPECT_EQ(front.width, 176);
  EXPECT_EQ(front.height, 99);
  EXPECT_NEAR(front.fx, 1266 * 176 / 1600.0, 1e-9);
  EXPECT_NEAR(front.fy, 1266 * 99 / 900.0, 1e-9);
  EXPECT_DOUBLE_EQ(front.cx, 88);
  EXPECT_DOUBLE_EQ(front.cy, 49.5);
  EXPECT_NEAR(rig.find("CAM_BACK")->yaw, kPi, 1e-12);
}

TEST(CameraRig, StraightAheadProjectsToPrincipalPoint) {
  const CameraRig rig = CameraRig::nuscenes(1600, 900);
  const Camera& cam = *rig.find("CAM_FRONT");
  Eigen::Vector2d px;
  double depth = 0;
  ASSERT_TRUE(project(cam, cam.position + Eigen::Vector3d(20, 0, 0), &px, &depth));
  EXPECT_NEAR(px.x(), 800, 1e-9);
  EXPECT_NEAR(px.y(), 450, 1e-9);
  EXPECT_NEAR(depth, 20, 1e-9);
  // Left of the axis is left in the image, above is up.
  ASSERT_TRUE(project(cam, cam.position + Eigen::Vector3d(20, 1, 0.5), &px, &depth));
  EXPECT_NEAR(px.x(), 800 - 1266 / 20.0, 1e-9);
  EXPECT_NEAR(px.y(), 450 - 1266 * 0.5 / 20.0, 1e-9);
}

TEST(CameraRig, PointsLandInTheRightCameras) {
  const CameraRig rig = CameraRig::nuscenes();
  struct Case {
    Eigen::Vector3d p;
    const char* camera;
  };
  const Case cases[] = {{{20, 0, 1}, "CAM_FRONT"},        {{8, 12, 1}, "CAM_FRONT_LEFT"},
                        {{8, -12, 1}, "CAM_FRONT_RIGHT"}, {{-20, 0, 1}, "CAM_BACK"},
                        {{-3, 10, 1}, "CAM_BACK_LEFT"},   {{-3, -10, 1}, "CAM_BACK_RIGHT"}};
  for (const auto& c : cases) {
    EXPECT_TRUE(project(*rig.find(c.camera), c.p, nullptr, nullptr)) << c.camera;
    // A point straight ahead or behind is seen by exactly one camera.
  }
  int seeing_front = 0, seeing_back = 0;
  for (const Camera& cam : rig.cameras) {
    seeing_front += project(cam, {20, 0, 1}, nullptr, nullptr);
    seeing_back += project(cam, {-20, 0, 1}, nullptr, nullptr);
  }
  EXPECT_EQ(seeing_front, 1);
  EXPECT_EQ(seeing_back, 1);
  // Behind a camera: not visible, and no pixel.
  EXPECT_FALSE(project(*rig.find("CAM_FRONT"), {-10, 0, 1}, nullptr, nullptr));
  EXPECT_FALSE(project(*rig.find("CAM_BACK"), {20, 0, 1}, nullptr, nullptr));
}

TEST(CameraRig, ExtrinsicsAreConsistent) {
  const CameraRig rig = CameraRig::nuscenes();
  for (const Camera& cam : rig.cameras) {
    const Eigen::Matrix4d id = cam.cameraToEgo() * cam.egoToCamera();
    EXPECT_TRUE(id.isApprox(Eigen::Matrix4d::Identity(), 1e-12)) << cam.name;
    const Eigen::Vector3d z = cam.rotationToEgo().col(2);  // optical axis along the yaw
    EXPECT_NEAR(z.x(), std::cos(cam.yaw), 1e-12);
    EXPECT_NEAR(z.y(), std::sin(cam.yaw), 1e-12);
  }
  // worldToCamera agrees with egoToWorld + project.
  const Pose2 ego{1000, -2000, 0.7};
  const Camera& cam = rig.cameras[1];
  const Vec2 w = egoToWorld(ego, Vec2(15, 2));
  const Eigen::Vector4d pc = worldToCamera(cam, ego) * Eigen::Vector4d(w.x(), w.y(), 1.0, 1.0);
  const Eigen::Vector4d pe = cam.egoToCamera() * Eigen::Vector4d(15, 2, 1.0, 1.0);
  EXPECT_TRUE(pc.isApprox(pe, 1e-9));
}

TEST(CameraRig, InvalidResolutionThrows) {
  EXPECT_THROW(CameraRig::nuscenes(15, 99), std::invalid_argument);
  EXPECT_THROW(CameraRig::nuscenes(176, 5000), std::invalid_argument);
  EXPECT_THROW(CameraRig::nuscenes(0, 0), std::invalid_argument);
  try {
    CameraRig::nuscenes(8, 99);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("width 8"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(CameraRig::nuscenes(16, 16));
  EXPECT_NO_THROW(CameraRig::nuscenes(4096, 4096));
}

TEST(CameraRig, JsonHasIntrinsicsAndExtrinsics) {
  const std::string j = toJson(CameraRig::nuscenes());
  EXPECT_NE(j.find("\"CAM_BACK_RIGHT\""), std::string::npos);
  EXPECT_NE(j.find("\"K\": [[139.26"), std::string::npos) << j.substr(0, 200);
  EXPECT_NE(j.find("\"camera_to_ego\""), std::string::npos);
  EXPECT_NE(j.find("\"width\": 176"), std::string::npos);
}

}  // namespace
}  // namespace invd
