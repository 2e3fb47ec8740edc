#include "tools/pybind/step_simulator.h"

#include "planner/planner_factory.h"
#include "sim/loop/loop_stepper.h"
#include "sim/loop/run_result.h"
#include "sim/metrics/scenario_metrics.h"
#include "tools/report/results.h"
#include "tools/suite/run_one.h"

namespace invd {
namespace {

const Simulator* g_started = nullptr;  // the Simulator whose SUMO runs in this process

}  // namespace

LoadedScenario LoadedScenario::load(const std::string& path) {
  LoadedScenario s;
  s.path = path;
  s.spec = loadScenario(path);
  auto net = std::make_shared<RoadNetwork>(RoadNetwork::load(s.spec.map_path));
  resolveAndCheck(s.spec, *net);
  s.net = net;
  return s;
}

Simulator::Simulator(const LoadedScenario& scenario, const SimulatorOptions& options)
    : scenario_(scenario),
      options_(options),
      seed_(options.seed >= 0 ? options.seed : scenario.spec.seed),
      map_(extractMap(*scenario_.net)),
      rig_(CameraRig::nuscenes(options.width, options.height)) {
  ctx_.reset(new RunContext{scenario_.spec, *scenario_.net, map_, seed_, options_.loop});
  if (options_.cameras) {
    renderer_ = std::make_unique<SceneRenderer>(renderConfigFor(scenario_.spec, rig_));
    renderer_->setStaticMap(map_.elements, map_.drivable);
    ctx_->cameras = [this](const Scene& s) { return renderer_->render(s, rig_); };
  }
}

Simulator::~Simulator() { close(); }

void Simulator::close() {
  stepper_.reset();
  if (g_started == this) g_started = nullptr;
}

Observation Simulator::reset() {
  if (g_started && g_started != this)
    throw std::runtime_error(
        "another Simulator is running: libsumo holds one simulation per process (close() it)");
  close();
  g_started = this;
  run_ = ScenarioRun{};
  ended_ = false;
  try {
    if (!expert_done_) {
      const auto expert = makePlanner("sumo-expert");
      expert_progress_ = computeMetrics(runClosedLoop(*ctx_, *expert)).progress_m;
      expert_done_ = true;
    }
    stepper_ = std::make_unique<LoopStepper>(*ctx_, false, run_.record);
  } catch (...) {
    close();
    throw;
  }
  const Observation obs = observe();
  handed_out_ = std::chrono::steady_clock::now();
  return obs;
}

Observation Simulator::observe() const { return stepper_->observe(options_.cameras); }

bool Simulator::done() const { return ended_ || (stepper_ && stepper_->done()); }

void Simulator::finishDrive(bool error) {
  stepper_->finish(error);
  run_.record.expert_progress = expert_progress_;
  ended_ = true;
}

StepOutcome Simulator::step(const Plan& plan, const std::string& fault) {
  if (!stepper_) throw std::logic_error("reset() starts the drive");
  if (done()) throw std::logic_error("the drive has ended: reset() starts it again");
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - handed_out_)
          .count();
  StepOutcome out;
  const size_t first = run_.record.ticks.size();
  try {
    if (stepper_->wantsPlan()) out.planner_fault = stepper_->setPlan(plan, fault, ms);
    do {
      stepper_->tick();
    } while (!stepper_->done() && !stepper_->wantsPlan());
    if (stepper_->done()) finishDrive(false);
  } catch (const std::exception& e) {
    finishDrive(true);
    run_.status = "error";
    run_.error_kind = "simulator";
    run_.error = e.what();
  }
  out.ticks.assign(run_.record.ticks.begin() + long(first), run_.record.ticks.end());
  out.done = done();
  if (run_.status == "ok") out.obs = observe();
  handed_out_ = std::chrono::steady_clock::now();
  return out;
}

nlohmann::json Simulator::result() const {
  if (!ended_) throw std::logic_error("the drive has not ended: step() until done");
  nlohmann::json r = scenarioResult(scenario_.spec.name, seed_, run_);
  r["privileged"] = options_.privileged;  // whether the planner could read the ground truth
  r["classes"] = scenarioClasses(scenario_.spec, *scenario_.net);  // as run-one writes them
  if (options_.privileged) r["camera_only"] = false;
  return r;
}

const Scene& Simulator::scene() const {
  if (!options_.privileged)
    throw std::logic_error("scene() is the ground truth: make the Simulator with privileged=True");
  if (!stepper_) throw std::logic_error("reset() starts the drive");
  return stepper_->scene();
}

}  // namespace invd
