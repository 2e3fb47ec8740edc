#include "render/static_scene.h"

#include <algorithm>
#include <cmath>

#include "sim/world/polyline.h"

namespace invd {
namespace {

constexpr Rgb kGrass{86, 112, 58}, kAsphalt{78, 80, 84}, kWhite{225, 225, 220},
    kYellow{222, 180, 40}, kCurb{175, 175, 170}, kSidewalk{150, 148, 142}, kPole{90, 90, 95},
    kTrunk{90, 65, 40};
constexpr Rgb kFacades[] = {{190, 170, 140}, {160, 90, 70},   {150, 150, 155},
                            {210, 205, 195}, {120, 110, 100}, {175, 150, 120}};
constexpr double kTerrainZ = -0.03, kMarkZ = 0.02, kCrossZ = 0.015, kCurbH = 0.15;
constexpr double kSidewalkWidth = 2.5;

Rgb scale(Rgb c, double f) {
  auto s = [f](uint8_t v) { return uint8_t(std::clamp(v * f, 0.0, 255.0)); };
  return {s(c.r), s(c.g), s(c.b)};
}

Vec2 leftNormal(const Vec2& a, const Vec2& b) {
  const Vec2 d = (b - a).normalized();
  return {-d.y(), d.x()};
}

void terrain(MeshBuilder& mb, const Vec2& lo, const Vec2& hi, StaticScene* out) {
  const double cell = 40, margin = 200;
  const Vec2 a = ((lo.array() - margin) / cell).floor() * cell;
  const Vec2 b = ((hi.array() + margin) / cell).ceil() * cell;
  out->terrain_lo = a, out->terrain_hi = b;
  auto vertex = [&](double x, double y) {
    const double h = hash01(Vec2(x, y), 1.0, 7);
    const Rgb c = mb.shade(scale(kGrass, 0.85 + 0.3 * h), {0, 0, 1});
    const Eigen::Vector3d p = mb.local({x, y}, kTerrainZ);
    return Vertex{float(p.x()), float(p.y()), float(p.z()), c.r, c.g, c.b, 0};
  };
  for (double x = a.x(); x < b.x() - 1e-6; x += cell)
    for (double y = a.y(); y < b.y() - 1e-6; y += cell) {
      const Vertex v00 = vertex(x, y), v10 = vertex(x + cell, y), v11 = vertex(x + cell, y + cell),
                   v01 = vertex(x, y + cell);
      mb.vertices.insert(mb.vertices.end(), {v00, v10, v11, v00, v11, v01});
    }
}

// Lane outlines are left border forward then right border back: pair them up as quads.
void laneSurface(MeshBuilder& mb, const Polyline& outline) {
  const size_t n = outline.size();
  if (n % 2 || n < 4) return mb.polygon(outline, 0.0, kAsphalt);
  const size_t m = n / 2;
  const Rgb c = mb.shade(kAsphalt, {0, 0, 1});
  for (size_t i = 0; i + 1 < m; ++i) {
    const auto l0 = mb.local(outline[i], 0), l1 = mb.local(outline[i + 1], 0);
    const auto r0 = mb.local(outline[n - 1 - i], 0), r1 = mb.local(outline[n - 2 - i], 0);
    mb.triangle(l0, r0, r1, c);
    mb.triangle(l0, r1, l1, c);
  }
}

// A divider is a centre line when some lane's left border runs along it the other way.
bool isCentreLine(const MapElement& e, const DrivableIndex& area) {
  const size_t k = e.points.size() / 2 - (e.points.size() % 2 ? 0 : 1);
  const Vec2 m = 0.5 * (e.points[k] + e.points[k + 1]);
  const Vec2 d = (e.points[k + 1] - e.points[k]).normalized();
  for (const Polyline& p : area.polygons()) {
    if (p.size() % 2) continue;
    for (size_t i = 0; i + 1 < p.size() / 2; ++i) {
      const Vec2 a = p[i], b = p[i + 1];
      const double len = (b - a).norm();
      if (len < 1e-6) continue;
      const Vec2 u = (b - a) / len;
      const double t = std::clamp((m - a).dot(u), 0.0, len);
      if ((a + t * u - m).norm() < 0.6 && u.dot(d) < -0.7) return true;
    }
  }
  return false;
}

// +1 if the road lies to the left of the boundary's direction, -1 if to the right.
double roadSide(const Polyline& line, const DrivableIndex& area) {
  int votes = 0;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 m = 0.5 * (line[i] + line[i + 1]), n = leftNormal(line[i], line[i + 1]);
    votes += area.contains(m + 1.0 * n) - area.contains(m - 1.0 * n);
  }
  return votes >= 0 ? 1.0 : -1.0;
}

void curbAndSidewalk(MeshBuilder& mb, const Polyline& line, double side,
                     const DrivableIndex& area) {
  const Polyline outer = offset(line, -side * kSidewalkWidth);
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 mid = 0.25 * (line[i] + line[i + 1] + outer[i] + outer[i + 1]);
    if (area.contains(mid)) continue;                        // another road lies there
    const Vec2 n = side * leftNormal(line[i], line[i + 1]);  // towards the road
    const Eigen::Vector3d towards_road(n.x(), n.y(), 0);
    mb.quad(mb.local(line[i], 0), mb.local(line[i + 1], 0), mb.local(line[i + 1], kCurbH),
            mb.local(line[i], kCurbH), kCurb, towards_road);
    mb.quad(mb.local(line[i], kCurbH), mb.local(line[i + 1], kCurbH),
            mb.local(outer[i + 1], kCurbH), mb.local(outer[i], kCurbH), kSidewalk, {0, 0, 1});
    mb.quad(mb.local(outer[i], kTerrainZ), mb.local(outer[i + 1], kTerrainZ),
            mb.local(outer[i + 1], kCurbH), mb.local(outer[i], kCurbH), kCurb, -towards_road);
  }
}

