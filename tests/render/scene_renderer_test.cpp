// Renders with the real OSMesa context at small sizes and checks geometry against the rig.
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "render/gl_context.h"
#include "sim/world/frames.h"

namespace invd {
namespace {

const Pose2 kEgo{5123.4, -2876.5, 0.7};  // far from the origin, turned

Scene emptyScene() {
  Scene s;
  s.ego.pose = kEgo;
  s.ego_box = egoBox(kEgo, s.ego_geometry);
  return s;
}

Eigen::Vector3d egoToWorld3d(const Eigen::Vector3d& p) {
  const Vec2 w = egoToWorld(kEgo, p.head<2>());
  return {w.x(), w.y(), p.z()};
}

// Centroid (pixel centres at +0.5) of the pixels matching `pred`; count in *n.
template <class Pred>
Eigen::Vector2d centroid(const CameraImage& im, Pred pred, int* n) {
  Eigen::Vector2d sum(0, 0);
  *n = 0;
  for (int r = 0; r < im.height; ++r)
    for (int c = 0; c < im.width; ++c) {
      const uint8_t* p = &im.rgb[(size_t(r) * im.width + c) * 3];
      if (!pred(p[0], p[1], p[2])) continue;
      sum += Eigen::Vector2d(c + 0.5, r + 0.5);
      ++*n;
    }
  return *n ? Eigen::Vector2d(sum / *n) : sum;
}

bool magenta(int r, int g, int b) { return r > 200 && g < 80 && b > 200; }

int differingPixels(const CameraImage& a, const CameraImage& b) {
  int n = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3)
    n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
  return n;
}

// A straight two-lane road through the ego with markings, a crossing and roadside structures.
void setRoad(SceneRenderer& r) {
  const Vec2 f(std::cos(kEgo.yaw), std::sin(kEgo.yaw)), l(-f.y(), f.x());
  const Vec2 o = kEgo.position() - 1.6 * l;  // ego in the right lane
  auto line = [&](double lat) { return Polyline{o - 100 * f + lat * l, o + 100 * f + lat * l}; };
  DrivableArea area;
  area.lanes.push_back({line(0)[0], line(0)[1], line(-3.2)[1], line(-3.2)[0]});
  Polyline left = line(3.2), mid = line(0);
  area.lanes.push_back({left[1], left[0], mid[0], mid[1]});
  std::vector<MapElement> map = {{MapClass::boundary, line(-1.6), false},
                                 {MapClass::boundary, line(4.8), false},
                                 {MapClass::divider, line(1.6), false}};
  const Vec2 c = o + 30 * f;
  map.push_back({MapClass::ped_crossing,
                 {c - 1.6 * l, c + 4.8 * l, c + 4.8 * l + 4 * f, c - 1.6 * l + 4 * f},
                 true});
  r.setStaticMap(map, area);
}

class SceneRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NO_THROW(GlContext::instance());  // OSMesa is a build dependency: no skipping
  }
};

TEST_F(SceneRendererTest, ContextReportsRenderer) {
  EXPECT_FALSE(GlContext::instance().renderer().empty());
  std::cout << "GL renderer: " << GlContext::instance().renderer() << ", "
            << GlContext::instance().version() << "\n";
}

void checkMarkers(int width, int height) {
  RenderConfig cfg;
  cfg.width = width, cfg.height = height;
  SceneRenderer renderer(cfg);
  const CameraRig rig = cfg.rig();
  const Eigen::Vector3d offsets[] = {{0, 0, 9}, {1.2, 0.5, 8}, {-2.0, -0.8, 12}};
  for (size_t k = 0; k < rig.cameras.size(); ++k) {
    const Camera& cam = rig.cameras[k];
    for (const auto& off : offsets) {
      const Eigen::Vector3d p_ego = cam.position + cam.rotationToEgo() * off;
      Eigen::Vector2d expected;
      ASSERT_TRUE(project(cam, p_ego, &expected, nullptr));
      renderer.clearDebugMarkers();
      renderer.addDebugMarker(egoToWorld3d(p_ego), {255, 0, 255}, 0.08 * off.z() * 160 / width);
      const auto images = renderer.render(emptyScene(), rig);
      ASSERT_EQ(images.size(), 6u);
      int n = 0;
      const Eigen::Vector2d got = centroid(images[k], magenta, &n);
      ASSERT_GT(n, 3) << cam.name;
      EXPECT_LT((got - expected).norm(), 1.0)
          << cam.name << " expected " << expected.transpose() << " got " << got.transpose();
    }
  }
}

