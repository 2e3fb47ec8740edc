// writeAblatePage (html_report.h): the report.html of `invdrive ablate`.
#include <cmath>
#include <sstream>

#include "sim/world/atomic_file.h"
#include "tools/report/html_common.h"
#include "tools/report/html_report.h"

namespace invd {
namespace {

std::string td(const nlohmann::json& v) {
  return "<td data-v=\"" + sortValue(v) + "\">" + htmlFigure(v) + "</td>";
}

std::string intervalTd(const nlohmann::json& d, bool lower_is_better) {
  if (!d.is_object()) return "<td data-v=\"\">–</td>";
  const auto diff = d.value("diff", nlohmann::json()), lo = d.value("ci_low", nlohmann::json()),
             hi = d.value("ci_high", nlohmann::json());
  std::string cls;
  if (lo.is_number() && hi.is_number() && (lo.get<double>() > 0 || hi.get<double>() < 0))
    cls = " class=\"" + std::string((lo.get<double>() > 0) != lower_is_better ? "good" : "bad") +
          "\"";
  return "<td data-v=\"" + sortValue(diff) + "\"" + cls + ">" + htmlFigure(diff) + " [" +
         htmlFigure(lo) + ", " + htmlFigure(hi) + "]</td>";
}

}  // namespace

std::string writeAblatePage(const nlohmann::json& t, const std::string& out) {
  const std::string name = t.value("name", std::string("table2"));
  const auto& b = t.value("bootstrap", nlohmann::json::object());
  const int pct = int(std::lround(100 * b.value("confidence", 0.95)));
  std::ostringstream h;
  h << htmlPageStart("ablation " + name);
  h << "<h1>Ablation " << htmlEscape(name) << "</h1>\n<p class=\"meta\">Means over training seeds "
    << htmlEscape(t.value("seeds", nlohmann::json::array()).dump()) << "; closed loop on "
    << htmlEscape(t.value("suite", std::string())) << "; differences are row − "
    << htmlEscape(t.value("full", std::string())) << " with a " << pct
    << " % interval from a hierarchical bootstrap (" << b.value("resamples", 0)
    << " resamples: training seeds, then (scenario, seed) pairs).</p>\n"
    << "<figure><img src=\"table2.png\" alt=\"ablation chart\"></figure>\n";

  const char* ol[] = {"l2_1s",  "l2_2s",   "l2_3s",   "l2_avg", "col_1s",      "col_2s",
                      "col_3s", "col_avg", "map_map", "det_ap", "smooth_plan", "smooth_map"};
  const char* cl[] = {"driving_score", "success_rate", "route_completion", "collisions_per_km",
                      "planner_ms"};
  h << "<h2>Figures</h2>\n<table id=\"figures\" class=\"sortable\"><thead><tr>"
       "<th class=\"text\">row</th><th class=\"text\">switches</th>"
       "<th data-type=\"num\">seeds done</th>";
  for (const char* k : ol) h << "<th data-type=\"num\">" << k << "</th>";
  for (const char* k : cl) h << "<th data-type=\"num\">" << k << "</th>";
  h << "</tr></thead><tbody>\n";
  for (const auto& r : t.value("rows", nlohmann::json::array())) {
    const auto& s = r.value("switches", nlohmann::json::object());
    std::string sw = s.value("attention_mode", nlohmann::json()).is_string()
                         ? s["attention_mode"].get<std::string>()
                         : "?";
    for (const char* k : {"perception_intra", "prediction_intra", "planning_intra"})
      if (s.value(k, false)) sw += std::string(" ") + std::string(k).substr(0, 4);
    h << "<tr><td>" << htmlEscape(r.value("label", std::string()))
      << (r.value("full", false) ? " <b>(full)</b>" : "") << "</td><td class=\"text\">"
      << htmlEscape(sw) << "</td>" << td(r["seeds_done"].value("closed_loop", 0));
    for (const char* k : ol) h << td(r["open_loop"].value(k, nlohmann::json()));
    for (const char* k : cl) h << td(r["closed_loop"].value(k, nlohmann::json()));
    h << "</tr>\n";
  }
  h << "</tbody></table>\n<h2>Difference from the full model</h2>\n"
       "<table id=\"diffs\" class=\"sortable\"><thead><tr><th class=\"text\">row</th>";
  for (const char* k : {"driving_score", "success_rate", "route_completion", "collisions_per_km"})
    h << "<th data-type=\"num\">Δ " << k << " [" << pct << " % CI]</th>";
  for (const char* k : {"l2_avg", "col_avg", "map_map"})
    h << "<th data-type=\"num\">Δ " << k << "</th>";
  h << "</tr></thead><tbody>\n";
  for (const auto& r : t.value("rows", nlohmann::json::array())) {
    if (r.value("full", false)) continue;
    h << "<tr><td>" << htmlEscape(r.value("label", std::string())) << "</td>";
    for (const char* k : {"driving_score", "success_rate", "route_completion", "collisions_per_km"})
      h << intervalTd(r["diff"].value(k, nlohmann::json()), std::string(k) == "collisions_per_km");
    const auto ci = r.value("open_loop_ci", nlohmann::json::object());
    for (const char* k : {"l2_avg", "col_avg", "map_map"})
      h << (ci.contains(k) ? intervalTd(ci[k], true)
                           : td(r["open_loop_diff"].value(k, nlohmann::json())));
    h << "</tr>\n";
  }
  // The open-loop figures with per-sample parts: intervals over training seeds, then samples.
  const char* geometry[] = {"smooth_map",         "map_chamfer",      "smooth_plan",
                            "plan_jerk",          "plan_oscillation", "motion_jerk",
                            "motion_oscillation", "min_ade",          "min_fde"};
  bool any = false;
  for (const auto& r : t.value("rows", nlohmann::json::array()))
    any = any || !r.value("open_loop_ci", nlohmann::json::object()).empty();
  if (any) {
    h << "</tbody></table>\n<h2>Geometry and motion, row − full [" << pct
      << " % CI over training seeds, then evaluation samples]</h2>\n"
         "<table id=\"geometry\" class=\"sortable\"><thead><tr><th class=\"text\">row</th>";
    for (const char* k : geometry) h << "<th data-type=\"num\">Δ " << k << "</th>";
    h << "</tr></thead><tbody>\n";
    for (const auto& r : t.value("rows", nlohmann::json::array())) {
      const auto ci = r.value("open_loop_ci", nlohmann::json::object());
      if (r.value("full", false) || ci.empty()) continue;
      h << "<tr><td>" << htmlEscape(r.value("label", std::string())) << "</td>";
      for (const char* k : geometry) h << intervalTd(ci.value(k, nlohmann::json()), true);
      h << "</tr>\n";
    }
  }
  h << "</tbody></table>\n<p class=\"meta\">Green / red: the interval excludes 0 in the "
       "row's favour / against it (collisions per km, L2, collision rate and the geometric "
       "figures: lower is better).</p>\n<h2>Wall time, "
       "s</h2>\n"
       "<table id=\"times\" class=\"sortable\"><thead><tr><th class=\"text\">row</th>"
       "<th data-type=\"num\">training</th><th data-type=\"num\">open loop</th>"
       "<th data-type=\"num\">closed loop</th><th "
       "data-type=\"num\">total</th></tr></thead><tbody>\n";
  for (const auto& r : t.value("rows", nlohmann::json::array())) {
    h << "<tr><td>" << htmlEscape(r.value("label", std::string())) << "</td>";
    for (const char* k : {"train", "open_loop", "closed_loop", "total"})
      h << td(r["time_s"].value(k, nlohmann::json()));
    h << "</tr>\n";
  }
  h << "</tbody></table>\n" << htmlPageEnd();
  const std::string path = out + "/report.html";
  writeFileAtomically(path, h.str());
  return path;
}

}  // namespace invd
