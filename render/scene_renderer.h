// Off-screen renderer of the six camera views of a Scene (OSMesa through GlContext): the static
// map is uploaded once per scenario into vertex buffers, agents and lights every tick.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "render/mesh.h"
#include "sim/world/camera_image.h"
#include "sim/world/camera_rig.h"
#include "sim/world/types.h"

namespace invd {

struct RenderConfig {
  int width = CameraRig::kDefaultWidth, height = CameraRig::kDefaultHeight;  // for rig()
  double sun_elevation = 45;  // degrees above the horizon (<= 0: no direct light, no shadows)
  double sun_azimuth = 135;   // degrees clockwise from north (world +y)
  double fog = 0;             // 0 clear; transmittance over d metres is exp(-fog * d / 25)
  double brightness = 1;      // multiplies every non-emissive colour
  double far = 150;           // metres; nothing beyond is drawn
  double near = 0.2;
  CameraRig rig() const { return CameraRig::nuscenes(width, height); }
  Eigen::Vector3d sunDirection() const;  // unit vector towards the sun, world frame
};

struct RenderStats {
  size_t static_vertices = 0, static_tiles = 0;
  size_t last_vertices_drawn = 0, last_draw_calls = 0;  // over all cameras of the last render()
};

class SceneRenderer {
 public:
  // Creates the process's GL context if needed (throws std::runtime_error without OSMesa) and
  // std::invalid_argument on a bad config.
  explicit SceneRenderer(const RenderConfig& config = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // World-frame map of the scenario; replaces the previous one. Cheap to skip: without a map
  // only the ground, sky and the per-tick objects are drawn.
  void setStaticMap(const std::vector<MapElement>& elements, const DrivableArea& area);

  // Emissive cubes at world points (for tests and debugging), drawn until cleared.
  void addDebugMarker(const Eigen::Vector3d& world, Rgb colour, double size = 0.4);
  void clearDebugMarkers();

  // One image per rig camera, in rig order, each at its camera's own width and height, rgb rows
  // top first. The ego is not drawn. Deterministic: the same inputs give the same bytes.
  std::vector<CameraImage> render(const Scene& scene, const CameraRig& rig);
  // With depths, also each camera's depth buffer, read back and made metric (the renderer's
  // knowledge that camera perception can be supervised with).
  void render(const Scene& scene, const CameraRig& rig, std::vector<CameraImage>* images,
              std::vector<CameraDepth>* depths = nullptr);

  const RenderConfig& config() const { return config_; }
  RenderStats stats() const;

 private:
  struct Gpu;
  RenderConfig config_;
  std::unique_ptr<Gpu> gpu_;
};

// OpenGL projection matrix (column vectors, GL eye frame) that maps a camera's pinhole intrinsics
// to the viewport exactly: pixel (u, v) of project() lands at window (u, height - v).
Eigen::Matrix4d glProjection(const Camera& cam, double near, double far);

}  // namespace invd
