#include "sim/world/camera_rig.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/world/frames.h"

namespace invd {
namespace {

struct CalibratedCamera {
  const char* name;
  double x, y, z, yaw_deg, fx;  // fx at 1600 px wide
};

// DESIGN.md "Camera rig", in nuScenes layout order.
constexpr CalibratedCamera kNuScenes[] = {
    {"CAM_FRONT_LEFT", 1.52, 0.50, 1.51, 55, 1273},
    {"CAM_FRONT", 1.70, 0.02, 1.51, 0, 1266},
    {"CAM_FRONT_RIGHT", 1.55, -0.49, 1.50, -56, 1261},
    {"CAM_BACK_LEFT", 1.04, 0.49, 1.59, 109, 1257},
    {"CAM_BACK", 0.03, 0.00, 1.58, 180, 809},
    {"CAM_BACK_RIGHT", 1.02, -0.48, 1.56, -111, 1260},
};

void writeMatrix(std::ostringstream& out, const Eigen::MatrixXd& m) {
  out << "[";
  for (int r = 0; r < m.rows(); ++r) {
    out << (r ? ", [" : "[");
    for (int c = 0; c < m.cols(); ++c) out << (c ? ", " : "") << m(r, c);
    out << "]";
  }
  out << "]";
}

}  // namespace

Eigen::Matrix3d Camera::K() const {
  Eigen::Matrix3d k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

Eigen::Matrix3d Camera::rotationToEgo() const {
  const double cy_ = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  const Eigen::Vector3d z(cy_ * cp, sy * cp, -sp);  // forward
  const Eigen::Vector3d x(sy, -cy_, 0);             // right
  const Eigen::Vector3d y = z.cross(x);             // down
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

Eigen::Matrix4d Camera::cameraToEgo() const {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = rotationToEgo();
  t.topRightCorner<3, 1>() = position;
  return t;
}

Eigen::Matrix4d Camera::egoToCamera() const {
  const Eigen::Matrix3d rt = rotationToEgo().transpose();
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = rt;
  t.topRightCorner<3, 1>() = -rt * position;
  return t;
}

void validateResolution(int width, int height) {
  auto check = [](const char* what, int v) {
    if (v < 16 || v > 4096)
      throw std::invalid_argument(std::string("camera image ") + what + " " + std::to_string(v) +
                                  " is outside [16, 4096] pixels");
  };
  check("width", width);
  check("height", height);
}

CameraRig CameraRig::nuscenes(int width, int height) {
  validateResolution(width, height);
  CameraRig rig;
  const double sx = width / 1600.0, sy = height / 900.0;
  for (const auto& c : kNuScenes) {
    Camera cam;
    cam.name = c.name;
    cam.position = {c.x, c.y, c.z};
    cam.yaw = c.yaw_deg * kPi / 180.0;
    cam.fx = c.fx * sx;
    cam.fy = c.fx * sy;
    cam.cx = 0.5 * width;
    cam.cy = 0.5 * height;
    cam.width = width;
    cam.height = height;
    rig.cameras.push_back(cam);
  }
  return rig;
}

const Camera* CameraRig::find(const std::string& name) const {
  for (const auto& c : cameras)
    if (c.name == name) return &c;
  return nullptr;
}

bool project(const Camera& cam, const Eigen::Vector3d& p_ego, Eigen::Vector2d* pixel,
             double* depth) {
  const Eigen::Vector3d p = cam.rotationToEgo().transpose() * (p_ego - cam.position);
  if (p.z() <= 1e-9) return false;
  const Eigen::Vector2d uv(cam.fx * p.x() / p.z() + cam.cx, cam.fy * p.y() / p.z() + cam.cy);
  if (pixel) *pixel = uv;
  if (depth) *depth = p.z();
  return uv.x() >= 0 && uv.x() < cam.width && uv.y() >= 0 && uv.y() < cam.height;
}

Eigen::Matrix4d egoToWorld3(const Pose2& ego) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = Eigen::AngleAxisd(ego.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t(0, 3) = ego.x;
  t(1, 3) = ego.y;
  return t;
}

Eigen::Matrix4d worldToCamera(const Camera& cam, const Pose2& ego) {
  Eigen::Matrix4d world_to_ego = Eigen::Matrix4d::Identity();
  const Eigen::Matrix4d e = egoToWorld3(ego);
  world_to_ego.topLeftCorner<3, 3>() = e.topLeftCorner<3, 3>().transpose();
  world_to_ego.topRightCorner<3, 1>() =
      -e.topLeftCorner<3, 3>().transpose() * e.topRightCorner<3, 1>();
  return cam.egoToCamera() * world_to_ego;
}

std::string toJson(const CameraRig& rig) {
  std::ostringstream out;
  out.precision(10);
  out << "{\"cameras\": [";
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    const Camera& c = rig.cameras[i];
    out << (i ? ", " : "") << "{\"name\": \"" << c.name << "\", \"width\": " << c.width
        << ", \"height\": " << c.height << ", \"K\": ";
    writeMatrix(out, c.K());
    out << ", \"camera_to_ego\": ";
    writeMatrix(out, c.cameraToEgo());
    out << "}";
  }
  out << "]}";
  return out.str();
}

}  // namespace invd
