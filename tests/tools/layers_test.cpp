// The layer table of README.md "Layers" (DESIGN.md), checked on the sources: every #include of
// every file in sim/ render/ planner/ tools/ must be an edge the table allows, and each
// library's CMake dependencies must agree with what its folder includes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

const std::vector<std::string> kLayers = {
    "sim/world", "sim/traffic",  "sim/collision", "sim/metrics",  "sim/loop", "render",
    "planner",   "tools/report", "tools/suite",   "tools/pybind", "tools"};

// Which layers each layer may include (itself always). tools may include everything.
const std::map<std::string, std::set<std::string>> kMayInclude = {
    {"sim/world", {}},
    {"sim/traffic", {"sim/world"}},
    {"sim/collision", {"sim/world"}},
    {"sim/metrics", {"sim/world"}},
    {"render", {"sim/world"}},
    {"planner", {"sim/world"}},
    {"sim/loop", {"sim/world", "sim/traffic", "sim/collision", "sim/metrics", "render", "planner"}},
    {"tools/report", {"sim/world", "sim/metrics", "render"}},
    {"tools/suite",
     {"sim/world", "sim/traffic", "sim/collision", "sim/metrics", "sim/loop", "render", "planner",
      "tools/report"}},
    {"tools/pybind",
     {"sim/world", "sim/traffic", "sim/collision", "sim/metrics", "sim/loop", "render", "planner",
      "tools/report", "tools/suite"}},
};

// Of planner/, the loop, the suites and the Python module see the interface, the factory, the
// interface of a planner that hands out labels (what the recorder reads of the DAgger mixture)
// and the dataset format (with the labels a sample holds of a scene): never a concrete planner.
const std::set<std::string> kPlannerSeenByTheLoop = {
    "planner/planner.h", "planner/planner_factory.h", "planner/labelled_planner.h",
    "planner/dataset.h", "planner/scene_labels.h"};

// Third-party headers (by their first path part) and the only layers that may include them.
const std::map<std::string, std::set<std::string>> kThirdParty = {
    {"libsumo", {"sim/traffic"}},
    {"utils", {"sim/traffic"}},  // SUMO
    {"fcl", {"sim/collision"}},  // FCL
    {"GL", {"render"}},          // OSMesa
    {"torch", {"planner"}},
    {"ATen", {"planner"}},
    {"c10", {"planner"}},  // LibTorch
    {"pybind11", {"tools/pybind"}},
};

// Generated headers that a layer includes by bare name.
const std::map<std::string, std::string> kGenerated = {{"invd_version.h", "tools/suite"}};

std::string layerOf(const std::string& path) {
  std::string best;
  for (const auto& l : kLayers)
    if (path.rfind(l + "/", 0) == 0 && l.size() > best.size()) best = l;
  return best;
}

struct Include {
  std::string file;
  int line;
  bool quoted;
  std::string target;
};

std::vector<Include> includesOf(const fs::path& root, const std::string& rel) {
  static const std::regex re(R"(^\s*#\s*include\s*([<"])([^">]+)[">])");
  std::vector<Include> out;
  std::ifstream in(root / rel);
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    std::smatch m;
    if (std::regex_search(text, m, re)) out.push_back({rel, n, m[1] == "\"", m[2]});
  }
  return out;
}

std::vector<std::string> sources(const fs::path& root) {
  std::vector<std::string> files;
  for (const std::string top : {"sim", "render", "planner", "tools"})
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".h" || ext == ".cpp" || ext == ".hpp" || ext == ".cc"))
        files.push_back(fs::relative(e.path(), root).generic_string());
    }
  return files;
}

// Why the include breaks the table ("" when it is allowed).
std::string violation(const Include& inc) {
  const std::string from = layerOf(inc.file);
  if (from == "tools") return "";
  if (!inc.quoted) {
    const std::string first = inc.target.substr(0, inc.target.find('/'));
    const auto t = kThirdParty.find(first);
    if (t == kThirdParty.end() || t->second.count(from)) return "";
    return "third-party " + first + " is for " + *t->second.begin() + " only";
  }
  const auto g = kGenerated.find(inc.target);
  if (g != kGenerated.end()) return g->second == from ? "" : "generated header of " + g->second;
  const std::string to = layerOf(inc.target);
  if (to.empty()) return "not a path from the repository root";
  if (to == from) return "";
  if (!kMayInclude.at(from).count(to)) return from + " may not include " + to;
  if (to == "planner" && !kPlannerSeenByTheLoop.count(inc.target))
    return from + " may include the planner interface and factory only, not a concrete planner";
  return "";
}

TEST(Layers, EveryIncludeIsAnEdgeOfTheTable) {
  const fs::path root = INVD_SOURCE_DIR;
  size_t checked = 0;
  std::ostringstream bad;
  for (const auto& f : sources(root))
    for (const Include& inc : includesOf(root, f)) {
      ++checked;
      const std::string why = violation(inc);
      if (!why.empty())
        bad << inc.file << ":" << inc.line << ": " << inc.target << ": " << why << "\n";
    }
  EXPECT_GT(checked, 500u) << "the sources were not found under " << root;
  EXPECT_EQ(bad.str(), "");
}

