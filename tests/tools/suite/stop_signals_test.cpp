// SIGTERM and SIGINT to `invdrive run` with two workers: the children stop with it (none is left
// within 10 s), the finished runs are kept, the rest are listed as interrupted, the exit code is
// 128 + signal, and --resume runs only what is missing. Also the signal primitives themselves.
#include "tools/suite/stop_signals.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kSource = INVD_SOURCE_DIR;
const std::string kInvdrive = std::string(INVD_BINARY_DIR) + "/tools/invdrive";
constexpr int kRuns = 6;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// A suite of kRuns short idm runs.
fs::path suiteDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("invd_stop_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.yaml")
      << "name: stop-straight\nmap: " << kSource
      << "/maps/arterial.net.xml\nduration: 10\nseed: 1\nego:\n  route: [eb1]\n"
         "  depart_pos: 130\n  depart_lane: 0\n  depart_speed: 10\n";
  std::ofstream(dir / "suite.yaml")
      << "name: stop\nscenarios: [scenario.yaml]\nseeds: [0, 1, 2, 3, 4, 5]\n";
  return dir;
}

pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<std::string> all{kInvdrive};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// The exit status of pid, waiting at most `seconds` (then -1, and the process is killed).
int waitExit(pid_t pid, double seconds) {
  const auto t0 = Clock::now();
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (since(t0) > seconds) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Processes whose command line mentions `marker` (the suite's output folder).
int processesMentioning(const std::string& marker) {
  int n = 0;
  for (const auto& p : fs::directory_iterator("/proc")) {
    const std::string name = p.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(p.path() / "cmdline");
    std::stringstream s;
    s << in.rdbuf();
    n += s.str().find(marker) != std::string::npos;
  }
  return n;
}

std::string log(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void stopAndResume(int sig) {
  const fs::path dir = suiteDir(std::to_string(sig)), out = dir / "out";
  const std::vector<std::string> args{
      "run",       (dir / "suite.yaml").string(), "--planner", "idm", "--workers", "2", "--out",
      out.string()};
  const pid_t pid = start(args, dir / "run.log");
  const auto t0 = Clock::now();
  auto finished = [&] {
    int n = 0;
    if (fs::exists(out / "scenarios"))
      for (const auto& f : fs::directory_iterator(out / "scenarios"))
        n += f.path().extension() == ".json";
    return n;
  };
  while (finished() == 0 && since(t0) < 120)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_GT(finished(), 0) << log(dir / "run.log");
  kill(pid, sig);
  const auto asked = Clock::now();
  EXPECT_EQ(waitExit(pid, 30), 128 + sig) << log(dir / "run.log");
  while (processesMentioning(out.string()) > 0 && since(asked) < 10)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(processesMentioning(out.string()), 0) << "children left after the stop";
  const nlohmann::json r = readJson(out / "results.json");
  ASSERT_TRUE(r.contains("interrupted")) << log(dir / "run.log");
  const size_t done = r["scenarios"].size(), interrupted = r["interrupted"].size();
  ASSERT_GE(done, 1u);
  EXPECT_GE(interrupted, 1u);
  EXPECT_EQ(done + interrupted, size_t(kRuns));
  for (const auto& s : r["scenarios"]) EXPECT_EQ(s["status"], "ok") << s.dump();
  EXPECT_EQ(r["aggregate"]["scenarios_ok"], done);
  EXPECT_NE(log(out / "report.md").find("Interrupted"), std::string::npos);

  // --resume runs only what is missing: the finished results stay as they were.
  const nlohmann::json first = r["scenarios"][0];
  std::vector<std::string> again = args;
  again.push_back("--resume");
  ASSERT_EQ(waitExit(start(again, dir / "resume.log"), 300), 0) << log(dir / "resume.log");
  const nlohmann::json all = readJson(out / "results.json");
  EXPECT_FALSE(all.contains("interrupted"));
  ASSERT_EQ(all["scenarios"].size(), size_t(kRuns));
  bool kept = false;
  for (const auto& s : all["scenarios"]) kept = kept || s == first;
  EXPECT_TRUE(kept) << "a finished run was run again";
  fs::remove_all(dir);
}

TEST(StopSignals, SigtermStopsASuiteAndItsChildrenAndResumeCompletesIt) { stopAndResume(SIGTERM); }

TEST(StopSignals, SigintDoesTheSame) { stopAndResume(SIGINT); }

TEST(StopSignals, ABlockedSignalIsTakenOnceAndTheMaskIsRestored) {
  EXPECT_EQ(invd::takeStopSignal(), 0);  // not blocked: nothing to take
  {
    const invd::StopSignalScope scope;
    EXPECT_EQ(invd::takeStopSignal(), 0);
    raise(SIGTERM);  // blocked: pending, not fatal
    EXPECT_EQ(invd::takeStopSignal(100), SIGTERM);
    EXPECT_EQ(invd::takeStopSignal(), 0);
  }
  sigset_t now;
  pthread_sigmask(SIG_BLOCK, nullptr, &now);
  EXPECT_EQ(sigismember(&now, SIGTERM), 0);
  EXPECT_EQ(sigismember(&now, SIGINT), 0);
}

}  // namespace