// Zebra stripes along the walking direction (the polygon's first edge), across its width.
void zebra(MeshBuilder& mb, const Polyline& p) {
  if (p.size() != 4) return mb.polygon(p, kCrossZ, kWhite);
  const double len = (p[1] - p[0]).norm();
  auto at = [&p](double t, double s) {  // bilinear: t along p0->p1, s along p0->p3
    return (1 - s) * ((1 - t) * p[0] + t * p[1]) + s * ((1 - t) * p[3] + t * p[2]);
  };
  const int n = std::max(1, int(len / 1.0));
  const double step = 1.0 / n;
  for (int k = 0; k < n; ++k) {
    const double t0 = (k + 0.25) * step, t1 = (k + 0.75) * step;
    mb.quad(mb.local(at(t0, 0), kCrossZ), mb.local(at(t1, 0), kCrossZ),
            mb.local(at(t1, 1), kCrossZ), mb.local(at(t0, 1), kCrossZ), kWhite, {0, 0, 1});
  }
}

struct Placed {
  Vec2 c;
  double r;
};

bool footprintClear(const Vec2& c, double yaw, double length, double width, double clearance,
                    const DrivableIndex& area, const std::vector<Placed>& placed, double r) {
  for (const auto& q : placed)
    if ((q.c - c).norm() < q.r + r) return false;
  const Vec2 f(std::cos(yaw), std::sin(yaw)), l(-f.y(), f.x());
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) {
      const Vec2 p =
          c + f * (i / 4.0) * (length + 2 * clearance) + l * (j / 4.0) * (width + 2 * clearance);
      if (area.contains(p)) return false;
    }
  return true;
}