TEST(Layers, TheCheckRefusesTheEdgesTheTableForbids) {
  auto why = [](const std::string& file, const std::string& target, bool quoted = true) {
    return violation({file, 1, quoted, target});
  };
  EXPECT_NE(why("planner/baselines.h", "sim/traffic/network.h"), "");
  EXPECT_NE(why("planner/invdriver/model/model.cpp", "sim/collision/ttc.h"), "");
  EXPECT_NE(why("planner/mixture.cpp", "render/bev_canvas.h"), "");
  EXPECT_NE(why("planner/dataset.cpp", "libsumo/libsumo.h", false), "");
  EXPECT_NE(why("planner/dataset.cpp", "GL/osmesa.h", false), "");
  EXPECT_NE(why("planner/dataset.cpp", "fcl/narrowphase/collision.h", false), "");
  EXPECT_NE(why("render/bev_canvas.h", "planner/planner.h"), "");
  EXPECT_NE(why("render/mesh.cpp", "libsumo/libsumo.h", false), "");
  EXPECT_NE(why("sim/collision/infractions.h", "sim/metrics/records.h"), "");
  EXPECT_NE(why("sim/metrics/scenario_metrics.h", "sim/collision/ttc.h"), "");
  EXPECT_NE(why("sim/loop/scenario_runner.cpp", "planner/baselines.h"), "");
  EXPECT_NE(why("tools/suite/run_one.cpp", "planner/invdriver/inference.h"), "");
  EXPECT_NE(why("sim/loop/dataset_recorder.h", "planner/mixture.h"), "");
  EXPECT_NE(why("sim/loop/scenario_runner.cpp", "tools/report/results.h"), "");
  EXPECT_NE(why("tools/report/results.cpp", "sim/loop/scenario_runner.h"), "");
  EXPECT_NE(why("tools/report/run_trace.cpp", "sim/traffic/map_extraction.h"), "");
  EXPECT_EQ(why("tools/suite/run_one.cpp", "tools/report/results.h"), "");
  EXPECT_NE(why("sim/world/types.h", "sim/loop/config.h"), "");
  EXPECT_NE(why("sim/loop/config.h", "config.h"), "");  // relative: not a repository path
  EXPECT_EQ(why("sim/loop/scenario_runner.cpp", "planner/planner_factory.h"), "");
  EXPECT_EQ(why("planner/invdriver/model/model.cpp", "torch/torch.h", false), "");
  EXPECT_EQ(why("tools/bench.cpp", "planner/baselines.h"), "");
}

// invd_library(NAME SOURCES ... DEPS ...) and target_link_libraries(NAME ...): NAME's invd_*
// dependencies, per folder.
struct Library {
  std::string layer;
  std::set<std::string> deps;
};

std::map<std::string, Library> libraries(const fs::path& root) {
  static const std::regex call(R"((invd_library|target_link_libraries)\(\s*(invd_\w+)([^)]*)\))");
  static const std::regex dep(R"(\binvd_\w+\b)");
  std::map<std::string, Library> libs;
  for (const std::string top : {"sim", "render", "planner", "tools"})
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      if (e.path().filename() != "CMakeLists.txt") continue;
      std::ifstream in(e.path());
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      const std::string folder = fs::relative(e.path().parent_path(), root).generic_string();
      for (std::sregex_iterator m(text.begin(), text.end(), call), end; m != end; ++m) {
        Library& lib = libs[(*m)[2]];
        lib.layer = layerOf(folder + "/");
        const std::string args = (*m)[3];
        for (std::sregex_iterator d(args.begin(), args.end(), dep); d != end; ++d)
          lib.deps.insert((*d)[0]);
      }
    }
  return libs;
}

TEST(Layers, LibraryDependenciesAgreeWithTheIncludes) {
  const fs::path root = INVD_SOURCE_DIR;
  const auto libs = libraries(root);
  for (const std::string name :
       {"invd_world", "invd_traffic", "invd_collision", "invd_metrics", "invd_loop", "invd_render",
        "invd_planner", "invd_invdriver", "invd_report", "invd_suite", "invd_step_api"})
    ASSERT_TRUE(libs.count(name)) << name << " not found in the CMakeLists";
  // Every layer a library depends on, directly or through others.
  std::map<std::string, std::set<std::string>> reach;
  for (const auto& [name, lib] : libs) {
    std::set<std::string> seen, todo = lib.deps;
    while (!todo.empty()) {
      const std::string d = *todo.begin();
      todo.erase(todo.begin());
      if (!seen.insert(d).second || !libs.count(d)) continue;
      for (const auto& dd : libs.at(d).deps) todo.insert(dd);
    }
    for (const auto& d : seen)
      if (libs.count(d)) reach[name].insert(libs.at(d).layer);
  }
  std::ostringstream bad;
  for (const auto& [name, lib] : libs)
    for (const auto& d : lib.deps)
      if (libs.count(d) && libs.at(d).layer != lib.layer &&
          !kMayInclude.at(lib.layer).count(libs.at(d).layer))
        bad << name << " (" << lib.layer << ") links " << d << " (" << libs.at(d).layer << ")\n";
  // What a folder includes, its library must link.
  std::map<std::string, std::set<std::string>> included;  // layer -> layers it includes
  for (const auto& f : sources(root))
    for (const Include& inc : includesOf(root, f)) {
      const std::string from = layerOf(f), to = inc.quoted ? layerOf(inc.target) : "";
      if (!to.empty() && to != from) included[from].insert(to);
    }
  for (const auto& [name, lib] : libs)
    for (const auto& to : included[lib.layer])
      if (!reach[name].count(to))
        bad << name << " (" << lib.layer << ") includes " << to << " but does not link it\n";
  EXPECT_FALSE(reach["invd_collision"].count("sim/metrics"));
  EXPECT_FALSE(reach["invd_render"].count("planner"));
  EXPECT_FALSE(reach["invd_loop"].count("tools/suite"));
  EXPECT_FALSE(reach["invd_report"].count("sim/loop"));
  EXPECT_EQ(bad.str(), "");
}

}  // namespace
