// invdrive.run_suite: any callable planner(obs) -> plan over a suite, each (scenario, seed) in a
// forked worker (libsumo holds one simulation per process), with run's outputs and resume.
#include <pybind11/stl.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <optional>

#include "tools/pybind/bindings.h"
#include "tools/pybind/convert.h"
#include "tools/pybind/py_planner.h"
#include "tools/pybind/step_simulator.h"
#include "tools/report/html_report.h"
#include "tools/report/results.h"
#include "tools/suite/provenance.h"
#include "tools/suite/run_one.h"
#include "tools/suite/suite_jobs.h"

namespace invd::py {
namespace pb = pybind11;
namespace fs = std::filesystem;

namespace {

// fork(2) with the interpreter told before and after (import lock, threads, at-fork hooks).
int forkPython() {
  flushStreams();
  PyOS_BeforeFork();
  const pid_t pid = fork();
  if (pid == 0)
    PyOS_AfterFork_Child();
  else
    PyOS_AfterFork_Parent();
  return int(pid);
}

// Why forking this process would hang a worker, or "": llvmpipe's render threads (a camera
// Simulator rendered here with LP_NUM_THREADS other than 0) are not copied by fork(2).
std::string forkHazard() {
  std::error_code ec;
  for (const auto& task : fs::directory_iterator("/proc/self/task", ec)) {
    std::ifstream comm(task.path() / "comm");
    std::string name;
    std::getline(comm, name);
    if (name.rfind("llvmpipe", 0) == 0)
      return "this process holds OSMesa render threads (a Simulator with cameras rendered here "
             "while LP_NUM_THREADS is not 0), which a forked worker cannot use: call run_suite "
             "in a fresh process (multiprocessing with the 'spawn' start method), before any "
             "camera Simulator, or leave LP_NUM_THREADS unset";
  }
  return "";
}

std::string pathOf(pb::handle suite) {
  if (pb::isinstance<pb::str>(suite)) return suite.cast<std::string>();
  return pb::getattr(suite, "path").cast<std::string>();
}

}  // namespace

void bindSuite(pb::module_& m) {
  m.def(
      "run_suite",
      [](pb::handle suite, pb::object planner, const std::string& out, int workers, bool resume,
         std::optional<bool> cameras, std::optional<std::string> name, const std::string& weights,
         std::optional<int> seed, const std::string& loop_config, bool log, bool video,
         int video_every, int width, int height) {
        if (!PyCallable_Check(planner.ptr()))
          throw pb::type_error("planner must be a callable planner(obs) -> plan");
        if (const std::string why = forkHazard(); !why.empty())
          throw std::runtime_error("run_suite: " + why);
        std::string suite_name;
        const std::vector<SuiteJob> jobs = planJobs(pathOf(suite), seed.value_or(-1), &suite_name);
        const LoopConfig loop = loop_config.empty() ? LoopConfig{} : loadLoopConfig(loop_config);
        const std::string pname = name ? *name : describe(planner);
        const bool images = cameras ? *cameras : wantsImages(planner);
        validateResolution(width, height);
        SuiteRunOptions o;
        o.out_dir = out;
        o.workers = workers;
        o.resume = resume;
        o.timeout_factor = loop.timeout_factor;
        o.min_timeout = loop.min_timeout;
        o.provenance = jobStamp(runProvenance(pname, weights, loop_config));
        o.fork_process = forkPython;
        o.child_main = [&](const SuiteJob& job, const std::string& result) {
          const LoadedScenario s = LoadedScenario::load(job.scenario_file);
          RunOneOptions r;
          r.rig = CameraRig::nuscenes(width, height);  // one rig: the planner's and the renderer's
          PythonPlanner p(planner, pname, images, r.rig);
          r.out = result;
          r.loop = loop;
          r.seed = job.seed;
          r.log = log;
          r.video = video;
          r.video_every = video_every;
          const int rc = runOne(s.spec, *s.net, p, r);
          flushStreams();
          return rc;
        };
        std::fprintf(stderr, "%s: %zu runs with %s on %d worker(s) -> %s\n", suite_name.c_str(),
                     jobs.size(), pname.c_str(), workers, out.c_str());
        const SuiteReport report{suite_name, pname, weights, runSuiteJobs(jobs, o)};
        writeSuiteOutputs(report, out);
        try {
          writeRunPage(out);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "report.html: %s\n", e.what());
        }
        // A stop signal the runner took (it stopped the workers): raised again here, so that
        // Ctrl-C is a KeyboardInterrupt and SIGTERM ends the interpreter as it would have.
        if (const int rc = suiteExitCode(report.scenarios); rc > 128) {
          raise(rc - 128);
          if (PyErr_CheckSignals() != 0) throw pb::error_already_set();
        }
        std::ifstream in(out + "/results.json");
        return fromJson(nlohmann::json::parse(in));
      },
      pb::arg("suite"), pb::arg("planner"), pb::kw_only(), pb::arg("out"), pb::arg("workers") = 1,
      pb::arg("resume") = false, pb::arg("cameras") = pb::none(), pb::arg("name") = pb::none(),
      pb::arg("weights") = "", pb::arg("seed") = pb::none(), pb::arg("loop_config") = "",
      pb::arg("log") = false, pb::arg("video") = false, pb::arg("video_every") = 1,
      pb::arg("width") = CameraRig::kDefaultWidth, pb::arg("height") = CameraRig::kDefaultHeight,
      "runs planner(obs) -> plan on every (scenario, seed) of a suite or scenario file, each in "
      "a forked worker; writes results.json, report.md, report.html (and videos) into out and "
      "returns results.json");
}

}  // namespace invd::py
