#include "render/mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

#include "sim/world/polyline.h"

namespace invd {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signedArea(const Polyline& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

bool inTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  return d1 >= 0 && d2 >= 0 && d3 >= 0;  // counter-clockwise triangle, edges included
}

uint64_t mix64(uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double toUnit(uint64_t h) { return double(h >> 11) * (1.0 / 9007199254740992.0); }

uint8_t clampByte(double v) { return uint8_t(std::clamp(std::lround(v), 0L, 255L)); }

}  // namespace

std::vector<std::array<int, 3>> triangulate(const Polyline& polygon) {
  std::vector<std::array<int, 3>> out;
  const int n = int(polygon.size());
  if (n < 3) return out;
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  if (signedArea(polygon) < 0) std::reverse(idx.begin(), idx.end());
  while (idx.size() > 3) {
    const int m = int(idx.size());
    bool clipped = false;
    int flat = -1;
    for (int k = 0; k < m && !clipped; ++k) {
      const int i0 = idx[(k + m - 1) % m], i1 = idx[k], i2 = idx[(k + 1) % m];
      const Vec2 &a = polygon[i0], &b = polygon[i1], &c = polygon[i2];
      const double cr = cross(b - a, c - b);
      if (std::abs(cr) <= 1e-12) flat = k;
      if (cr <= 1e-12) continue;
      bool empty = true;
      for (int j : idx) {
        if (j == i0 || j == i1 || j == i2) continue;
        const Vec2& p = polygon[j];
        if (p == a || p == b || p == c) continue;
        if (inTriangle(p, a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({i0, i1, i2});
      idx.erase(idx.begin() + k);
      clipped = true;
    }
    if (clipped) continue;
    if (flat >= 0) {  // a collinear vertex adds no area
      idx.erase(idx.begin() + flat);
      continue;
    }
    for (int k = 1; k + 1 < m; ++k) out.push_back({idx[0], idx[k], idx[k + 1]});  // degenerate
    return out;
  }
  out.push_back({idx[0], idx[1], idx[2]});
  return out;
}

bool insidePolygon(const Polyline& poly, const Vec2& p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

double hash01(const std::string& s, int salt) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return toUnit(mix64(h ^ uint64_t(salt) * 0x632be59bd9b4e019ULL));
}

double hash01(const Vec2& p, double cell, int salt) {
  const auto qx = int64_t(std::floor(p.x() / cell)), qy = int64_t(std::floor(p.y() / cell));
  return toUnit(
      mix64(mix64(uint64_t(qx)) ^ (uint64_t(qy) * 0x9e3779b97f4a7c15ULL) ^ uint64_t(salt)));
}

MeshBuilder::MeshBuilder(const Eigen::Vector3d& sun, const Vec2& origin)
    : sun_(sun.normalized()), origin_(origin) {}

Rgb MeshBuilder::shade(Rgb base, const Eigen::Vector3d& normal) const {
  const Eigen::Vector3d n = normal.normalized();
  const double ambient = 0.42 + 0.12 * n.z();
  const double diffuse = sun_.z() > 0 ? 0.55 * std::max(0.0, n.dot(sun_)) : 0.0;
  const double f = ambient + diffuse;
  return {clampByte(base.r * f), clampByte(base.g * f), clampByte(base.b * f)};
}

void MeshBuilder::triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, Rgb col, bool emissive) {
  const uint8_t e = emissive ? 255 : 0;
  for (const auto* p : {&a, &b, &c})
    vertices.push_back({float(p->x()), float(p->y()), float(p->z()), col.r, col.g, col.b, e});
}

void MeshBuilder::quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       const Eigen::Vector3d& d, Rgb base, const Eigen::Vector3d& normal,
                       bool emissive) {
  const Rgb col = emissive ? base : shade(base, normal);
  triangle(a, b, c, col, emissive);
  triangle(a, c, d, col, emissive);
}

void MeshBuilder::box(const Vec2& centre, double yaw, double length, double width, double z0,
                      double z1, Rgb side, Rgb top) {
  const Vec2 f(std::cos(yaw), std::sin(yaw)), l(-f.y(), f.x());
  const double hl = 0.5 * length, hw = 0.5 * width;
  const Vec2 c[4] = {centre + hl * f + hw * l, centre - hl * f + hw * l, centre - hl * f - hw * l,
                     centre + hl * f - hw * l};
  const Vec2 normals[4] = {l, -f, -l, f};  // faces c0-c1 (left), c1-c2 (rear), c2-c3, c3-c0
  for (int i = 0; i < 4; ++i) {
    const Vec2 &a = c[i], &b = c[(i + 1) % 4];
    quad(local(a, z0), local(b, z0), local(b, z1), local(a, z1), side,
         {normals[i].x(), normals[i].y(), 0});
  }
  quad(local(c[0], z1), local(c[1], z1), local(c[2], z1), local(c[3], z1), top, {0, 0, 1});
  if (z0 > 0.05)
    quad(local(c[0], z0), local(c[1], z0), local(c[2], z0), local(c[3], z0), side, {0, 0, -1});
}

void MeshBuilder::polygon(const Polyline& points, double z, Rgb colour) {
  const Rgb col = shade(colour, {0, 0, 1});
  for (const auto& t : triangulate(points))
    triangle(local(points[t[0]], z), local(points[t[1]], z), local(points[t[2]], z), col);
}

void MeshBuilder::ribbon(const Polyline& line, double half, double z, Rgb colour) {
  if (line.size() < 2) return;
  const Polyline left = offset(line, half), right = offset(line, -half);
  for (size_t i = 0; i + 1 < line.size(); ++i)
    quad(local(left[i], z), local(right[i], z), local(right[i + 1], z), local(left[i + 1], z),
         colour, {0, 0, 1});
}

void MeshBuilder::dashes(const Polyline& line, double half, double z, double dash, double period,
                         Rgb colour) {
  if (line.size() < 2) return;
  const std::vector<double> s = arcLengths(line);
  for (double from = 0.5 * (period - dash); from < s.back(); from += period)
    ribbon(slice(line, s, from, std::min(from + dash, s.back())), half, z, colour);
}

Polyline slice(const Polyline& line, const std::vector<double>& s, double from, double to) {
  Polyline out{pointAt(line, s, from)};
  for (size_t i = 0; i < line.size(); ++i)
    if (s[i] > from + 1e-6 && s[i] < to - 1e-6) out.push_back(line[i]);
  out.push_back(pointAt(line, s, to));
  return out;
}

TiledMesh tile(const std::vector<Vertex>& tris, double size) {
  std::map<std::pair<int64_t, int64_t>, std::vector<size_t>> cells;
  for (size_t t = 0; t + 2 < tris.size(); t += 3) {
    const double cx = (tris[t].x + tris[t + 1].x + tris[t + 2].x) / 3.0;
    const double cy = (tris[t].y + tris[t + 1].y + tris[t + 2].y) / 3.0;
    cells[{int64_t(std::floor(cx / size)), int64_t(std::floor(cy / size))}].push_back(t);
  }
  TiledMesh out;
  out.vertices.reserve(tris.size());
  for (const auto& [key, list] : cells) {
    TiledMesh::Tile tile;
    tile.first = int(out.vertices.size());
    tile.lo = Eigen::Vector3f::Constant(1e30f);
    tile.hi = Eigen::Vector3f::Constant(-1e30f);
    for (size_t t : list)
      for (size_t k = 0; k < 3; ++k) {
        const Vertex& v = tris[t + k];
        out.vertices.push_back(v);
        tile.lo = tile.lo.cwiseMin(Eigen::Vector3f(v.x, v.y, v.z));
        tile.hi = tile.hi.cwiseMax(Eigen::Vector3f(v.x, v.y, v.z));
      }
    tile.count = int(out.vertices.size()) - tile.first;
    out.tiles.push_back(tile);
  }
  return out;
}

}  // namespace invd
