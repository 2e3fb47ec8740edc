// A stand-in for `invdrive run-one` whose planner, once the drive is 1 s old, throws on scenarios
// whose name contains "throw" and aborts the process on those whose name contains "crash" (and
// drives at constant velocity elsewhere): the suite runner's child contract when a planner
// fails. Usage: CHILD run-one SCENARIO --seed S --out FILE.
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "planner/baselines.h"
#include "sim/loop/config.h"
#include "sim/loop/run_result.h"
#include "tools/report/results.h"

namespace {

class ThrowingPlanner : public invd::ConstantVelocityPlanner {
 public:
  explicit ThrowingPlanner(const std::string& name) : name_(name) {}
  invd::Plan plan(const invd::Observation& obs) override {
    if (obs.time >= 1.0 && name_.find("throw") != std::string::npos)
      throw std::runtime_error("injected planner failure");
    if (obs.time >= 1.0 && name_.find("crash") != std::string::npos) std::abort();
    return ConstantVelocityPlanner::plan(obs);
  }

 private:
  std::string name_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 7) return 2;
  const std::string file = argv[2], out = argv[6];
  const int seed = std::stoi(argv[4]);
  invd::ScenarioSpec spec = invd::loadScenario(file);
  const invd::RoadNetwork net = invd::RoadNetwork::load(spec.map_path);
  invd::resolveAndCheck(spec, net);
  const invd::ExtractedMap map = invd::extractMap(net);
  const invd::LoopConfig loop;
  ThrowingPlanner planner(spec.name);
  const invd::ScenarioRun run = invd::runScenario({spec, net, map, seed, loop, false}, planner);
  std::ofstream(out) << invd::scenarioResult(spec.name, seed, run).dump(2) << "\n";
  return run.status == "ok" ? 0 : 1;
}
