// A bird's-eye thumbnail of a driven path over the map (world frame, north up, OpenCV BGR) with
// infraction markers, for the HTML report.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/world/types.h"

namespace invd {

struct PathMarker {
  Vec2 at{0, 0};
  std::string type;  // collision, off_road, red_light, wrong_way, route_deviation
};

struct ThumbnailStyle {
  int size = 320;          // the square image's side, px
  double margin_m = 20;    // map shown around the path
  double min_span_m = 60;  // smallest square side, m (a short or empty path)
};

// The BGR colour each marker type is drawn in (the report's legend uses the same).
cv::Scalar markerColour(const std::string& type);

// Drivable area, map elements, the planned route (thin), the driven path (start green, end
// white) and the markers, in a square that holds route, path and markers with the margin
// around them (so two runs of one scenario share the view).
cv::Mat drawPathThumbnail(const DrivableArea& area, const std::vector<MapElement>& elements,
                          const std::vector<Vec2>& path, const std::vector<PathMarker>& markers,
                          const std::vector<Vec2>& route = {}, const ThumbnailStyle& style = {});

// PNG bytes of an image (throws std::runtime_error when encoding fails).
std::string encodePng(const cv::Mat& image);

}  // namespace invd
