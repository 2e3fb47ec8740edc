// report.html in a real browser: a smoke run with videos is copied to another folder and loaded
// by headless Chromium (Debian's `chromium`, installed by `tools/setup --browser` when missing;
// skipped with the reason when it cannot be). The page's #selftest mode sorts the run table by
// driving score and writes the orders and the state of every image and video into the DOM,
// which --dump-dom hands back. A screenshot is left in the build folder for a developer.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

namespace {
namespace fs = std::filesystem;

const std::string kInvdrive = std::string(INVD_BINARY_DIR) + "/tools/invdrive";
const std::string kSource = INVD_SOURCE_DIR;
const std::string kScreenshot = std::string(INVD_BINARY_DIR) + "/report_screenshot.png";

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// INVD_CHROMIUM names another browser binary (empty or missing: none, and nothing installed).
std::string findChromium() {
  if (const char* env = std::getenv("INVD_CHROMIUM")) return fs::exists(env) ? env : "";
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(p)) return p;
  return "";
}

std::string unescapeHtml(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&quot;", "\""}, {"&#39;", "'"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}})
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  return s;
}

TEST(ReportBrowser, SmokeRunPageInChromium) {
  std::string chromium = findChromium();
  const std::string setup_log = (fs::path(testing::TempDir()) / "invd-setup-browser.log").string();
  if (chromium.empty() && !std::getenv("INVD_CHROMIUM")) {
    std::printf("chromium missing: running tools/setup --browser\n");
    sh(kSource + "/tools/setup --browser > " + setup_log + " 2>&1");
    chromium = findChromium();
  }
  if (chromium.empty()) {
    std::printf("SKIPPED: no headless Chromium: %s\n",
                std::getenv("INVD_CHROMIUM")
                    ? "INVD_CHROMIUM names no file"
                    : ("Debian's chromium is not installed and could not be installed (not root, "
                       "or no package source; see " +
                       setup_log + ")")
                          .c_str());
    GTEST_SKIP() << "chromium not available";
  }
  const fs::path work = fs::absolute(fs::path(testing::TempDir()) / "invd-report-browser");
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path run = work / "run", copy = work / "copied";
  // constant-velocity: scores that differ, and infractions to mark.
  const int rc = sh(kInvdrive + " run " + kSource +
                    "/scenarios/suites/smoke.yaml --planner constant-velocity --workers 2 --video"
                    " --out " +
                    run.string() + " > " + (work / "run.log").string() + " 2>&1");
  ASSERT_TRUE(rc == 0 || rc == 1) << readFile(work / "run.log");
  const std::string log = readFile(work / "run.log");
  EXPECT_NE(log.find("page: " + run.string() + "/report.html"), std::string::npos) << log;
  const auto results = nlohmann::json::parse(readFile(run / "results.json"));
  const size_t runs = results["scenarios"].size();
  ASSERT_EQ(runs, 3u);

  fs::copy(run, copy, fs::copy_options::recursive);
  fs::remove_all(run);  // the copy must stand alone
  const std::string html = readFile(copy / "report.html");
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("file:"), std::string::npos);
  EXPECT_EQ(html.find(work.string()), std::string::npos);
  EXPECT_EQ(html.find(kSource), std::string::npos);
  const std::regex absolute("(src|href)=\"/");
  EXPECT_FALSE(std::regex_search(html, absolute));

  const std::string flags =
      " --headless --no-sandbox --disable-gpu --hide-scrollbars"
      " --mute-audio --user-data-dir=" +
      (work / "profile").string();
  const std::string url = "file://" + (copy / "report.html").string();
  const fs::path dom = work / "dom.html";
  ASSERT_EQ(sh(chromium + flags + " --virtual-time-budget=15000 --dump-dom '" + url +
               "#selftest' > " + dom.string() + " 2> " + (work / "chromium.log").string()),
            0)
      << readFile(work / "chromium.log");
  const std::string text = readFile(dom);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("<pre id=\"selftest\">([^<]*)</pre>")))
      << text.substr(0, 2000);
  const std::string payload = unescapeHtml(m[1]);
  ASSERT_FALSE(payload.empty()) << "the page's self test did not run";
  const auto st = nlohmann::json::parse(payload);
  std::printf("selftest: %s\n", st.dump().c_str());

  EXPECT_EQ(st["rows"].get<size_t>(), runs);
  ASSERT_EQ(st["asc"].size(), runs);
  ASSERT_EQ(st["desc"].size(), runs);
  const auto asc = st["asc_values"].get<std::vector<double>>();
  const auto desc = st["desc_values"].get<std::vector<double>>();
  for (size_t i = 1; i < runs; ++i) {
    EXPECT_LE(asc[i - 1], asc[i]);
    EXPECT_GE(desc[i - 1], desc[i]);
  }
  ASSERT_NE(asc.front(), asc.back()) << "the smoke runs should not all score the same";
  EXPECT_NE(st["asc"], st["desc"]);  // sorting reorders the rows
  EXPECT_TRUE(st["asc"] != st["initial"] || st["desc"] != st["initial"]);

  size_t thumbnails = 0;
  for (const auto& img : st["images"]) {
    EXPECT_TRUE(img["loaded"].get<bool>()) << img.dump();
    thumbnails += img["src"].get<std::string>().find("report_files/") == 0;
  }
  EXPECT_EQ(thumbnails, runs);
  ASSERT_EQ(st["videos"].size(), runs);
  for (const auto& v : st["videos"]) {
    EXPECT_GE(v["ready_state"].get<int>(), 1) << v.dump();  // HAVE_METADATA: it loaded
    EXPECT_EQ(v["error"].get<int>(), 0) << v.dump();
    EXPECT_GT(v["duration"].get<double>(), 0) << v.dump();
  }

  fs::remove(kScreenshot);
  EXPECT_EQ(sh(chromium + flags +
               " --window-size=1280,2000 --virtual-time-budget=5000"
               " --screenshot=" +
               kScreenshot + " '" + url + "' > /dev/null 2>&1"),
            0);
  ASSERT_TRUE(fs::exists(kScreenshot));
  EXPECT_GT(fs::file_size(kScreenshot), 10000u);
  std::printf("screenshot: %s\n", kScreenshot.c_str());
}

}  // namespace