// Buildings, trees and lamp posts every 9 m beside a boundary, chosen by a position hash.
void structures(MeshBuilder& mb, const Polyline& line, double side, const DrivableIndex& area,
                std::vector<Placed>& placed) {
  const std::vector<double> s = arcLengths(line);
  for (double at = 4.5; at < s.back(); at += 9.0) {
    const Vec2 p = pointAt(line, s, at);
    const double yaw = headingAt(line, s, at);
    const Vec2 out = -side * Vec2(-std::sin(yaw), std::cos(yaw));
    const double u = hash01(p, 9.0, 1), v = hash01(p, 9.0, 2), w = hash01(p, 9.0, 3);
    if (u < 0.45) {
      const double depth = 8 + 8 * v, front = 7 + 5 * w, height = 4 + 14 * u * u / 0.2;
      const Vec2 c = p + out * (kSidewalkWidth + 2 + 4 * v + 0.5 * depth);
      const double r = 0.45 * std::max(depth, front);
      if (!footprintClear(c, yaw, front, depth, 1.0, area, placed, r)) continue;
      placed.push_back({c, r});
      const Rgb facade = kFacades[int(w * 6) % 6];
      mb.box(c, yaw, front, depth, 0, height, facade, scale(facade, 0.7));
    } else if (u < 0.65) {
      const Vec2 c = p + out * (kSidewalkWidth - 0.6);
      if (!footprintClear(c, yaw, 2.6, 2.6, 0.3, area, placed, 1.3)) continue;
      placed.push_back({c, 1.3});
      mb.box(c, yaw, 0.3, 0.3, 0, 2.2, kTrunk);
      const Rgb leaf{uint8_t(40 + 30 * v), uint8_t(85 + 40 * w), uint8_t(35 + 15 * v)};
      const double size = 2.2 + 1.2 * v;
      mb.box(c, yaw + v, size, size, 1.8, 1.8 + size, leaf);
    } else if (u < 0.8) {
      const Vec2 c = p + out * 0.5;
      if (!footprintClear(c, yaw, 0.2, 0.2, 0.2, area, placed, 0.3)) continue;
      placed.push_back({c, 0.3});
      mb.box(c, yaw, 0.16, 0.16, 0, 6.0, kPole);
      mb.box(c - out * 0.6, yaw, 0.3, 1.3, 5.9, 6.05, kPole);
    }
  }
}

}  // namespace

DrivableIndex::DrivableIndex(const DrivableArea& area) {
  for (const auto* list : {&area.lanes, &area.junctions})
    for (const Polyline& p : *list) {
      if (p.size() < 3) continue;
      Vec2 lo = p[0], hi = p[0];
      for (const Vec2& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
      polygons_.push_back(p);
      bounds_.push_back({lo, hi});
    }
}

bool DrivableIndex::contains(const Vec2& p) const {
  for (size_t i = 0; i < polygons_.size(); ++i) {
    const auto& [lo, hi] = bounds_[i];
    if (p.x() < lo.x() || p.y() < lo.y() || p.x() > hi.x() || p.y() > hi.y()) continue;
    if (insidePolygon(polygons_[i], p)) return true;
  }
  return false;
}

StaticScene buildStaticScene(const std::vector<MapElement>& elements, const DrivableArea& area,
                             const Eigen::Vector3d& sun) {
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  auto grow = [&](const Polyline& p) {
    for (const Vec2& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  };
  for (const auto& e : elements) grow(e.points);
  for (const auto& p : area.lanes) grow(p);
  for (const auto& p : area.junctions) grow(p);
  StaticScene out;
  if (lo.x() > hi.x()) return out;
  out.origin = (0.5 * (lo + hi)).array().round();
  MeshBuilder mb(sun, out.origin);
  const DrivableIndex index(area);
  terrain(mb, lo, hi, &out);
  for (const auto& p : area.lanes) laneSurface(mb, p);
  for (const auto& p : area.junctions) mb.polygon(p, 0.0, kAsphalt);
  std::vector<Placed> placed;
  for (const auto& e : elements) {
    if (e.points.size() < 2) continue;
    switch (e.cls) {
      case MapClass::divider:
        if (isCentreLine(e, index)) {
          mb.ribbon(offset(e.points, 0.12), 0.06, kMarkZ, kYellow);
          mb.ribbon(offset(e.points, -0.12), 0.06, kMarkZ, kYellow);
        } else {
          mb.dashes(e.points, 0.075, kMarkZ, 3.0, 9.0, kWhite);
        }
        break;
      case MapClass::boundary: {
        const double side = roadSide(e.points, index);
        mb.ribbon(offset(e.points, side * 0.3), 0.075, kMarkZ, kWhite);
        curbAndSidewalk(mb, e.points, side, index);
        structures(mb, e.points, side, index, placed);
        break;
      }
      case MapClass::ped_crossing:
        zebra(mb, e.points);
        break;
    }
  }
  out.mesh = tile(mb.vertices, 40.0);
  return out;
}

}  // namespace invd
