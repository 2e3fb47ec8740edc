// writeRunPage (html_report.h): a run's report.html.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/world/atomic_file.h"
#include "tools/report/html_common.h"
#include "tools/report/html_report.h"
#include "tools/report/results.h"
#include "tools/report/run_trace.h"

namespace invd {
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kColumns{"driving_score",  "route_completion", "cls",
                                        "success",        "collisions",       "at_fault_collisions",
                                        "off_road",       "red_light",        "wrong_way",
                                        "progress_ratio", "min_ttc",          "comfort",
                                        "planner_faults"};
const std::vector<std::string> kCards{"driving_score", "route_completion",  "success_rate",
                                      "cls",           "collisions_per_km", "off_road",
                                      "red_light",     "wrong_way",         "progress_ratio",
                                      "comfort",       "planner_fault_rate"};

std::string stemOf(const nlohmann::json& s) {
  return s.value("name", std::string("?")) + "__s" + std::to_string(s.value("seed", 0LL));
}

nlohmann::json figure(const nlohmann::json& s, const std::string& key) {
  const auto m = s.value("metrics", nlohmann::json());
  return m.is_object() ? m.value(key, nlohmann::json()) : nlohmann::json();
}

bool succeeded(const nlohmann::json& s) {
  const auto v = figure(s, "success");
  return s.value("status", "") == "ok" &&
         ((v.is_boolean() && v.get<bool>()) || (v.is_number() && v.get<double>() > 0.5));
}

std::string weightsName(const nlohmann::json& results) {
  const auto w = results.value("weights", nlohmann::json());
  return w.is_string() && !w.get<std::string>().empty()
             ? fs::path(w.get<std::string>()).filename().string()
             : "none";
}

std::string errorText(const nlohmann::json& s) {
  return scrubPaths(s.value("error_kind", std::string("error")) + ": " +
                    s.value("error", std::string()));
}

std::string runsTable(const std::vector<nlohmann::json>& scenarios) {
  std::ostringstream h;
  h << "<div class=\"controls\"><input type=\"search\" data-filter=\"runs\" "
       "placeholder=\"filter: name, status, ended_by …\"> <label><input type=\"checkbox\" "
       "data-unsuccessful=\"runs\"> unsuccessful only</label> <span id=\"runs-count\" "
       "class=\"meta\"></span></div>\n";
  h << "<table id=\"runs\" class=\"sortable\" data-selftest=\"1\"><thead><tr>"
       "<th class=\"text\" data-key=\"name\">scenario</th><th data-type=\"num\" "
       "data-key=\"seed\">seed</th><th class=\"text\" data-key=\"status\">status</th>"
       "<th class=\"text\" data-key=\"ended_by\">ended_by</th>";
  for (const auto& c : kColumns)
    h << "<th data-type=\"num\" data-key=\"" << c << "\">" << c << "</th>";
  h << "</tr></thead><tbody>\n";
  for (const auto& s : scenarios) {
    const std::string stem = stemOf(s);
    const bool failed = s.value("status", "") != "ok";
    std::string cls = failed ? "failed unsuccessful" : (succeeded(s) ? "" : "unsuccessful");
    h << "<tr data-key=\"" << htmlEscape(stem) << "\""
      << (cls.empty() ? "" : " class=\"" + cls + "\"") << "><td><a href=\"#" << htmlEscape(stem)
      << "\">" << htmlEscape(s.value("name", "?")) << "</a></td><td data-v=\""
      << s.value("seed", 0LL) << "\">" << s.value("seed", 0LL) << "</td><td class=\"text\""
      << (failed ? " title=\"" + htmlEscape(errorText(s)) + "\"" : "") << ">"
      << htmlEscape(s.value("status", "?")) << "</td><td class=\"text\">"
      << htmlEscape(s.value("ended_by", "–")) << "</td>";
    for (const auto& c : kColumns) {
      const auto v = figure(s, c);
      h << "<td data-v=\"" << sortValue(v) << "\">" << htmlFigure(v) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</tbody></table>\n";
  return h.str();
}

std::string metres(const nlohmann::json& s) {
  const auto v = s.value("route_length_m", nlohmann::json());
  if (!v.is_number()) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f m", v.get<double>());
  return buf;
}

std::string markerLine(const RunTrace& tr) {
  if (tr.markers.empty()) return "<p class=\"meta\">No infraction.</p>";
  std::string s = "<p>";
  for (const TraceMarker& m : tr.markers) {
    char t[32];
    std::snprintf(t, sizeof t, "%.1f", m.t);
    s += "<span class=\"marker\" style=\"background:" + markerCss(m.type) + "\"></span>" +
         htmlEscape(markerLabel(m.type)) + " at " + t + " s" +
         (m.detail.empty() ? "" : " (" + htmlEscape(m.detail) + ")");
  }
  return s + "</p>";
}

std::string runSection(const std::string& dir, const nlohmann::json& s) {
  const std::string stem = stemOf(s);
  const bool failed = s.value("status", "") != "ok";
  std::ostringstream h;
  h << "<section class=\"run" << (failed ? " failed" : "") << "\" id=\"" << htmlEscape(stem)
    << "\"><h3>" << htmlEscape(s.value("name", "?")) << " <span class=\"meta\">seed "
    << s.value("seed", 0LL) << "</span></h3>\n<p>status <b>" << htmlEscape(s.value("status", "?"))
    << "</b>, ended by <b>" << htmlEscape(s.value("ended_by", "–")) << "</b>; driving score "
    << htmlFigure(figure(s, "driving_score")) << ", route completion "
    << htmlFigure(figure(s, "route_completion")) << " of a " << metres(s) << " route, CLS "
    << htmlFigure(figure(s, "cls")) << "</p>\n";
  if (failed) h << "<p class=\"error\">" << htmlEscape(errorText(s)) << "</p>\n";
  if (s.contains("first_planner_fault"))
    h << "<p class=\"error\">first planner fault: "
      << htmlEscape(scrubPaths(s.value("first_planner_fault", std::string()))) << "</p>\n";
  for (const auto& e : s.value("events", nlohmann::json::array()))
    if (e.value("status", "") == "skipped")
      h << "<p class=\"meta\">event " << htmlEscape(e.value("type", "")) << " at "
        << htmlFigure(e.value("at", nlohmann::json()))
        << " s skipped: " << htmlEscape(scrubPaths(e.value("reason", std::string()))) << "</p>\n";

  RunTrace tr;
  std::string trace_note;
  const std::string trace_file = tracePath(dir, stem);
  if (fs::exists(trace_file)) {
    try {
      tr = traceFromJson(readJsonFile(trace_file));
    } catch (const std::exception& e) {
      trace_note = "trace unreadable: " + scrubPaths(e.what());
    }
  } else {
    trace_note = "no trace written for this run";
  }
  h << "<div class=\"media\">";
  if (fs::exists(thumbnailPath(dir, stem)))
    h << "<figure><img class=\"bev\" src=\"report_files/" << htmlEscape(stem)
      << ".bev.png\" alt=\"BEV of " << htmlEscape(stem)
      << "\" width=\"320\" height=\"320\"><figcaption>driven path, north up</figcaption></figure>";
  else
    h << "<figure><p class=\"meta\">no BEV thumbnail</p></figure>";
  if (trace_note.empty() && !tr.t.empty()) {
    std::vector<SvgEvent> events;
    for (const TraceMarker& m : tr.markers)
      events.push_back({m.t, markerLabel(m.type), markerCss(m.type)});
    h << "<figure><div class=\"plots\">"
      << timeSeriesSvg(
             tr.t,
             {{tr.speed, "speed", "#1f77b4"}, {tr.speed_limit, "speed limit", "#d62728", true}},
             "m/s", events)
      << timeSeriesSvg(tr.t, {{tr.accel, "acceleration", "#2ca02c"}}, "m/s²", events)
      << "</div><figcaption>speed and acceleration; vertical lines: "
         "infractions</figcaption></figure>";
  } else if (!trace_note.empty()) {
    h << "<figure><p class=\"meta\">" << htmlEscape(trace_note) << "</p></figure>";
  }
  if (fs::exists(dir + "/videos/" + stem + ".mp4"))
    h << "<figure><video controls preload=\"metadata\" src=\"videos/" << htmlEscape(stem)
      << ".mp4#t=0.5\"></video><figcaption>cameras, BEV and HUD</figcaption></figure>";
  h << "</div>\n";
  if (trace_note.empty()) h << markerLine(tr) << "\n";
  h << "</section>\n";
  return h.str();
}

}  // namespace

std::string writeRunPage(const std::string& dir) {
  const nlohmann::json results = readJsonFile(dir + "/results.json");
  const auto scenarios =
      results.value("scenarios", nlohmann::json::array()).get<std::vector<nlohmann::json>>();
  const auto agg = results.value("aggregate", nlohmann::json::object());
  const std::string suite = results.value("suite", std::string("?")),
                    planner = results.value("planner", std::string("?"));
  std::ostringstream h;
  h << htmlPageStart(suite + " — " + planner);
  h << "<h1>" << htmlEscape(suite) << " — " << htmlEscape(planner) << "</h1>\n<p class=\"meta\">"
    << "weights " << htmlEscape(weightsName(results)) << "; " << agg.value("scenarios_ok", 0)
    << " runs ok, " << agg.value("scenarios_error", 0) << " failed";
  if (results.value("privileged", false))
    h << "; <b>privileged</b> (the planner reads the ground-truth scene)";
  const auto prov = results.value("provenance", nlohmann::json());
  if (prov.is_object() && prov.value("version", nlohmann::json()).is_string())
    h << "; invdrive " << htmlEscape(prov.value("version", std::string()));
  h << "</p>\n<h2>Suite</h2>\n<div class=\"cards\">";
  for (const auto& k : kCards)
    if (agg.contains(k))
      h << "<div class=\"card\"><b>" << htmlFigure(agg[k]) << "</b><span>" << k << "</span></div>";
  h << "</div>\n<details><summary>every suite figure</summary><table>";
  for (const auto& [k, v] : agg.items())
    h << "<tr><td>" << htmlEscape(k) << "</td><td>" << htmlFigure(v) << "</td></tr>";
  h << "</table></details>\n";
  bool any_failed = false;
  for (const auto& s : scenarios) any_failed |= s.value("status", "") != "ok";
  if (any_failed) {
    h << "<h2>Failed runs</h2>\n<p class=\"meta\">Scored 0 and kept in every mean.</p><ul>";
    for (const auto& s : scenarios)
      if (s.value("status", "") != "ok")
        h << "<li><a href=\"#" << htmlEscape(stemOf(s)) << "\">" << htmlEscape(stemOf(s))
          << "</a>: <span class=\"error\">" << htmlEscape(errorText(s)) << "</span></li>";
    h << "</ul>\n";
  }
  h << "<h2>Runs</h2>\n<div class=\"tablewrap\">" << runsTable(scenarios) << "</div>\n";
  h << "<h2>Scenarios</h2>\n<p>" << markerLegend() << "</p>\n";
  for (const auto& s : scenarios) h << runSection(dir, s);
  h << htmlPageEnd();
  const std::string path = dir + "/report.html";
  writeFileAtomically(path, h.str());
  return path;
}

}  // namespace invd
