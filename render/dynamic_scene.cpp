#include "render/dynamic_scene.h"

#include <algorithm>
#include <cmath>

#include "sim/world/frames.h"
#include "sim/world/polyline.h"

namespace invd {
namespace {

constexpr Rgb kPalette[] = {{235, 235, 232}, {185, 188, 192}, {40, 42, 46}, {150, 30, 28},
                            {35, 65, 140},   {110, 112, 118}, {30, 80, 55}, {200, 160, 40},
                            {120, 40, 90},   {225, 225, 225}, {70, 70, 75}, {170, 110, 60}};
constexpr Rgb kGlass{35, 42, 52}, kTyre{22, 22, 24}, kHousing{28, 30, 30}, kPole{75, 78, 80},
    kUnlit{45, 42, 38}, kGround{86, 112, 58};
constexpr double kShadowZ = 0.03;

struct Frame {  // an agent's local frame on the ground
  Vec2 c, f, l;
  double yaw;
  Vec2 at(double x, double y) const { return c + x * f + y * l; }
};

void wheels(MeshBuilder& mb, const Frame& fr, double x, double half_track, double r, double w) {
  for (double y : {half_track, -half_track}) mb.box(fr.at(x, y), fr.yaw, 2 * r, w, 0, 2 * r, kTyre);
}

void car(MeshBuilder& mb, const Frame& fr, double L, double W, double H, Rgb body) {
  const double r = std::min(0.34, 0.23 * H), z_belt = 0.58 * H;
  mb.box(fr.c, fr.yaw, L, W, 0.6 * r, z_belt, body);
  mb.box(fr.at(-0.06 * L, 0), fr.yaw, 0.5 * L, 0.86 * W, z_belt, H, kGlass, body);
  for (double x : {0.31 * L, -0.31 * L}) wheels(mb, fr, x, 0.5 * W - 0.1, r, 0.22);
  for (double y : {0.33 * W, -0.33 * W}) {  // head and tail lamps
    mb.box(fr.at(0.5 * L, y), fr.yaw, 0.04, 0.22 * W, 0.7 * z_belt, 0.85 * z_belt, {230, 225, 200});
    mb.box(fr.at(-0.5 * L, y), fr.yaw, 0.04, 0.2 * W, 0.7 * z_belt, 0.85 * z_belt, {120, 20, 20});
  }
}

void truck(MeshBuilder& mb, const Frame& fr, double L, double W, double H, Rgb body, bool bus) {
  const double r = 0.5;
  if (bus) {
    mb.box(fr.c, fr.yaw, L, W, 0.35, H, body);
    mb.box(fr.at(0.02 * L, 0), fr.yaw, 0.94 * L, W + 0.04, 0.52 * H, 0.85 * H, kGlass);
  } else {
    const double cab = std::min(2.3, 0.3 * L);
    mb.box(fr.at(0.5 * L - 0.5 * cab, 0), fr.yaw, cab, W, 0.45, 0.8 * H, body);
    mb.box(fr.at(0.5 * L - 0.45 * cab, 0), fr.yaw, 0.8 * cab, W + 0.02, 0.5 * H, 0.75 * H, kGlass);
    const double box_len = L - cab - 0.2;
    const Rgb cargo = hash01(std::to_string(body.r + body.g), 5) < 0.5 ? Rgb{220, 220, 215} : body;
    mb.box(fr.at(-0.5 * L + 0.5 * box_len, 0), fr.yaw, box_len, W, 0.9, H, cargo);
  }
  for (double x : {0.5 * L - 1.1, -0.5 * L + 1.4, -0.5 * L + 2.5})
    wheels(mb, fr, x, 0.5 * W - 0.13, r, 0.3);  // tyres stand 2 cm proud of the body
}

void rider(MeshBuilder& mb, const Frame& fr, double L, double H, Rgb body, Rgb shirt, bool motor) {
  const double r = 0.33;
  for (double x : {0.35 * L, -0.35 * L}) mb.box(fr.at(x, 0), fr.yaw, 2 * r, 0.1, 0, 2 * r, kTyre);
  mb.box(fr.c, fr.yaw, 0.75 * L, motor ? 0.35 : 0.08, 0.35, 0.85, body);
  const double z_top = std::max(1.45, H - 0.25);
  mb.box(fr.at(-0.08 * L, 0), fr.yaw, 0.3, 0.42, 0.85, z_top, shirt);
  mb.box(fr.at(-0.05 * L, 0), fr.yaw, 0.24, 0.22, z_top, z_top + 0.25,
         motor ? Rgb{30, 30, 35} : Rgb{200, 160, 130});
}

void pedestrian(MeshBuilder& mb, const Frame& fr, double H, Rgb shirt, Rgb skin) {
  mb.box(fr.c, fr.yaw, 0.25, 0.36, 0, 0.48 * H, {45, 45, 60});
  mb.box(fr.c, fr.yaw, 0.28, 0.46, 0.48 * H, 0.84 * H, shirt);
  mb.box(fr.c, fr.yaw, 0.21, 0.2, 0.86 * H, H, skin);
}

// The ground shadow of a box footprint of height h: hull of the footprint and its cast copy.
void shadow(MeshBuilder& mb, const std::vector<Vec2>& footprint, double h,
            const Eigen::Vector3d& sun, std::vector<Vertex>* out) {
  if (sun.z() < 0.05) return;
  Vec2 cast = -Vec2(sun.x(), sun.y()) * h / sun.z();
  if (cast.norm() > 8) cast *= 8 / cast.norm();
  std::vector<Vec2> pts = footprint;
  for (const Vec2& p : footprint) pts.push_back(p + cast);
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Vec2> hull(2 * pts.size());
  size_t k = 0;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  const Rgb dark{140, 140, 150};
  for (size_t i = 1; i + 1 < hull.size(); ++i) {
    const auto a = mb.local(hull[0], kShadowZ), b = mb.local(hull[i], kShadowZ),
               c = mb.local(hull[i + 1], kShadowZ);
    for (const auto* p : {&a, &b, &c})
      out->push_back({float(p->x()), float(p->y()), float(p->z()), dark.r, dark.g, dark.b, 0});
  }
}

// Signal heads facing traffic that approaches along `yaw`: near side on a post, far side overhead.
void trafficLight(MeshBuilder& mb, const Vec2& p, double yaw, LightState state) {
  const Vec2 f(std::cos(yaw), std::sin(yaw)), right(std::sin(yaw), -std::cos(yaw));
  mb.box(p, yaw, 0.5, 3.2, 0.0, kShadowZ - 0.005, {225, 225, 220});  // stop bar
  auto head = [&](const Vec2& c, double z0) {
    mb.box(c, yaw, 0.3, 0.55, z0, z0 + 1.35, kHousing);
    const LightState order[3] = {LightState::green, LightState::yellow, LightState::red};
    const Rgb lit[3] = {{40, 255, 90}, {255, 200, 0}, {255, 25, 20}};
    for (int i = 0; i < 3; ++i) {
      const double z = z0 + 0.1 + 0.42 * i;
      const Vec2 q = c - f * 0.16;
      const Vec2 a = q + right * 0.2, b = q - right * 0.2;
      const bool on = state == order[i];
      mb.quad(mb.local(a, z), mb.local(b, z), mb.local(b, z + 0.4), mb.local(a, z + 0.4),
              on ? lit[i] : kUnlit, {-f.x(), -f.y(), 0}, on);
    }
  };
  const Vec2 post = p + right * 2.8 + f * 0.5;
  mb.box(post, yaw, 0.14, 0.14, 0, 2.0, kPole);
  head(post, 2.0);
  const Vec2 far = p + f * 16.0, mast = far + right * 4.0;
  mb.box(mast, yaw, 0.2, 0.2, 0, 6.0, kPole);
  mb.box(0.5 * (far + mast), yaw, 0.12, 4.0, 5.85, 6.0, kPole);
  head(far, 4.5);
}

}  // namespace

Rgb agentColour(const std::string& id) { return kPalette[int(hash01(id, 11) * 12) % 12]; }

void buildDynamicScene(const Scene& scene, const std::vector<DebugMarker>& markers,
                       const Eigen::Vector3d& sun, const Vec2& origin, double far,
                       bool ground_plane, DynamicGeometry* out) {
  MeshBuilder mb(sun, origin), sh(sun, origin);
  mb.vertices.swap(out->opaque);
  mb.vertices.clear();
  out->shadows.clear();
  out->objects.clear();
  size_t first = 0;
  auto endObject = [&] {  // the vertices added since the last call form one object
    if (mb.vertices.size() == first) return;
    TiledMesh::Tile t;
    t.first = int(first);
    t.count = int(mb.vertices.size() - first);
    t.lo = Eigen::Vector3f::Constant(1e30f);
    t.hi = Eigen::Vector3f::Constant(-1e30f);
    for (size_t i = first; i < mb.vertices.size(); ++i) {
      const Eigen::Vector3f p(mb.vertices[i].x, mb.vertices[i].y, mb.vertices[i].z);
      t.lo = t.lo.cwiseMin(p), t.hi = t.hi.cwiseMax(p);
    }
    out->objects.push_back(t);
    first = mb.vertices.size();
  };
  const Vec2 ego = scene.ego.pose.position();
  const double g = far + 50;  // ground plane under everything, where the map has no terrain
  const Rgb ground = mb.shade(kGround, {0, 0, 1});
  if (ground_plane)
    mb.triangle(mb.local(ego + Vec2(-g, -g), -0.06), mb.local(ego + Vec2(g, -g), -0.06),
                mb.local(ego + Vec2(g, g), -0.06), ground);
  if (ground_plane)
    mb.triangle(mb.local(ego + Vec2(-g, -g), -0.06), mb.local(ego + Vec2(g, g), -0.06),
                mb.local(ego + Vec2(-g, g), -0.06), ground);
  endObject();
  for (const Agent& a : scene.agents) {
    if ((a.box.centre() - ego).norm() > far + 10) continue;
    const Frame fr{a.box.centre(),
                   {std::cos(a.box.yaw), std::sin(a.box.yaw)},
                   {-std::sin(a.box.yaw), std::cos(a.box.yaw)},
                   a.box.yaw};
    const double L = std::max(0.2, a.box.length), W = std::max(0.2, a.box.width);
    const double H = a.height > 0.3 ? a.height : 1.5;
    const Rgb body = agentColour(a.id);
    const Rgb shirt = kPalette[int(hash01(a.id, 12) * 12) % 12];
    switch (a.cls) {
      case AgentClass::car:
        car(mb, fr, L, W, H, body);
        break;
      case AgentClass::truck:
        truck(mb, fr, L, W, H, body, false);
        break;
      case AgentClass::bus:
        truck(mb, fr, L, W, H, body, true);
        break;
      case AgentClass::motorcycle:
        rider(mb, fr, L, H, body, shirt, true);
        break;
      case AgentClass::bicycle:
        rider(mb, fr, L, H, body, shirt, false);
        break;
      case AgentClass::pedestrian: {
        const double t = hash01(a.id, 13);
        pedestrian(mb, fr, H, shirt,
                   {uint8_t(120 + 110 * t), uint8_t(85 + 80 * t), uint8_t(60 + 70 * t)});
        break;
      }
    }
    shadow(sh, a.box.corners(), H, sun, &out->shadows);
    endObject();
  }
  for (const StopLine& sl : scene.stop_lines) {
    if ((sl.position - ego).norm() > far + 20) continue;
    double yaw = scene.ego.pose.yaw;
    if (scene.route && scene.route->points.size() >= 2)
      yaw = headingAt(scene.route->points, scene.route->s, sl.s);
    trafficLight(mb, sl.position, yaw, sl.state);
    endObject();
  }
  for (const DebugMarker& m : markers) {
    const double h = 0.5 * m.size;
    const Eigen::Vector3d c = mb.local(m.world.head<2>(), m.world.z());
    const Eigen::Vector3d d[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h},
                                  {-h, -h, h},  {h, -h, h},  {h, h, h},  {-h, h, h}};
    const int faces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    for (const auto& q : faces)
      mb.quad(c + d[q[0]], c + d[q[1]], c + d[q[2]], c + d[q[3]], m.colour, {0, 0, 1}, true);
    endObject();
  }
  out->opaque.swap(mb.vertices);
}

}  // namespace invd