TEST_F(SceneRendererTest, MarkersLandAtProjectedPixelsInEveryCamera) { checkMarkers(160, 90); }

// Depth along a camera's axis where the pixel (u, v) ray meets the ground that the renderer draws
// where there is no map (dynamic_scene.cpp: 6 cm below the road surface).
double groundDepth(const Camera& cam, double u, double v) {
  const double ground_z = -0.06;
  const Eigen::Vector3d ray =
      cam.rotationToEgo() * Eigen::Vector3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
  return (ground_z - cam.position.z()) / ray.z();  // the ray's camera z component is 1
}

TEST_F(SceneRendererTest, DepthIsTheDistanceAlongEachCamerasAxis) {
  RenderConfig cfg;
  cfg.width = 160, cfg.height = 90;
  SceneRenderer renderer(cfg);
  const CameraRig rig = cfg.rig();
  std::vector<CameraImage> plain, images;
  std::vector<CameraDepth> depths;
  renderer.render(emptyScene(), rig, &plain);
  renderer.render(emptyScene(), rig, &images, &depths);
  ASSERT_EQ(depths.size(), rig.cameras.size());
  for (size_t k = 0; k < rig.cameras.size(); ++k) {
    const Camera& cam = rig.cameras[k];
    const CameraDepth& d = depths[k];
    EXPECT_EQ(d.camera, cam.name);
    ASSERT_EQ(d.metres.size(), size_t(cam.width) * cam.height);
    EXPECT_EQ(differingPixels(plain[k], images[k]), 0);  // reading depth changes no colour
    EXPECT_EQ(d.metres[size_t(cam.width / 2)], 0.0f) << cam.name;  // top row: sky
    const int r = cam.height - 3, c = cam.width / 2;               // near the bottom: ground
    const double want = groundDepth(cam, c + 0.5, r + 0.5);
    EXPECT_NEAR(d.metres[size_t(r) * cam.width + c], want, 0.01 * want) << cam.name;
  }
  // A small marker 12 m down each camera's axis: its pixels are 12 m deep, less its half size.
  for (size_t k = 0; k < rig.cameras.size(); ++k) {
    const Camera& cam = rig.cameras[k];
    const Eigen::Vector3d p_ego = cam.position + cam.rotationToEgo() * Eigen::Vector3d(0, 0, 12);
    renderer.clearDebugMarkers();
    renderer.addDebugMarker(egoToWorld3d(p_ego), {255, 0, 255}, 0.3);
    renderer.render(emptyScene(), rig, &images, &depths);
    int n = 0;
    const Eigen::Vector2d at = centroid(images[k], magenta, &n);
    ASSERT_GT(n, 0) << cam.name;
    const float got = depths[k].metres[size_t(at.y()) * cam.width + size_t(at.x())];
    EXPECT_GT(got, 12 - 0.15 * std::sqrt(3.0) - 0.01) << cam.name;
    EXPECT_LT(got, 12.0) << cam.name;
  }
}

TEST_F(SceneRendererTest, LargerResolutionWorksAndAgrees) {
  checkMarkers(640, 360);
  RenderConfig cfg;
  cfg.width = 640, cfg.height = 360;
  SceneRenderer renderer(cfg);
  setRoad(renderer);
  const auto images = renderer.render(emptyScene(), cfg.rig());
  for (const auto& im : images) {
    EXPECT_EQ(im.width, 640);
    EXPECT_EQ(im.height, 360);
    EXPECT_EQ(im.rgb.size(), 640u * 360 * 3);
  }
}

TEST_F(SceneRendererTest, AgentMovesFromFrontLeftToBackRight) {
  RenderConfig cfg;
  cfg.width = 160, cfg.height = 90;
  SceneRenderer renderer(cfg);
  const CameraRig rig = cfg.rig();
  const Scene empty = emptyScene();
  const auto base = renderer.render(empty, rig);
  Scene s = empty;
  Agent a;
  a.id = "veh0";
  a.box = {0, 0, kEgo.yaw, 4.5, 1.8};
  auto place = [&](double x, double y) {
    const Vec2 w = egoToWorld(kEgo, Vec2(x, y));
    a.box.x = w.x(), a.box.y = w.y();
    s.agents = {a};
    return renderer.render(s, rig);
  };
  const auto first = place(6, 9), later = place(-5, -10);
  EXPECT_GT(differingPixels(first[0], base[0]), 50);  // CAM_FRONT_LEFT
  EXPECT_EQ(differingPixels(first[5], base[5]), 0);   // CAM_BACK_RIGHT
  EXPECT_EQ(differingPixels(later[0], base[0]), 0);
  EXPECT_GT(differingPixels(later[5], base[5]), 50);
}

