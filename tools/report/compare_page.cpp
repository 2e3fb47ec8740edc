// writeComparePage (html_report.h): the report.html of `invdrive compare`.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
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

struct Side {
  nlohmann::json results;
  fs::path dir;                                                      // the results file's folder
  std::map<std::pair<std::string, long long>, nlohmann::json> runs;  // by (name, seed)
  std::map<std::pair<std::string, long long>, RunEntry> entries;
};

Side loadSide(const std::string& path) {
  Side s;
  s.results = readJsonFile(path);
  s.dir = fs::path(path).parent_path();
  if (s.dir.empty()) s.dir = ".";
  for (const auto& r : s.results.value("scenarios", nlohmann::json::array()))
    s.runs.emplace(std::make_pair(r.value("name", std::string()), r.value("seed", 0LL)), r);
  for (RunEntry& e : compareEntries(s.results))
    s.entries.emplace(std::make_pair(e.name, e.seed), std::move(e));
  return s;
}

std::string describe(const Side& s) {
  const auto w = s.results.value("weights", nlohmann::json());
  std::string d = s.results.value("planner", std::string("?"));
  if (w.is_string() && !w.get<std::string>().empty())
    d += " (" + fs::path(w.get<std::string>()).filename().string() + ")";
  const std::string folder = fs::absolute(s.dir).lexically_normal().filename().string();
  return d + ", suite " + s.results.value("suite", std::string("?")) + ", folder " +
         (folder.empty() ? std::string(".") : folder);
}

double score(const RunEntry& e) {
  double v = 0;
  return figureValue(e.metrics, "driving_score", v) ? v : 0.0;
}

struct Pair {
  std::string name;
  long long seed;
  double a, b;
};

std::string thumb(const Side& s, const std::string& stem, const std::string& side,
                  const std::string& out) {
  const fs::path from = thumbnailPath(s.dir.string(), stem);
  if (!fs::exists(from)) return "<p class=\"meta\">no thumbnail</p>";
  const fs::path to = fs::path(out) / "report_files" / side / (stem + ".bev.png");
  fs::create_directories(to.parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  return "<img class=\"bev\" loading=\"lazy\" src=\"report_files/" + side + "/" + htmlEscape(stem) +
         ".bev.png\" alt=\"" + side + ": " + htmlEscape(stem) + "\" width=\"320\" height=\"320\">";
}

std::string sideCell(const Side& s, const std::pair<std::string, long long>& key) {
  const auto it = s.runs.find(key);
  if (it == s.runs.end()) return "–";
  std::string t = htmlEscape(it->second.value("ended_by", "–"));
  if (it->second.value("status", "") != "ok")
    t += " <span class=\"error\">" +
         htmlEscape(scrubPaths(it->second.value("error_kind", std::string("error")) + ": " +
                               it->second.value("error", std::string()))) +
         "</span>";
  return t;
}

}  // namespace

