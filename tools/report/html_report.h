// The report a person looks at: one self-contained HTML page (report.html) per run and per
// comparison. Static, no network: inline style, script and charts; images and videos by
// relative path inside the output folder, so the folder can be copied and opened anywhere.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace invd {

// DIR/report.html from DIR/results.json and, per run, DIR/traces/STEM.json,
// DIR/report_files/STEM.bev.png and DIR/videos/STEM.mp4 where they exist (a missing one is
// said on the page). Returns the page's path; throws std::runtime_error when results.json is
// not readable.
std::string writeRunPage(const std::string& dir);

// OUT/report.html of `invdrive compare`: `comparison` is compareRuns' result for the runs in
// results files a and b (their folders hold the BEV thumbnails, copied into
// OUT/report_files/a/ and OUT/report_files/b/). Returns the page's path.
std::string writeComparePage(const nlohmann::json& comparison, const std::string& a_results,
                             const std::string& b_results, const std::string& out);

// OUT/report.html of `invdrive ablate` from its table (tools/ablate.h ablationTable), with the
// chart OUT/table2.png. Returns the page's path.
std::string writeAblatePage(const nlohmann::json& table, const std::string& out);

}  // namespace invd
