// invdrive compare SUITE --a --b on one 3 s scenario (idm against the shipped ego-MLP checkpoint):
// both sides run, the tables, chart, page and side-by-side video are written, and a second call
// reuses the finished runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

namespace {
namespace fs = std::filesystem;

const std::string kSource = INVD_SOURCE_DIR;
const std::string kInvdrive = std::string(INVD_BINARY_DIR) + "/tools/invdrive";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int invdrive(const std::string& args, const fs::path& log) {
  const int rc = std::system((kInvdrive + " " + args + " >" + log.string() + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

fs::path tinySuite(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("invd_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.yaml")
      << "name: tiny-straight\nmap: " << kSource
      << "/maps/arterial.net.xml\nduration: 3\nseed: 1\nego:\n  route: [eb1]\n"
         "  depart_pos: 130\n  depart_lane: 0\n  depart_speed: 10\n";
  std::ofstream(dir / "suite.yaml") << "name: tiny\nscenarios: [scenario.yaml]\nseeds: [0, 1]\n";
  return dir;
}

TEST(CompareCommand, RunsBothSidesThenReusesThem) {
  const fs::path dir = tinySuite("compare_sides"), out = dir / "out";
  const std::string args = (dir / "suite.yaml").string() + " --a idm --b " + kSource +
                           "/planner/weights/ego-mlp/ego-mlp.pt --width 64 --height 36 --out " +
                           out.string();
  ASSERT_EQ(invdrive("compare " + args + " --video", dir / "1.log"), 0) << read(dir / "1.log");
  for (const char* f : {"compare.json", "compare.md", "compare.png", "report.html", "compare.mp4",
                        "a/results.json", "b/results.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f << "\n" << read(dir / "1.log");
  const auto cmp = nlohmann::json::parse(read(out / "compare.json"));
  EXPECT_EQ(cmp["pairs"], 2);
  EXPECT_EQ(cmp["label_a"], "idm");
  EXPECT_EQ(cmp["label_b"], "ego-mlp (ego-mlp)");  // the checkpoint is told apart by loading it
  const std::string page = read(out / "report.html");
  EXPECT_NE(page.find("src=\"compare.png\""), std::string::npos);
  EXPECT_NE(page.find("src=\"compare.mp4\""), std::string::npos);
  const auto video = nlohmann::json::parse(read(out / "compare_video.json"));
  EXPECT_EQ(video["scenario"], "tiny-straight");
  cv::VideoCapture cap((out / "compare.mp4").string());
  ASSERT_TRUE(cap.isOpened());
  EXPECT_GT(cap.get(cv::CAP_PROP_FRAME_COUNT), 10);
  cv::Mat frame;
  ASSERT_TRUE(cap.read(frame));
  EXPECT_GT(frame.cols, frame.rows);  // two rollout frames side by side

  // Resumed: the per-run results of both sides are kept, not rerun.
  const fs::path kept = out / "a/scenarios/tiny-straight__s0.json";
  ASSERT_TRUE(fs::exists(kept));
  const auto before = fs::last_write_time(kept);
  ASSERT_EQ(invdrive("compare " + args, dir / "2.log"), 0) << read(dir / "2.log");
  EXPECT_EQ(fs::last_write_time(kept), before);
  fs::remove_all(dir);
}

TEST(CompareCommand, BadSidesAreRefused) {
  const fs::path dir = tinySuite("compare_bad");
  const std::string suite = (dir / "suite.yaml").string(), out = (dir / "out").string();
  EXPECT_EQ(
      invdrive("compare " + suite + " --a idm --b no-such-planner --out " + out, dir / "1.log"), 2);
  EXPECT_NE(read(dir / "1.log").find("no-such-planner"), std::string::npos);
  EXPECT_EQ(invdrive("compare " + suite + " --a idm --b missing.pt --out " + out, dir / "2.log"),
            2);
  EXPECT_EQ(invdrive("compare " + suite + " --a idm --out " + out, dir / "3.log"), 2);
  std::ofstream(dir / "garbage.pt") << "not a checkpoint";
  EXPECT_EQ(invdrive("compare " + suite + " --a idm --b " + (dir / "garbage.pt").string() +
                         " --out " + out,
                     dir / "4.log"),
            2);
  EXPECT_NE(read(dir / "4.log").find("neither an InVDriver nor an ego-MLP checkpoint"),
            std::string::npos)
      << read(dir / "4.log");
  fs::remove_all(dir);
}

}  // namespace
