#include "sim/world/polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace invd {

std::vector<double> arcLengths(const Polyline& line) {
  std::vector<double> s(line.size(), 0.0);
  for (size_t i = 1; i < line.size(); ++i) s[i] = s[i - 1] + (line[i] - line[i - 1]).norm();
  return s;
}

double length(const Polyline& line) {
  double total = 0;
  for (size_t i = 1; i < line.size(); ++i) total += (line[i] - line[i - 1]).norm();
  return total;
}

Projection project(const Polyline& line, const std::vector<double>& s, const Vec2& p, size_t first,
                   size_t last) {
  Projection best;
  if (line.size() < 2) {
    if (!line.empty()) best.lateral = (p - line[0]).norm();
    return best;
  }
  if (last == 0 || last > line.size() - 1) last = line.size() - 1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = first; i < last; ++i) {
    const Vec2 a = line[i], d = line[i + 1] - a;
    const double len2 = d.squaredNorm();
    double t = len2 > 1e-12 ? (p - a).dot(d) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 foot = a + t * d;
    const double d2 = (p - foot).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best.segment = i;
      best.s = s[i] + t * std::sqrt(len2);
      const double cross = d.x() * (p - a).y() - d.y() * (p - a).x();
      best.lateral = std::copysign(std::sqrt(d2), cross);
    }
  }
  return best;
}

static size_t segmentAt(const std::vector<double>& s, double at) {
  auto it = std::upper_bound(s.begin(), s.end(), at);
  size_t i = it == s.begin() ? 0 : size_t(it - s.begin()) - 1;
  return std::min(i, s.size() - 2);
}

Vec2 pointAt(const Polyline& line, const std::vector<double>& s, double at) {
  if (line.size() == 1) return line[0];
  const size_t i = segmentAt(s, at);
  const double len = s[i + 1] - s[i];
  const double t = len > 1e-12 ? std::clamp((at - s[i]) / len, 0.0, 1.0) : 0.0;
  if (at > s.back()) {  // extrapolate along the last segment
    const Vec2 d = (line[i + 1] - line[i]) / std::max(len, 1e-12);
    return line.back() + (at - s.back()) * d;
  }
  return line[i] + t * (line[i + 1] - line[i]);
}

double headingAt(const Polyline& line, const std::vector<double>& s, double at) {
  if (line.size() < 2) return 0;
  size_t i = segmentAt(s, at);
  while (i + 1 < line.size() && (line[i + 1] - line[i]).squaredNorm() < 1e-12) ++i;
  if (i + 1 >= line.size()) i = line.size() - 2;
  const Vec2 d = line[i + 1] - line[i];
  return std::atan2(d.y(), d.x());
}

Polyline offset(const Polyline& line, double distance) {
  Polyline out;
  if (line.size() < 2) return line;
  out.reserve(line.size());
  for (size_t i = 0; i < line.size(); ++i) {
    Vec2 d_prev = i > 0 ? (line[i] - line[i - 1]).normalized() : Vec2::Zero();
    Vec2 d_next = i + 1 < line.size() ? (line[i + 1] - line[i]).normalized() : Vec2::Zero();
    Vec2 d = d_prev + d_next;
    if (d.squaredNorm() < 1e-12) d = d_next.squaredNorm() > 0 ? d_next : d_prev;
    d.normalize();
    const Vec2 n(-d.y(), d.x());
    // Keep the offset distance at mitred corners (bounded for sharp turns).
    double scale = 1.0;
    if (i > 0 && i + 1 < line.size()) {
      const Vec2 n_next(-d_next.y(), d_next.x());
      scale = 1.0 / std::max(0.5, n.dot(n_next));
    }
    out.push_back(line[i] + distance * scale * n);
  }
  return out;
}

Polyline resample(const Polyline& line, size_t n) {
  Polyline out;
  if (line.empty() || n == 0) return out;
  const std::vector<double> s = arcLengths(line);
  for (size_t k = 0; k < n; ++k) {
    const double at = n == 1 ? 0.0 : s.back() * double(k) / double(n - 1);
    out.push_back(pointAt(line, s, at));
  }
  return out;
}

Polyline resampleClosed(const Polyline& polygon, size_t n) {
  if (polygon.size() < 2) return polygon;
  Polyline ring = polygon;
  ring.push_back(polygon.front());
  Polyline out = resample(ring, n + 1);
  out.pop_back();
  return out;
}

std::vector<Polyline> clipToBox(const Polyline& line, const Vec2& lo, const Vec2& hi) {
  std::vector<Polyline> parts;
  Polyline current;
  auto flush = [&] {
    if (current.size() >= 2) parts.push_back(current);
    current.clear();
  };
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 a = line[i], d = line[i + 1] - a;
    double t0 = 0, t1 = 1;
    bool visible = true;
    const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
    const double q[4] = {a.x() - lo.x(), hi.x() - a.x(), a.y() - lo.y(), hi.y() - a.y()};
    for (int k = 0; k < 4 && visible; ++k) {
      if (std::abs(p[k]) < 1e-12) {
        visible = q[k] >= 0;
      } else {
        const double r = q[k] / p[k];
        if (p[k] < 0)
          t0 = std::max(t0, r);
        else
          t1 = std::min(t1, r);
        visible = t0 <= t1;
      }
    }
    if (!visible) {
      flush();
      continue;
    }
    const Vec2 s = a + t0 * d, e = a + t1 * d;
    if (current.empty() || (current.back() - s).norm() > 1e-9) {
      flush();
      current.push_back(s);
    }
    current.push_back(e);
    if (t1 < 1) flush();
  }
  flush();
  return parts;
}

Polyline clipPolygonToBox(const Polyline& polygon, const Vec2& lo, const Vec2& hi) {
  Polyline out = polygon;
  for (int edge = 0; edge < 4 && !out.empty(); ++edge) {
    const int axis = edge / 2;
    const bool is_min = edge % 2 == 0;
    const double bound = is_min ? lo[axis] : hi[axis];
    auto inside = [&](const Vec2& p) { return is_min ? p[axis] >= bound : p[axis] <= bound; };
    Polyline in = out;
    out.clear();
    for (size_t i = 0; i < in.size(); ++i) {
      const Vec2 cur = in[i], prev = in[(i + in.size() - 1) % in.size()];
      const auto cross = [&] {
        const double t = (bound - prev[axis]) / (cur[axis] - prev[axis]);
        return Vec2(prev + t * (cur - prev));
      };
      if (inside(cur)) {
        if (!inside(prev)) out.push_back(cross());
        out.push_back(cur);
      } else if (inside(prev)) {
        out.push_back(cross());
      }
    }
  }
  return out.size() >= 3 ? out : Polyline{};
}

double curvatureAt(const Polyline& line, const std::vector<double>& s, double at, double ds) {
  // Turning angle between the chords before and after `at`, over half the window each.
  const double a = std::max(0.0, at - 0.5 * ds), b = std::min(s.back(), at + 0.5 * ds);
  if (b - a < 1e-6) return 0.0;
  const double m = 0.5 * (a + b);
  const Vec2 pa = pointAt(line, s, a), pm = pointAt(line, s, m), pb = pointAt(line, s, b);
  const double h0 = std::atan2(pm.y() - pa.y(), pm.x() - pa.x());
  const double h1 = std::atan2(pb.y() - pm.y(), pb.x() - pm.x());
  ds = 0.5 * (b - a);
  double d = h1 - h0;
  while (d > 3.14159265358979) d -= 2 * 3.14159265358979;
  while (d < -3.14159265358979) d += 2 * 3.14159265358979;
  return d / ds;
}

}  // namespace invd
