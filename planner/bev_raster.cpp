#include "planner/bev_raster.h"

#include <algorithm>
#include <cmath>

namespace invd {
namespace {

bool insidePolygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

void drawLine(const std::vector<Vec2>& pts, bool closed, const BevGrid& g,
              std::vector<uint8_t>* cells) {
  const size_t n = pts.size();
  for (size_t i = 0; i + (closed ? 0 : 1) < n; ++i) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[(i + 1) % n];
    const int steps = std::max(1, int(std::ceil((b - a).norm() / 0.25)));
    for (int k = 0; k <= steps; ++k) {
      int r, c;
      if (g.cellOf(a + (b - a) * (double(k) / steps), &r, &c))
        (*cells)[size_t(r * g.width + c)] = 1;
    }
  }
}

}  // namespace

bool BevGrid::cellOf(const Vec2& p, int* row, int* col) const {
  const double fc = (p.x() - x_min) / dx(), fr = (p.y() - y_min) / dy();
  if (fc < 0 || fr < 0 || fc >= width || fr >= height) return false;
  *col = int(fc);
  *row = int(fr);
  return true;
}

BevRaster rasterize(const DatasetSample& s, const BevGrid& g) {
  BevRaster out;
  out.grid = g;
  const size_t n = size_t(g.width) * size_t(g.height);
  for (auto& ch : out.cells) ch.assign(n, 0);
  out.known.fill(true);
  out.heatmap.assign(n, 0.f);
  out.boxes.assign(n * kBevBoxCode, 0.f);
  out.peaks.assign(n, 0);

  out.known[kDrivable] = !s.drivable.empty();
  if (out.known[kDrivable]) {
    std::vector<int> on(n, 0), all(n, 0);
    for (int row = 0; row < kDrivableH; ++row)
      for (int col = 0; col < kDrivableW; ++col) {
        const Vec2 p(-kRangeX + (col + 0.5) * kDrivableCell,
                     -kRangeY + (row + 0.5) * kDrivableCell);
        int r, c;
        if (!g.cellOf(p, &r, &c)) continue;
        const size_t i = size_t(r * g.width + c);
        ++all[i];
        on[i] += s.drivableAt(col, row);
      }
    for (size_t i = 0; i < n; ++i) out.cells[kDrivable][i] = all[i] > 0 && 2 * on[i] >= all[i];
  }

  for (const auto& m : s.map) {
    if (m.points.size() < 2) continue;
    const int ch = m.cls == MapClass::divider    ? kDivider
                   : m.cls == MapClass::boundary ? kBoundary
                                                 : kCrossing;
    drawLine(m.points, m.closed, g, &out.cells[size_t(ch)]);
    if (m.cls == MapClass::ped_crossing && m.closed && m.points.size() >= 3)
      for (int r = 0; r < g.height; ++r)
        for (int c = 0; c < g.width; ++c)
          if (insidePolygon(m.points, g.centre(r, c)))
            out.cells[kCrossing][size_t(r * g.width + c)] = 1;
  }

  for (const auto& a : s.agents) {
    int pr, pc;
    if (!g.cellOf(a.box.centre(), &pr, &pc)) continue;
    auto& occ = out.cells[a.cls == AgentClass::pedestrian ? kPedestrian : kVehicle];
    const std::vector<Vec2> poly = a.box.corners();
    const double reach = 0.5 * std::hypot(a.box.length, a.box.width);
    const int rr = int(std::ceil(reach / g.dy())) + 1, rc = int(std::ceil(reach / g.dx())) + 1;
    const double sigma =
        std::max(0.5, std::hypot(a.box.length / g.dx(), a.box.width / g.dy()) / 6.0);
    for (int r = std::max(0, pr - rr); r <= std::min(g.height - 1, pr + rr); ++r)
      for (int c = std::max(0, pc - rc); c <= std::min(g.width - 1, pc + rc); ++c) {
        const size_t i = size_t(r * g.width + c);
        if (insidePolygon(poly, g.centre(r, c))) occ[i] = 1;
        const double d2 = double((r - pr) * (r - pr) + (c - pc) * (c - pc));
        out.heatmap[i] = std::max(out.heatmap[i], float(std::exp(-d2 / (2 * sigma * sigma))));
      }
    const size_t i = size_t(pr * g.width + pc);
    occ[i] = 1;
    out.peaks[i] = 1;
    const Vec2 centre = g.centre(pr, pc);
    float* box = &out.boxes[i * kBevBoxCode];
    box[0] = float((a.box.x - centre.x()) / g.dx());
    box[1] = float((a.box.y - centre.y()) / g.dy());
    box[2] = float(std::log(std::max(a.box.length, 0.1)));
    box[3] = float(std::log(std::max(a.box.width, 0.1)));
    box[4] = float(std::sin(a.box.yaw));
    box[5] = float(std::cos(a.box.yaw));
    box[6] = float(a.velocity.x());
    box[7] = float(a.velocity.y());
  }
  return out;
}

std::vector<BevCentre> decodeCentres(const std::vector<float>& heatmap,
                                     const std::vector<float>& boxes, const BevGrid& g,
                                     double min_score, size_t max_count) {
  std::vector<BevCentre> out;
  const int w = g.width, h = g.height;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const int i = r * w + c;
      const float v = heatmap[size_t(i)];
      bool peak = v >= min_score;
      for (int nr = std::max(0, r - 1); peak && nr <= std::min(h - 1, r + 1); ++nr)
        for (int nc = std::max(0, c - 1); peak && nc <= std::min(w - 1, c + 1); ++nc) {
          const int n = nr * w + nc;
          const float u = heatmap[size_t(n)];
          if (u > v || (u == v && n < i)) peak = false;
        }
      if (!peak) continue;
      const float* code = &boxes[size_t(i) * kBevBoxCode];
      const Vec2 centre = g.centre(r, c);
      BevCentre a;
      a.box.x = centre.x() + code[0] * g.dx();
      a.box.y = centre.y() + code[1] * g.dy();
      a.box.length = std::exp(code[2]);
      a.box.width = std::exp(code[3]);
      a.box.yaw = std::atan2(code[4], code[5]);
      a.velocity = {code[6], code[7]};
      a.score = v;
      out.push_back(a);
    }
  std::stable_sort(out.begin(), out.end(),
                   [](const BevCentre& a, const BevCentre& b) { return a.score > b.score; });
  if (out.size() > max_count) out.resize(max_count);
  return out;
}

}  // namespace invd
