// Small inline SVG charts for the HTML report: time series (speed, acceleration) and a scatter
// of per-scenario scores; plain markup, no scripts.
#pragma once

#include <string>
#include <vector>

namespace invd {

struct SvgSeries {
  std::vector<double> values;  // one per time
  std::string label, colour;   // colour: any CSS colour
  bool dashed = false;
};

struct SvgEvent {  // a vertical line at a time, e.g. an infraction
  double t = 0;
  std::string label, colour;
};

// Lines of `series` over `t` with axes, ticks, a legend and the events; y spans the values
// (and 0). Long series are thinned to about `max_points` points.
std::string timeSeriesSvg(const std::vector<double>& t, const std::vector<SvgSeries>& series,
                          const std::string& y_label, const std::vector<SvgEvent>& events = {},
                          int width = 380, int height = 150, size_t max_points = 400);

struct SvgPoint {
  double x = 0, y = 0;
  std::string label;  // tooltip
};

// Points in [0, 1] x [0, 1] with the diagonal y = x.
std::string scatterSvg(const std::vector<SvgPoint>& points, const std::string& x_label,
                       const std::string& y_label, int size = 320);

// Escapes &, <, >, " and ' for HTML text and attribute values.
std::string htmlEscape(const std::string& s);

}  // namespace invd
