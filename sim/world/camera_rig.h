// The nuScenes-like six-camera rig (ego frame) shared by the renderer and the planner: pinhole
// intrinsics, extrinsics, projection of ego-frame points to pixels, and a JSON description.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/world/types.h"

namespace invd {

// A pinhole camera on the ego. Camera frame: x right, y down, z forward (optical axis).
// Yaw is about the ego z axis (positive = left), pitch positive tilts the optical axis down.
// Pixel coordinates are continuous: (0, 0) is the top-left corner of the top-left pixel, so the
// centre of pixel (col, row) is (col + 0.5, row + 0.5).
struct Camera {
  std::string name;
  Eigen::Vector3d position{0, 0, 0};  // ego frame, metres
  double yaw = 0, pitch = 0;          // radians
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;

  Eigen::Matrix3d K() const;
  Eigen::Matrix3d rotationToEgo() const;  // columns: camera x, y, z axes in the ego frame
  Eigen::Matrix4d cameraToEgo() const;    // extrinsics: camera point -> ego point
  Eigen::Matrix4d egoToCamera() const;
};

struct CameraRig {
  std::vector<Camera> cameras;  // CAM_FRONT_LEFT, CAM_FRONT, CAM_FRONT_RIGHT, CAM_BACK_LEFT, ...

  // DESIGN.md's calibration with intrinsics scaled to the image size. Throws
  // std::invalid_argument unless 16 <= width, height <= 4096.
  static CameraRig nuscenes(int width = kDefaultWidth, int height = kDefaultHeight);
  const Camera* find(const std::string& name) const;  // nullptr if absent

  static constexpr int kDefaultWidth = 176, kDefaultHeight = 99;
};

// Throws std::invalid_argument with the offending value unless 16 <= width, height <= 4096.
void validateResolution(int width, int height);

// Projects an ego-frame point. Sets *depth (camera z) and *pixel whenever depth > 0 (either may be
// null); returns true only if the point is in front of the camera and inside the image.
bool project(const Camera& cam, const Eigen::Vector3d& p_ego, Eigen::Vector2d* pixel,
             double* depth);

// World (x east, y north, z up, ground at z = 0) -> camera frame for an ego at `ego` (rear axle).
Eigen::Matrix4d egoToWorld3(const Pose2& ego);
Eigen::Matrix4d worldToCamera(const Camera& cam, const Pose2& ego);

// {"cameras": [{"name", "width", "height", "K" (3x3 rows), "camera_to_ego" (4x4 rows)}, ...]}
std::string toJson(const CameraRig& rig);

}  // namespace invd
