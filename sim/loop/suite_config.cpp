// loadSuite and isSuiteFile (config.h): a suite YAML -> SuiteSpec, its scenario globs resolved.
#include <glob.h>

#include <algorithm>
#include <filesystem>

#include "sim/loop/config.h"
#include "sim/loop/yaml_reader.h"

namespace invd {
namespace fs = std::filesystem;

bool isSuiteFile(const std::string& path) {
  const YAML::Node root = parseYamlFile(path);
  return root.IsMap() && root["scenarios"];
}

SuiteSpec loadSuite(const std::string& path) {
  const YAML::Node root = parseYamlFile(path);
  YamlReader r(root, path, "");
  SuiteSpec s;
  s.file = path;
  s.name = plainName(r);
  const auto patterns = r.value<std::vector<std::string>>("scenarios", {}, true);
  const bool allow_duplicates = r.value<bool>("allow_duplicates", false);
  s.seeds = r.value<std::vector<int>>("seeds", {});
  for (size_t i = 0; i < s.seeds.size(); ++i)
    if (std::count(s.seeds.begin(), s.seeds.begin() + long(i), s.seeds[i]))
      r.fail(r.get("seeds"), "seeds", "seed " + std::to_string(s.seeds[i]) + " is given twice");
  r.finish();
  const fs::path dir = fs::path(path).parent_path();
  std::vector<size_t> entry_of;  // the entry (index into patterns) that listed each file
  for (size_t e = 0; e < patterns.size(); ++e) {
    const std::string& pattern = patterns[e];
    const std::string full = (dir / pattern).lexically_normal().string();
    glob_t g{};
    std::vector<std::string> found;
    if (glob(full.c_str(), 0, nullptr, &g) == 0)
      for (size_t i = 0; i < g.gl_pathc; ++i) found.push_back(g.gl_pathv[i]);
    globfree(&g);
    if (found.empty()) r.fail(r.get("scenarios"), "scenarios", "'" + pattern + "' matches no file");
    std::sort(found.begin(), found.end());
    for (auto& f : found) {
      const auto seen = std::find(s.scenario_files.begin(), s.scenario_files.end(), f);
      if (seen == s.scenario_files.end()) {
        s.scenario_files.push_back(f);
        entry_of.push_back(e);
        continue;
      }
      // Listed twice: a mistake unless the suite allows it (then the scenario runs once).
      if (allow_duplicates) continue;
      const YAML::Node entries = root["scenarios"];
      const size_t first = entry_of[size_t(seen - s.scenario_files.begin())];
      r.fail(entries[e], "scenarios",
             fs::path(f).filename().string() + " is listed twice: by '" + patterns[first] +
                 "' (line " + std::to_string(entries[first].Mark().line + 1) + ") and by '" +
                 pattern + "' (line " + std::to_string(entries[e].Mark().line + 1) +
                 "); remove one, or say allow_duplicates: true");
    }
  }
  return s;
}

}  // namespace invd