int strongly(const CameraImage& im, int channel) {
  int n = 0;
  for (size_t i = 0; i < im.rgb.size(); i += 3) {
    const int v = im.rgb[i + channel], o1 = im.rgb[i + (channel + 1) % 3],
              o2 = im.rgb[i + (channel + 2) % 3];
    n += v > 200 && o1 < 110 && o2 < 110;
  }
  return n;
}

TEST_F(SceneRendererTest, RedLightIsRedInTheFrontCamera) {
  RenderConfig cfg;
  cfg.width = 160, cfg.height = 90;
  SceneRenderer renderer(cfg);
  setRoad(renderer);
  const CameraRig rig = cfg.rig();
  Scene s = emptyScene();
  const int none = strongly(renderer.render(s, rig)[1], 0);
  EXPECT_EQ(none, 0);
  StopLine sl;
  sl.position = egoToWorld(kEgo, Vec2(25, 0));
  sl.state = LightState::red;
  s.stop_lines = {sl};
  const auto red = renderer.render(s, rig);
  EXPECT_GE(strongly(red[1], 0), 3);
  EXPECT_EQ(strongly(red[1], 1), 0);
  s.stop_lines[0].state = LightState::green;
  const auto green = renderer.render(s, rig);
  EXPECT_EQ(strongly(green[1], 0), 0);
  EXPECT_GE(strongly(green[1], 1), 3);
}

TEST_F(SceneRendererTest, SameSceneGivesIdenticalBytes) {
  RenderConfig cfg;
  cfg.width = 160, cfg.height = 90;
  Scene s = emptyScene();
  for (int i = 0; i < 8; ++i) {
    Agent a;
    a.id = "veh" + std::to_string(i);
    a.cls = AgentClass(i % 6);
    const Vec2 w = egoToWorld(kEgo, Vec2(-20 + 7 * i, i % 2 ? 3.2 : -4.0));
    a.box = {w.x(), w.y(), kEgo.yaw + 0.1 * i, i % 6 == 5 ? 0.5 : 4.0, i % 6 == 5 ? 0.5 : 1.8};
    s.agents.push_back(a);
  }
  StopLine sl;
  sl.position = egoToWorld(kEgo, Vec2(35, 0));
  sl.state = LightState::yellow;
  s.stop_lines = {sl};
  SceneRenderer one(cfg), two(cfg);
  setRoad(one);
  setRoad(two);
  const auto a = one.render(s, cfg.rig());
  const auto b = one.render(s, cfg.rig());
  const auto c = two.render(s, cfg.rig());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].rgb, b[k].rgb) << a[k].camera;
    EXPECT_EQ(a[k].rgb, c[k].rgb) << a[k].camera;
  }
  EXPECT_GT(one.stats().static_vertices, 0u);
}

TEST_F(SceneRendererTest, BrightnessAndFogChangeThePicture) {
  RenderConfig cfg;
  cfg.width = 160, cfg.height = 90;
  auto mean = [&](const RenderConfig& c) {
    SceneRenderer r(c);
    setRoad(r);
    const auto im = r.render(emptyScene(), c.rig())[1];
    double sum = 0;
    for (uint8_t v : im.rgb) sum += v;
    return sum / double(im.rgb.size());
  };
  const double normal = mean(cfg);
  RenderConfig dark = cfg;
  dark.brightness = 0.5;
  EXPECT_NEAR(mean(dark), 0.5 * normal, 0.05 * normal);
  RenderConfig foggy = cfg;
  foggy.fog = 1.0;
  EXPECT_NE(mean(foggy), normal);
}

TEST_F(SceneRendererTest, BadConfigThrows) {
  RenderConfig cfg;
  cfg.width = 10;
  EXPECT_THROW(SceneRenderer{cfg}, std::invalid_argument);
  cfg = RenderConfig();
  cfg.far = 0.1;
  EXPECT_THROW(SceneRenderer{cfg}, std::invalid_argument);
}

TEST(GlContextDeathTest, MissingOsMesaIsOneClearError) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // a fresh process: no context yet
  EXPECT_EXIT(
      {
        setenv("INVD_OSMESA_LIBRARY", "/nonexistent/libOSMesa.so", 1);
        try {
          SceneRenderer r;
        } catch (const std::runtime_error& e) {
          std::cerr << e.what();
          std::exit(3);
        }
        std::exit(0);
      },
      ::testing::ExitedWithCode(3), "OSMesa: could not create an off-screen GL context");
}

}  // namespace
}  // namespace invd
