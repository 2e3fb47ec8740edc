#include "tools/compare_video.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "render/video_writer.h"
#include "tools/child_process.h"
#include "tools/report/results.h"

namespace invd {
namespace fs = std::filesystem;
namespace {

std::vector<RunEntry> entries(const std::string& path) {
  std::ifstream in(path);
  return compareEntries(nlohmann::json::parse(in));
}

double score(const RunEntry& e) {
  double v = 0;
  return figureValue(e.metrics, "driving_score", v) ? v : 0.0;
}

// One side's rerun with --video: the path of its video.
std::string sideVideo(const SuiteJob& job, const CompareSide& s, const std::string& dir,
                      const CompareArgs& a, const std::string& program) {
  const std::string stem = job.name + "__s" + std::to_string(job.seed);
  const std::string video = dir + "/videos/" + stem + ".mp4";
  if (fs::exists(video)) return video;
  std::vector<std::string> args{"run-one",
                                job.scenario_file,
                                "--seed",
                                std::to_string(job.seed),
                                "--planner",
                                s.planner,
                                "--video",
                                "--width",
                                std::to_string(a.width),
                                "--height",
                                std::to_string(a.height),
                                "--out",
                                dir + "/scenarios/" + stem + ".json"};
  if (!s.weights.empty()) args.insert(args.end(), {"--weights", s.weights});
  if (a.threads > 0) args.insert(args.end(), {"--threads", std::to_string(a.threads)});
  if (!a.loop_config.empty()) args.insert(args.end(), {"--loop-config", a.loop_config});
  const int rc = runChild(program, args, dir + "/run-one.log");
  if (!fs::exists(video))
    throw std::runtime_error(s.label + ": no video (exit code " + std::to_string(rc) + "; see " +
                             dir + "/run-one.log)");
  return video;
}

cv::Mat titled(const cv::Mat& frame, const std::string& title, int height) {
  cv::Mat f;
  const double k = double(height) / frame.rows;
  cv::resize(frame, f, {int(std::lround(frame.cols * k)) & ~1, height});
  cv::Mat out(f.rows + 30, f.cols, CV_8UC3, cv::Scalar(30, 30, 30));
  f.copyTo(out(cv::Rect(0, 30, f.cols, f.rows)));
  cv::putText(out, title, {8, 21}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {255, 255, 255}, 1, cv::LINE_AA);
  return out;
}

}  // namespace

void writeCompareVideo(const std::string& suite, const std::string& a_results,
                       const std::string& b_results, const CompareSide& a, const CompareSide& b,
                       const CompareArgs& args, const std::string& program) {
  std::map<std::pair<std::string, long long>, double> sa;
  for (const RunEntry& e : entries(a_results)) sa.emplace(std::make_pair(e.name, e.seed), score(e));
  std::string name;
  long long seed = 0;
  double best = -1, da = 0, db = 0;
  for (const RunEntry& e : entries(b_results)) {
    const auto it = sa.find({e.name, e.seed});
    if (it == sa.end() || std::abs(score(e) - it->second) <= best) continue;
    best = std::abs(score(e) - it->second);
    name = e.name, seed = e.seed, da = it->second, db = score(e);
  }
  if (name.empty()) throw std::runtime_error("no run of the suite was run by both sides");
  std::string suite_name;
  SuiteJob job;
  for (const SuiteJob& j : planJobs(suite, -1, &suite_name))
    if (j.name == name && j.seed == seed) job = j;
  if (job.scenario_file.empty()) throw std::runtime_error(name + " is not in " + suite);
  spdlog::info("compare video: {} seed {} (driving score {:.3f} vs {:.3f})", name, seed, da, db);
  const std::string va = sideVideo(job, a, args.out + "/video/a", args, program);
  const std::string vb = sideVideo(job, b, args.out + "/video/b", args, program);
  cv::VideoCapture ca(va), cb(vb);
  if (!ca.isOpened() || !cb.isOpened()) throw std::runtime_error("cannot read " + va + " or " + vb);
  double fps = ca.get(cv::CAP_PROP_FPS);
  if (!(fps > 0)) fps = 10;
  RolloutVideo out(args.out + "/compare.mp4", fps);
  cv::Mat fa, fb, last_a, last_b;
  char ta[256], tb[256];
  std::snprintf(ta, sizeof ta, "A: %s  DS %.3f", a.label.c_str(), da);
  std::snprintf(tb, sizeof tb, "B: %s  DS %.3f", b.label.c_str(), db);
  for (;;) {
    const bool ga = ca.read(fa), gb = cb.read(fb);
    if (!ga && !gb) break;
    if (ga) last_a = fa.clone();
    if (gb) last_b = fb.clone();
    if (last_a.empty() || last_b.empty()) continue;  // one side without a first frame yet
    const int h = std::max(last_a.rows, last_b.rows) & ~1;
    cv::Mat both;
    cv::hconcat(titled(last_a, ta, h), titled(last_b, tb, h), both);
    out.addFrame(both);
  }
  out.close();
  writeFileAtomically(args.out + "/compare_video.json", nlohmann::json{{"scenario", name},
                                                                       {"seed", seed},
                                                                       {"driving_score_a", da},
                                                                       {"driving_score_b", db},
                                                                       {"frames", out.frames()},
                                                                       {"codec", out.codec()}}
                                                                .dump(2) +
                                                            "\n");
  spdlog::info("compare video: {}/compare.mp4 ({} frames)", args.out, out.frames());
}

}  // namespace invd
