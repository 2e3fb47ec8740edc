#include "tools/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace invd {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string tickLabel(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-9 ? 0.0 : v);
  return buf;
}

// A round step giving about `n` ticks over [lo, hi].
double niceStep(double lo, double hi, int n) {
  const double raw = std::max(1e-9, (hi - lo) / n);
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

}  // namespace

std::string htmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  return out;
}

std::string timeSeriesSvg(const std::vector<double>& t, const std::vector<SvgSeries>& series,
                          const std::string& y_label, const std::vector<SvgEvent>& events,
                          int width, int height, size_t max_points) {
  const double left = 40, right = 8, top = 16, bottom = 22;
  const double pw = width - left - right, ph = height - top - bottom;
  double t0 = t.empty() ? 0 : t.front(), t1 = t.empty() ? 1 : t.back();
  if (t1 <= t0) t1 = t0 + 1;
  double lo = 0, hi = 0;
  for (const SvgSeries& s : series)
    for (double v : s.values)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (hi - lo < 1e-6) hi = lo + 1;
  const double ys = niceStep(lo, hi, 4);
  lo = std::floor(lo / ys) * ys;
  hi = std::ceil(hi / ys) * ys;
  auto X = [&](double v) { return left + (v - t0) / (t1 - t0) * pw; };
  auto Y = [&](double v) { return top + (hi - v) / (hi - lo) * ph; };
  std::string s = "<svg class=\"plot\" width=\"" + std::to_string(width) + "\" height=\"" +
                  std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " +
                  std::to_string(height) + "\">";
  s += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(pw) + "\" height=\"" +
       num(ph) + "\" fill=\"#fafafa\" stroke=\"#ccc\"/>";
  for (double v = lo; v <= hi + 1e-9; v += ys) {
    s += "<line x1=\"" + num(left) + "\" x2=\"" + num(left + pw) + "\" y1=\"" + num(Y(v)) +
         "\" y2=\"" + num(Y(v)) + "\" stroke=\"" + (std::abs(v) < 1e-9 ? "#999" : "#e4e4e4") +
         "\"/>";
    s += "<text x=\"" + num(left - 4) + "\" y=\"" + num(Y(v) + 3) +
         "\" text-anchor=\"end\" font-size=\"9\">" + tickLabel(v) + "</text>";
  }
  const double ts = niceStep(t0, t1, 6);
  for (double v = std::ceil(t0 / ts) * ts; v <= t1 + 1e-9; v += ts)
    s += "<text x=\"" + num(X(v)) + "\" y=\"" + num(top + ph + 12) +
         "\" text-anchor=\"middle\" font-size=\"9\">" + tickLabel(v) + "</text>";
  s += "<text x=\"" + num(left + pw) + "\" y=\"" + num(height - 1.0) +
       "\" text-anchor=\"end\" font-size=\"9\">t (s)</text>";
  s += "<text x=\"2\" y=\"10\" font-size=\"9\">" + htmlEscape(y_label) + "</text>";
  for (const SvgEvent& e : events) {
    s += "<line x1=\"" + num(X(e.t)) + "\" x2=\"" + num(X(e.t)) + "\" y1=\"" + num(top) +
         "\" y2=\"" + num(top + ph) + "\" stroke=\"" + htmlEscape(e.colour) +
         "\" stroke-width=\"1.5\"><title>" + htmlEscape(e.label) + "</title></line>";
  }
  const size_t n = t.size();
  const size_t stride = std::max<size_t>(1, (n + max_points - 1) / std::max<size_t>(1, max_points));
  double legend_x = left + 6;
  for (const SvgSeries& ser : series) {
    std::string pts;
    for (size_t i = 0; i < n && i < ser.values.size(); i += stride) {
      if (!std::isfinite(ser.values[i])) continue;
      pts += num(X(t[i])) + "," + num(Y(ser.values[i])) + " ";
    }
    const size_t last = std::min(n, ser.values.size());
    if (last > 0 && (last - 1) % stride != 0 && std::isfinite(ser.values[last - 1]))
      pts += num(X(t[last - 1])) + "," + num(Y(ser.values[last - 1]));
    s += "<polyline fill=\"none\" stroke=\"" + htmlEscape(ser.colour) + "\" stroke-width=\"1.5\"" +
         (ser.dashed ? " stroke-dasharray=\"4 3\"" : "") + " points=\"" + pts + "\"/>";
    s += "<line x1=\"" + num(legend_x) + "\" x2=\"" + num(legend_x + 14) + "\" y1=\"" +
         num(top - 6) + "\" y2=\"" + num(top - 6) + "\" stroke=\"" + htmlEscape(ser.colour) +
         "\" stroke-width=\"2\"" + (ser.dashed ? " stroke-dasharray=\"4 3\"" : "") + "/>";
    s += "<text x=\"" + num(legend_x + 17) + "\" y=\"" + num(top - 3) + "\" font-size=\"9\">" +
         htmlEscape(ser.label) + "</text>";
    legend_x += 24 + 5.5 * double(ser.label.size());
  }
  return s + "</svg>";
}

std::string scatterSvg(const std::vector<SvgPoint>& points, const std::string& x_label,
                       const std::string& y_label, int size) {
  const double m = 36, p = size - m - 10;
  auto X = [&](double v) { return m + std::clamp(v, 0.0, 1.0) * p; };
  auto Y = [&](double v) { return 10 + (1 - std::clamp(v, 0.0, 1.0)) * p; };
  std::string s = "<svg class=\"scatter\" width=\"" + std::to_string(size) + "\" height=\"" +
                  std::to_string(size) + "\" viewBox=\"0 0 " + std::to_string(size) + " " +
                  std::to_string(size) + "\">";
  s += "<rect x=\"" + num(m) + "\" y=\"10\" width=\"" + num(p) + "\" height=\"" + num(p) +
       "\" fill=\"#fafafa\" stroke=\"#ccc\"/>";
  for (double v = 0; v <= 1.0001; v += 0.25) {
    s += "<text x=\"" + num(X(v)) + "\" y=\"" + num(10 + p + 12) +
         "\" text-anchor=\"middle\" font-size=\"9\">" + tickLabel(v) + "</text>";
    s += "<text x=\"" + num(m - 4) + "\" y=\"" + num(Y(v) + 3) +
         "\" text-anchor=\"end\" font-size=\"9\">" + tickLabel(v) + "</text>";
  }
  s += "<line x1=\"" + num(X(0)) + "\" y1=\"" + num(Y(0)) + "\" x2=\"" + num(X(1)) + "\" y2=\"" +
       num(Y(1)) + "\" stroke=\"#aaa\" stroke-dasharray=\"4 3\"/>";
  for (const SvgPoint& pt : points)
    s += "<circle cx=\"" + num(X(pt.x)) + "\" cy=\"" + num(Y(pt.y)) +
         "\" r=\"4\" fill=\"#1f77b4\" fill-opacity=\"0.6\" stroke=\"#124\"><title>" +
         htmlEscape(pt.label) + "</title></circle>";
  s += "<text x=\"" + num(m + p / 2) + "\" y=\"" + num(size - 2.0) +
       "\" text-anchor=\"middle\" font-size=\"10\">" + htmlEscape(x_label) + "</text>";
  s += "<text x=\"10\" y=\"" + num(10 + p / 2) + "\" font-size=\"10\" text-anchor=\"middle\" " +
       "transform=\"rotate(-90 10 " + num(10 + p / 2) + ")\">" + htmlEscape(y_label) + "</text>";
  return s + "</svg>";
}

}  // namespace invd