std::string writeComparePage(const nlohmann::json& c, const std::string& a_results,
                             const std::string& b_results, const std::string& out) {
  const Side A = loadSide(a_results), B = loadSide(b_results);
  const std::string la = c.value("label_a", std::string("A")),
                    lb = c.value("label_b", std::string("B"));
  const int pct = int(std::lround(100 * c.value("confidence", 0.95)));
  std::ostringstream h;
  h << htmlPageStart("compare " + la + " vs " + lb);
  h << "<h1>Comparison</h1>\n<p><b>" << htmlEscape(la) << "</b>: " << htmlEscape(describe(A))
    << "<br><b>" << htmlEscape(lb) << "</b>: " << htmlEscape(describe(B))
    << "</p>\n<p class=\"meta\">" << c.value("pairs", 0)
    << " paired runs (by scenario and seed); differences are " << lb << " − " << la << " with a "
    << pct << " % bootstrap interval (" << c.value("resamples", 0) << " resamples); W/L/T counts "
    << htmlEscape(lb) << "'s wins, losses and ties; ↓ lower is better.</p>\n";
  for (const auto& w : c.value("warnings", nlohmann::json::array()))
    h << "<p class=\"error\">warning: " << htmlEscape(scrubPaths(w.get<std::string>())) << "</p>\n";
  // The chart and the side-by-side video of `invdrive compare` (written before the page).
  if (fs::exists(fs::path(out) / "compare.png"))
    h << "<figure><img src=\"compare.png\" alt=\"B - A with intervals\"><figcaption>"
      << htmlEscape(lb) << " − " << htmlEscape(la) << " per figure with its " << pct
      << " % interval</figcaption></figure>\n";
  if (fs::exists(fs::path(out) / "compare.mp4"))
    h << "<h2>Where they differ most</h2>\n<video controls preload=\"metadata\" "
         "src=\"compare.mp4\"></video>\n";

  h << "<h2>Figures</h2>\n<table id=\"figures\" class=\"sortable\"><thead><tr>"
       "<th class=\"text\">figure</th><th data-type=\"num\">n</th><th data-type=\"num\">"
    << htmlEscape(la) << "</th><th data-type=\"num\">" << htmlEscape(lb)
    << "</th><th data-type=\"num\">" << htmlEscape(lb + " − " + la) << "</th><th class=\"text\">"
    << pct
    << " % CI</th><th data-type=\"num\">wins</th><th data-type=\"num\">losses</th>"
       "<th data-type=\"num\">ties</th></tr></thead><tbody>\n";
  for (const auto& f : c.value("figures", nlohmann::json::array())) {
    const bool lower = f.value("lower_is_better", false);
    const auto lo = f.value("ci_low", nlohmann::json()), hi = f.value("ci_high", nlohmann::json());
    std::string verdict;  // the interval excludes 0: which side it favours
    if (lo.is_number() && hi.is_number() && (lo.get<double>() > 0 || hi.get<double>() < 0))
      verdict = ((lo.get<double>() > 0) != lower) ? "good" : "bad";
    h << "<tr><td>" << htmlEscape(f.value("name", std::string())) << (lower ? " ↓" : "")
      << "</td><td>" << f.value("n", 0) << "</td>";
    for (const char* k : {"mean_a", "mean_b", "mean_diff"}) {
      const auto v = f.value(k, nlohmann::json());
      h << "<td data-v=\"" << sortValue(v) << "\""
        << (std::string(k) == "mean_diff" && !verdict.empty() ? " class=\"" + verdict + "\"" : "")
        << ">" << htmlFigure(v) << "</td>";
    }
    h << "<td class=\"text\">[" << htmlFigure(lo) << ", " << htmlFigure(hi) << "]</td><td>"
      << f.value("wins", 0) << "</td><td>" << f.value("losses", 0) << "</td><td>"
      << f.value("ties", 0) << "</td></tr>\n";
  }
  h << "</tbody></table>\n";

  std::vector<Pair> pairs;
  for (const auto& [key, ea] : A.entries) {
    const auto it = B.entries.find(key);
    if (it != B.entries.end())
      pairs.push_back({key.first, key.second, score(ea), score(it->second)});
  }
  std::vector<SvgPoint> points;
  for (const Pair& p : pairs) {
    char label[256];
    std::snprintf(label, sizeof label, "%s seed %lld: %.3f vs %.3f", p.name.c_str(), p.seed, p.a,
                  p.b);
    points.push_back({p.a, p.b, label});
  }
  h << "<h2>Driving score per run</h2>\n<figure>"
    << scatterSvg(points, "driving_score " + la, "driving_score " + lb)
    << "<figcaption>one point per paired run; above the diagonal " << htmlEscape(lb)
    << " scores higher</figcaption></figure>\n";

  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return std::abs(x.b - x.a) > std::abs(y.b - y.a);
  });
  h << "<h2>Runs by difference</h2>\n<p class=\"meta\">Sorted by |driving score " << htmlEscape(lb)
    << " − " << htmlEscape(la) << "|, largest first.</p>\n";
  for (const Pair& p : pairs) {
    const std::string stem = p.name + "__s" + std::to_string(p.seed);
    const auto key = std::make_pair(p.name, p.seed);
    char scores[128];
    std::snprintf(scores, sizeof scores, "driving score %.3f → %.3f (%+.3f)", p.a, p.b, p.b - p.a);
    h << "<section class=\"run\" id=\"" << htmlEscape(stem) << "\"><h3>" << htmlEscape(p.name)
      << " <span class=\"meta\">seed " << p.seed << "</span></h3><p>" << scores << "</p>"
      << "<div class=\"pair\"><figure>" << thumb(A, stem, "a", out) << "<figcaption>"
      << htmlEscape(la) << ": " << sideCell(A, key) << "</figcaption></figure><figure>"
      << thumb(B, stem, "b", out) << "<figcaption>" << htmlEscape(lb) << ": " << sideCell(B, key)
      << "</figcaption></figure></div></section>\n";
  }
  for (const char* side : {"a", "b"}) {
    const auto unpaired = c.value(std::string("unpaired_") + side, nlohmann::json::array());
    if (unpaired.empty()) continue;
    h << "<p class=\"meta\">Only in " << htmlEscape(side[0] == 'a' ? la : lb) << ":";
    for (const auto& u : unpaired)
      h << " " << htmlEscape(u.value("name", std::string())) << " (seed " << u.value("seed", 0)
        << ")";
    h << "</p>\n";
  }
  h << "<p>" << markerLegend() << "</p>\n" << htmlPageEnd();
  fs::create_directories(out);
  const std::string path = out + "/report.html";
  writeFileAtomically(path, h.str());
  return path;
}

}  // namespace invd
