// The HTML report pages from hand-made run folders: one table row per run, the files they show
// by relative path, errors with their reason, no absolute path and no external URL.
#include "tools/report/html_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <regex>

#include "render/path_thumbnail.h"
#include "sim/metrics/compare.h"
#include "sim/world/atomic_file.h"
#include "tools/report/html_common.h"
#include "tools/report/results.h"
#include "tools/report/run_trace.h"

namespace invd {
namespace {
namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::absolute(fs::path(testing::TempDir()) / name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

nlohmann::json okRun(const std::string& name, double score) {
  return {{"name", name},
          {"seed", 0},
          {"status", "ok"},
          {"ended_by", "route_end"},
          {"route_length_m", 100.0},
          {"metrics", {{"driving_score", score}, {"route_completion", 1.0}, {"success", 1}}}};
}

// A run folder with two finished runs (one with trace, thumbnail and video) and one crash.
fs::path makeRun(const std::string& name, double first_score) {
  const fs::path dir = freshDir(name);
  std::vector<nlohmann::json> runs{
      okRun("alpha", first_score), okRun("beta", 0.5),
      errorResult("gamma", 0, "crash", "signal 11; log: " + dir.string() + "/logs/gamma__s0.log")};
  writeSuiteOutputs({"mini", "idm", "/abs/where/weights.pt", runs}, dir.string());
  RunRecord rec;
  for (int i = 0; i < 30; ++i) {
    TickRecord t;
    t.time = 0.1 * (i + 1);
    t.ego_pose = {2.0 * i, 0, 0};
    t.speed = 5 + 0.1 * i;
    rec.ticks.push_back(t);
  }
  rec.ticks[20].new_collisions.push_back({});
  writeTraceFiles(dir.string(), "alpha__s0", rec, DrivableArea{}, {});
  fs::create_directories(dir / "videos");
  writeFileAtomically((dir / "videos/alpha__s0.mp4").string(), "not really a video");
  return dir;
}

void expectSelfContained(const std::string& html, const fs::path& dir) {
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find(dir.string()), std::string::npos);
  EXPECT_EQ(html.find("/abs/"), std::string::npos);
  // Every src is relative.
  const std::regex src("src=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator();
       ++it) {
    const std::string src_attr = (*it)[1];
    const std::string s = src_attr.substr(0, src_attr.find('#'));  // a media fragment
    EXPECT_FALSE(s.empty());
    EXPECT_NE(s.front(), '/') << s;
    EXPECT_EQ(s.find(':'), std::string::npos) << s;
    EXPECT_TRUE(fs::exists(dir / s)) << s;
  }
}

TEST(HtmlReport, RunPage) {
  const fs::path dir = makeRun("html-run", 1.0);
  const std::string path = writeRunPage(dir.string());
  EXPECT_EQ(path, dir.string() + "/report.html");
  const std::string html = readFile(path);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count(html, "<tr data-key="), 3u);
  EXPECT_NE(html.find("data-key=\"alpha__s0\""), std::string::npos);
  EXPECT_NE(html.find("src=\"report_files/alpha__s0.bev.png\""), std::string::npos);
  EXPECT_NE(html.find("<video controls preload=\"metadata\" src=\"videos/alpha__s0.mp4#t=0.5\">"),
            std::string::npos);
  EXPECT_EQ(count(html, "<video"), 1u);  // beta has no video, gamma nothing at all
  EXPECT_NE(html.find("no trace written for this run"), std::string::npos);
  EXPECT_NE(html.find("crash: signal 11; log: gamma__s0.log"), std::string::npos);
  EXPECT_NE(html.find("weights weights.pt"), std::string::npos);
  EXPECT_NE(html.find("collision at 2.1 s"), std::string::npos);
  EXPECT_EQ(count(html, "<svg class=\"plot\""), 2u);  // speed and acceleration of alpha
  expectSelfContained(html, dir);
}

TEST(HtmlReport, RunPageNeedsResults) {
  EXPECT_THROW(writeRunPage(freshDir("html-empty").string()), std::runtime_error);
}

TEST(HtmlReport, ComparePage) {
  const fs::path a = makeRun("html-a", 1.0), b = makeRun("html-b", 0.2);
  fs::remove(b / "report_files/alpha__s0.bev.png");  // a missing thumbnail is said
  auto load = [](const fs::path& p) { return nlohmann::json::parse(readFile(p)); };
  const nlohmann::json cmp = compareRuns(compareEntries(load(a / "results.json")),
                                         compareEntries(load(b / "results.json")));
  const fs::path out = freshDir("html-cmp");
  const std::string path = writeComparePage(cmp, (a / "results.json").string(),
                                            (b / "results.json").string(), out.string());
  const std::string html = readFile(path);
  EXPECT_TRUE(fs::exists(out / "report_files/a/alpha__s0.bev.png"));
  EXPECT_FALSE(fs::exists(out / "report_files/b/alpha__s0.bev.png"));
  EXPECT_NE(html.find("no thumbnail"), std::string::npos);
  EXPECT_NE(html.find("folder html-a"), std::string::npos);
  EXPECT_EQ(count(html, "<circle"), 3u);  // the scatter: one point per pair
  // Sorted by the difference: alpha (0.8) before beta and gamma (0).
  const size_t alpha = html.find("id=\"alpha__s0\""), beta = html.find("id=\"beta__s0\"");
  ASSERT_NE(alpha, std::string::npos);
  ASSERT_NE(beta, std::string::npos);
  EXPECT_LT(alpha, beta);
  EXPECT_NE(html.find("driving score 1.000 → 0.200 (-0.800)"), std::string::npos);
  EXPECT_NE(html.find("<td>driving_score</td>"), std::string::npos);
  expectSelfContained(html, out);
}

TEST(HtmlReport, ScrubPathsAndEscape) {
  EXPECT_EQ(scrubPaths("/work/x/scen.yaml:3: duration: bad"), "scen.yaml:3: duration: bad");
  EXPECT_EQ(scrubPaths("log: /tmp/a/b.log (see '/etc/x')"), "log: b.log (see 'x')");
  EXPECT_EQ(scrubPaths("3/4 km/h and /root"), "3/4 km/h and /root");
  EXPECT_EQ(htmlEscape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
  EXPECT_EQ(htmlFigure(nlohmann::json()), "–");
  EXPECT_EQ(htmlFigure(0.12345), "0.123");
  EXPECT_EQ(sortValue(true), "1");
  EXPECT_EQ(sortValue(nlohmann::json()), "");
}

TEST(HtmlReport, SvgCharts) {
  const std::vector<double> t{0, 1, 2, 3};
  const std::string s =
      timeSeriesSvg(t, {{{1, 2, 3, 4}, "speed", "#00f"}}, "m/s", {{1.5, "collision", "#f00"}});
  EXPECT_EQ(s.rfind("<svg", 0), 0u);
  EXPECT_EQ(count(s, "<polyline"), 1u);
  EXPECT_NE(s.find("<title>collision</title>"), std::string::npos);
  const std::string sc = scatterSvg({{0.2, 0.9, "a<b"}}, "A", "B");
  EXPECT_EQ(count(sc, "<circle"), 1u);
  EXPECT_NE(sc.find("a&lt;b"), std::string::npos);
}

}  // namespace
}  // namespace invd
