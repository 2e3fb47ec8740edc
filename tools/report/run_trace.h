// A compact trace of one closed-loop run for the HTML report: the ego's path, speed,
// acceleration and speed limit per tick, and where each infraction began.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/metrics/records.h"
#include "sim/world/types.h"

namespace invd {

// Where an infraction began: type is collision, off_road, red_light, wrong_way or
// route_deviation; detail names the agent of a collision (and whether it was at fault).
struct TraceMarker {
  std::string type;
  double t = 0, x = 0, y = 0;
  std::string detail;
};

struct RunTrace {
  std::vector<double> t, x, y, yaw, speed, accel, speed_limit;  // one entry per tick
  std::vector<TraceMarker> markers;                             // in time order
  std::string ended_by;
};

// The trace of a record: acceleration by finite differences of speed; a marker at the first
// tick of every collision, off-road, red-light and wrong-way event, and where the ego left the
// corridor for good when the drive ended by route deviation.
RunTrace traceOf(const RunRecord& record);

// Columns rounded to millimetres and milliseconds, so the same run gives the same bytes.
nlohmann::json traceJson(const RunTrace& trace);
// Throws std::runtime_error when the JSON is not a trace (columns of different lengths).
RunTrace traceFromJson(const nlohmann::json& j);

// DIR/traces/NAME__sSEED.json, and the run's BEV thumbnail DIR/report_files/NAME__sSEED.bev.png.
std::string tracePath(const std::string& dir, const std::string& stem);
std::string thumbnailPath(const std::string& dir, const std::string& stem);

// Writes both files of a run atomically (the thumbnail drawn over the drivable area and map
// elements, with the planned `route` from where the drive began); throws std::runtime_error when
// one cannot be written.
void writeTraceFiles(const std::string& dir, const std::string& stem, const RunRecord& record,
                     const DrivableArea& drivable, const std::vector<MapElement>& elements,
                     const Polyline& route = {});

}  // namespace invd
