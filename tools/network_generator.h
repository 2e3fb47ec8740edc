// Procedurally generated driving scenarios on networks that are not in the repository: each
// generator seed gives one netgenerate network (grid, spider or random; 1-3 lanes, lane width,
// speed, junction type, signals, sidewalks and crossings drawn from the seed), a route chosen on
// it, traffic and pedestrians, and often a rare case (a braking lead, a cut-in, a pedestrian on a
// crossing). A spec file names the kinds and the inclusive seed range; training and evaluation
// specs use disjoint ranges (scenarios/generated/README.md).
#pragma once

#include <string>
#include <vector>

namespace invd {

struct GeneratorSpec {
  std::string name;                   // the suite written beside the scenarios
  std::vector<std::string> kinds;     // grid, spider, random; seed s uses kinds[s % size]
  int first_seed = 0, last_seed = 0;  // inclusive
};

// Reads a spec (name, kinds, seeds: [first, last]); ConfigError with file, line and key.
GeneratorSpec loadGeneratorSpec(const std::string& path);

// What one seed became.
struct GeneratedScenario {
  std::string name;      // gen-KIND-SEED, the scenario's file stem
  std::string scenario;  // path of its YAML
  std::string event;     // "", "brake", "cut_in" or "pedestrian_crossing"
};

// Writes DIR/nets/NAME.net.xml and DIR/scenarios/NAME.yaml for one seed (each checked by loading
// it as a scenario would be run) and returns it; throws std::runtime_error when netgenerate fails
// or the network has no usable route. Deterministic: the same kind and seed give the same files.
GeneratedScenario generateScenario(const std::string& kind, int seed, const std::string& dir);

// Every seed of the spec, then DIR/suite.yaml (each scenario at its own seed); seeds whose network
// has no usable route are skipped with a warning. Files that exist are kept (resume).
std::vector<GeneratedScenario> generateSuite(const GeneratorSpec& spec, const std::string& dir);

// invdrive generate SPEC --out DIR: 0 done, 1 no seed gave a scenario, 2 a bad spec.
int cmdGenerate(const std::string& spec_path, const std::string& out);

}  // namespace invd
