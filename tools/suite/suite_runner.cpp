#include "tools/suite/suite_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "tools/suite/provenance.h"
#include "tools/suite/stop_signals.h"

namespace invd {
namespace fs = std::filesystem;
namespace {

constexpr int kNotStartedExitCode = 127;  // the child's when exec failed

using Clock = std::chrono::steady_clock;

struct Running {
  size_t job;
  pid_t pid;
  Clock::time_point start;
  double timeout;
};

std::string jobStem(const SuiteJob& job) { return job.name + "__s" + std::to_string(job.seed); }

std::string logPath(const std::string& dir, const SuiteJob& job) {
  return dir + "/logs/" + jobStem(job) + ".log";
}

std::string tail(const std::string& path, size_t max_chars = 600) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  if (s.size() > max_chars) s = "..." + s.substr(s.size() - max_chars);
  return s;
}

pid_t spawn(const SuiteJob& job, const SuiteRunOptions& o) {
  std::vector<std::string> args{o.program,
                                o.child_command,
                                job.scenario_file,
                                "--seed",
                                std::to_string(job.seed),
                                "--out",
                                jobResultPath(o.out_dir, job)};
  args.insert(args.end(), o.child_args.begin(), o.child_args.end());
  const std::string log = logPath(o.out_dir, job);
  // Written by the child if exec fails (made here: the forked child only writes and exits).
  const std::string not_started = "could not start " + o.program + "\n";
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = o.fork_process ? pid_t(o.fork_process()) : fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    setpgid(0, 0);  // its own process group: a stop or a timeout reaches what it starts too
    unblockStopSignals();
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    if (o.child_main) {
      int rc = 1;
      try {
        rc = o.child_main(job, jobResultPath(o.out_dir, job));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
      } catch (...) {
        std::fprintf(stderr, "a non-standard exception\n");
      }
      std::fflush(stdout);
      std::fflush(stderr);
      _exit(rc);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    [[maybe_unused]] const ssize_t n = write(2, not_started.data(), not_started.size());
    _exit(kNotStartedExitCode);
  }
  setpgid(pid, pid);  // also here: whichever of the two runs first
  return pid;
}

void signalGroup(pid_t pid, int sig) {
  if (kill(-pid, sig) != 0) kill(pid, sig);
}

nlohmann::json readResult(const SuiteJob& job, const SuiteRunOptions& o, int status,
                          bool timed_out) {
  const std::string path = jobResultPath(o.out_dir, job);
  const std::string log = logPath(o.out_dir, job);
  if (timed_out) return errorResult(job.name, job.seed, "timeout", "timeout; log: " + tail(log));
  if (WIFSIGNALED(status))
    return errorResult(
        job.name, job.seed, "crash",
        "crashed with signal " + std::to_string(WTERMSIG(status)) + "; log: " + tail(log));
  if (fs::exists(path)) {
    try {
      std::ifstream in(path);
      return nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      return errorResult(job.name, job.seed, "crash",
                         "unreadable result: " + std::string(e.what()));
    }
  }
  const int code = WEXITSTATUS(status);
  // The program could not be exec'd (e.g. rebuilt meanwhile): not the scenario's failure.
  const bool not_started = code == kNotStartedExitCode && !o.child_main;
  return errorResult(job.name, job.seed, not_started ? "not_started" : "crash",
                     "exit code " + std::to_string(code) + "; log: " + tail(log));
}

// A stop signal: every running child is asked to stop (SIGTERM to its group) and given
// kStopGraceSeconds; one that finished its result by then keeps it, the rest are killed and
// marked interrupted.
constexpr double kStopGraceSeconds = 5;

void stopRunning(std::vector<Running>& running, const std::vector<SuiteJob>& jobs,
                 const SuiteRunOptions& o, int sig, std::vector<nlohmann::json>& results) {
  for (const Running& r : running) signalGroup(r.pid, SIGTERM);
  const auto asked = Clock::now();
  std::vector<bool> reaped(running.size(), false);
  std::vector<int> status(running.size(), 0);
  size_t left = running.size();
  while (left > 0 &&
         std::chrono::duration<double>(Clock::now() - asked).count() < kStopGraceSeconds) {
    for (size_t k = 0; k < running.size(); ++k)
      if (!reaped[k] && waitpid(running[k].pid, &status[k], WNOHANG) == running[k].pid) {
        reaped[k] = true;
        --left;
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (size_t k = 0; k < running.size(); ++k) {
    const SuiteJob& job = jobs[running[k].job];
    if (!reaped[k]) {
      signalGroup(running[k].pid, SIGKILL);
      waitpid(running[k].pid, &status[k], 0);
    }
    // A result file is written atomically: if it is there, the run finished before the stop.
    const std::string path = jobResultPath(o.out_dir, job);
    nlohmann::json finished;
    try {
      std::ifstream in(path);
      if (in) finished = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      finished = nlohmann::json();
    }
    if (!finished.is_object()) {
      fs::remove(path);
      results[running[k].job] = interruptedResult(job.name, job.seed, sig);
      continue;
    }
    results[running[k].job] = finished;
    if (o.provenance) {
      results[running[k].job]["provenance"] = o.provenance(job);
      writeFileAtomically(path, results[running[k].job].dump(2) + "\n");
    }
  }
  running.clear();
}

}  // namespace

std::string jobResultPath(const std::string& out_dir, const SuiteJob& job) {
  return out_dir + "/scenarios/" + jobStem(job) + ".json";
}

std::string staleReason(const nlohmann::json& r, const SuiteJob& job, const SuiteRunOptions& o) {
  if (!r.is_object() || !r.contains("status") || !r["status"].is_string())
    return "not a result (no status)";
  if (r.value("name", nlohmann::json()) != job.name ||
      r.value("seed", nlohmann::json()) != job.seed)
    return "it is the result of another scenario or seed";
  const std::string status = r["status"];
  if (status != "ok" && status != "error") return "unknown status '" + status + "'";
  if (status == "error" && r.value("error_kind", "") == "not_started") return "it did not start";
  if (o.child_command == "run-one" && status == "ok" &&
      !(r.contains("metrics") && r["metrics"].is_object() &&
        r["metrics"].contains("driving_score")))
    return "an ok result without metrics";
  if (!o.provenance) return "";
  const std::string why =
      provenanceMismatch(r.value("provenance", nlohmann::json()), o.provenance(job));
  return why.empty() ? "" : "provenance: " + why;
}

std::vector<nlohmann::json> runSuiteJobs(const std::vector<SuiteJob>& jobs,
                                         const SuiteRunOptions& o) {
  const StopSignalScope stop_signals;  // taken in the loop below, not by a handler
  fs::create_directories(o.out_dir + "/scenarios");
  fs::create_directories(o.out_dir + "/logs");
  std::vector<nlohmann::json> results(jobs.size());
  std::vector<size_t> todo;
  for (size_t i = 0; i < jobs.size(); ++i) {
    const std::string path = jobResultPath(o.out_dir, jobs[i]);
    if (o.resume && fs::exists(path)) {
      std::string why;
      try {
        std::ifstream in(path);
        results[i] = nlohmann::json::parse(in);
        why = staleReason(results[i], jobs[i], o);
      } catch (const std::exception&) {
        why = "not valid JSON";
      }
      if (why.empty()) continue;
      results[i] = nlohmann::json();
      std::fprintf(stderr, "resume: %s seed %d reruns: %s\n", jobs[i].name.c_str(), jobs[i].seed,
                   why.c_str());
    }
    fs::remove(path);
    todo.push_back(i);
  }
  std::vector<Running> running;
  size_t next = 0, done = 0;
  long samples = 0;
  const auto start = Clock::now();
  while (done < todo.size()) {
    while (next < todo.size() && int(running.size()) < std::max(1, o.workers)) {
      const SuiteJob& job = jobs[todo[next]];
      const double timeout = std::max(o.min_timeout, o.timeout_factor * job.duration);
      running.push_back({todo[next], spawn(job, o), Clock::now(), timeout});
      ++next;
    }
    if (const int sig = takeStopSignal(20)) {
      stopRunning(running, jobs, o, sig, results);
      for (size_t k = next; k < todo.size(); ++k)
        results[todo[k]] = interruptedResult(jobs[todo[k]].name, jobs[todo[k]].seed, sig);
      size_t kept = 0;
      for (const size_t i : todo) kept += !isInterrupted(results[i]);
      std::fprintf(stderr, "stopped by signal %d: %zu of %zu runs done, the rest interrupted\n",
                   sig, kept, todo.size());
      break;
    }
    for (size_t k = 0; k < running.size();) {
      Running& r = running[k];
      int status = 0;
      const pid_t got = waitpid(r.pid, &status, WNOHANG);
      const double elapsed = std::chrono::duration<double>(Clock::now() - r.start).count();
      bool timed_out = false;
      if (got == 0 && elapsed > r.timeout) {
        signalGroup(r.pid, SIGKILL);
        waitpid(r.pid, &status, 0);
        timed_out = true;
      } else if (got == 0) {
        ++k;
        continue;
      }
      const SuiteJob& job = jobs[r.job];
      results[r.job] = readResult(job, o, status, timed_out);
      if (o.provenance && fs::exists(jobResultPath(o.out_dir, job))) {  // what the child wrote
        results[r.job]["provenance"] = o.provenance(job);
        writeFileAtomically(jobResultPath(o.out_dir, job), results[r.job].dump(2) + "\n");
      }
      ++done;
      if (!o.quiet) {
        const double wall = std::chrono::duration<double>(Clock::now() - start).count();
        const double rate = done / std::max(wall, 1e-9);
        samples += results[r.job].value("samples", 0);
        std::fprintf(
            stderr, "[%zu/%zu] %-40s seed %-4d %-5s %6.1fs | %.2f scen/s%s, ETA %.0fs\n", done,
            todo.size(), job.name.c_str(), job.seed, results[r.job].value("status", "?").c_str(),
            elapsed, rate,
            samples ? (", " + std::to_string(int(samples / wall)) + " samples/s").c_str() : "",
            (todo.size() - done) / std::max(rate, 1e-9));
      }
      running.erase(running.begin() + long(k));
    }
  }
  return results;
}

}  // namespace invd
