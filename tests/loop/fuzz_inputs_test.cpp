// Seeded mutations of the committed scenarios, suites, model and DAgger configs and a loop
// config: deleted and repeated lines, swapped types, numbers set to NaN, inf, -1 and 1e300,
// truncation, random bytes, deep nesting. Every case either loads or is refused with an error
// that says where; none crashes or runs past 10 s. A sample goes through `invdrive check`, which
// must exit 0 or 2 with a message and write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <tuple>

#ifdef INVD_FULL_BUILD
#include "planner/invdriver/model/config.h"
#endif
#include "sim/loop/config.h"
#include "sim/traffic/route_path.h"
#include "sim/traffic/scenario.h"

namespace invd {
namespace {
namespace fs = std::filesystem;

const fs::path kSource = INVD_SOURCE_DIR;
constexpr int kCases = 1200;

enum class Kind { scenario, suite, model, dagger, loop };

struct Input {
  Kind kind;
  std::string text;
};

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<Input> inputs() {
  std::vector<Input> out;
  for (const auto& dir : fs::directory_iterator(kSource / "scenarios")) {
    if (!dir.is_directory()) continue;
    const bool suites = dir.path().filename() == "suites";
    for (const auto& f : fs::directory_iterator(dir.path()))
      if (f.path().extension() == ".yaml")
        out.push_back({suites ? Kind::suite : Kind::scenario, readText(f.path())});
  }
  for (const auto& f : fs::directory_iterator(kSource / "planner/configs")) {
    if (f.path().extension() != ".yaml") continue;
    const bool dagger = f.path().filename().string().rfind("dagger", 0) == 0;
#ifndef INVD_FULL_BUILD
    if (!dagger) continue;  // model configs need planner/invdriver
#endif
    out.push_back({dagger ? Kind::dagger : Kind::model, readText(f.path())});
  }
  out.push_back({Kind::loop,
                 "replan_period: 0.5\ntimeout_factor: 20\non_collision: end\n"
                 "route_deviation_time: 2\ncontroller:\n  lookahead_min: 4\n  speed_gain: 1.5\n"
                 "limits: {max_steer: 0.6, max_accel: 3, max_decel: 8}\n"});
  std::sort(out.begin(), out.end(), [](const Input& a, const Input& b) {
    return std::tie(a.kind, a.text) < std::tie(b.kind, b.text);
  });
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

std::string joined(const std::vector<std::string>& ls) {
  std::string s;
  for (const auto& l : ls) s += l + "\n";
  return s;
}

std::string mutate(const std::string& text, std::mt19937& rng, int op) {
  auto pick = [&](size_t n) { return n ? size_t(rng() % n) : 0; };
  std::vector<std::string> ls = lines(text);
  static const std::vector<std::string> values = {
      ".nan",        ".inf",   "-.inf",        "-1",     "1e300",
      "[1, 2]",      "{a: 1}", "abc",          "''",     "~",
      "0x10",        "true",   "-0",           "1e-300", "999999999999999999999",
      "\"\\u0000\"", "[[[]]]", "!!binary AAAA"};
  switch (op) {
    case 0:  // delete a line (a deleted key)
      if (!ls.empty()) ls.erase(ls.begin() + long(pick(ls.size())));
      return joined(ls);
    case 1: {  // a value swapped for another type or an extreme number
      if (ls.empty()) return text;
      std::string& l = ls[pick(ls.size())];
      const auto colon = l.find(": ");
      const std::string v = values[pick(values.size())];
      if (colon != std::string::npos)
        l = l.substr(0, colon + 2) + v;
      else
        l += " " + v;
      return joined(ls);
    }
    case 2:  // truncated
      return text.substr(0, pick(text.size() + 1));
    case 3: {  // random bytes
      std::string s = text;
      const int n = 1 + int(pick(16));
      for (int i = 0; i < n; ++i) s.insert(pick(s.size() + 1), 1, char(rng() % 256));
      return s;
    }
    case 4: {  // deep nesting, flow or block
      const int depth = 50 + int(pick(20000));
      std::string s = "name: deep\nx: ";
      if (rng() % 2) {
        s += std::string(size_t(depth), '[');
      } else {
        for (int i = 0; i < depth; ++i) s += "\n" + std::string(size_t(i % 2000), ' ') + "a:";
      }
      return rng() % 2 ? s : text + s;
    }
    case 5:  // a line given twice
      if (!ls.empty()) {
        const size_t i = pick(ls.size());
        ls.insert(ls.begin() + long(pick(ls.size() + 1)), ls[i]);
      }
      return joined(ls);
    default:  // two mutations
      return mutate(mutate(text, rng, int(pick(6))), rng, int(pick(6)));
  }
}

// Where the mutated files live: maps/ and the scenario folders are links to the source tree, so
// the committed relative paths (../../maps, ../smoke/*.yaml, ../weights) resolve.
fs::path sandbox(const std::string& name) {
  const fs::path root = fs::path(testing::TempDir()) / name;
  fs::remove_all(root);
  fs::create_directories(root / "scenarios/mut");
  fs::create_directories(root / "planner/mut");
  fs::create_directory_symlink(kSource / "maps", root / "maps");
  for (const auto& d : fs::directory_iterator(kSource / "scenarios"))
    if (d.is_directory())
      fs::create_directory_symlink(d.path(), root / "scenarios" / d.path().filename());
  fs::create_directory_symlink(kSource / "planner/weights", root / "planner/weights");
  return root;
}

fs::path caseFile(const fs::path& root, Kind kind) {
  return kind == Kind::model || kind == Kind::dagger ? root / "planner/mut/case.yaml"
                                                     : root / "scenarios/mut/case.yaml";
}

// Loads one case in this process. Returns "" when it loaded, else the error's message; throws
// (failing the test) on anything that is not a clear input error.
std::string loadCase(Kind kind, const std::string& file, std::map<std::string, RoadNetwork>& nets) {
  try {
    switch (kind) {
      case Kind::scenario: {
        ScenarioSpec s = loadScenario(file);
        auto it = nets.find(s.map_path);
        if (it == nets.end()) it = nets.emplace(s.map_path, RoadNetwork::load(s.map_path)).first;
        resolveAndCheck(s, it->second);
        layOutRoute(it->second, s.ego.route.edges, s.ego.depart_lane);
        break;
      }
      case Kind::suite:
        loadSuite(file);
        break;
      case Kind::model:
#ifdef INVD_FULL_BUILD
        fromJson(loadYamlAsJson(file));
#endif
        break;
      case Kind::dagger:
        loadDaggerConfig(file);
        break;
      case Kind::loop:
        loadLoopConfig(file);
        break;
    }
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::invalid_argument& e) {  // InvDriverConfig's own checks
    return e.what();
  } catch (const std::runtime_error& e) {  // network, route and lane checks
    return e.what();
  }
  return "";
}

TEST(FuzzInputs, EveryMutationLoadsOrIsRefusedWithAReason) {
  const fs::path root = sandbox("invd_fuzz_load");
  const auto base = inputs();
  ASSERT_GT(base.size(), 40u);
  std::mt19937 rng(20261215);
  std::map<std::string, RoadNetwork> nets;
  int refused = 0, loaded = 0;
  double slowest = 0;
  for (int i = 0; i < kCases; ++i) {
    const Input& in = base[size_t(rng() % base.size())];
    const std::string text = mutate(in.text, rng, int(rng() % 7));
    const fs::path file = caseFile(root, in.kind);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    const auto t0 = std::chrono::steady_clock::now();
    std::string why;
    try {
      why = loadCase(in.kind, file.string(), nets);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "case " << i << ": unclear error " << typeid(e).name() << ": " << e.what()
                    << "\n---\n"
                    << text.substr(0, 400);
      continue;
    }
    slowest = std::max(
        slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (why.empty()) {
      ++loaded;
    } else {
      ++refused;
      EXPECT_GT(why.size(), 10u) << "case " << i << ": " << why;
    }
  }
  EXPECT_EQ(loaded + refused, kCases);
  EXPECT_GT(refused, kCases / 3);
  EXPECT_GT(loaded, 10);  // mutations that keep a file valid still load
  EXPECT_LT(slowest, 10.0) << "a case ran past 10 s";
  std::printf("fuzz: %d cases, %d loaded, %d refused, slowest %.2f s\n", kCases, loaded, refused,
              slowest);
}

#ifdef INVD_FULL_BUILD
TEST(FuzzInputs, CheckExitsWithZeroOrTwoAndWritesNothing) {
  const fs::path root = sandbox("invd_fuzz_check");
  const auto base = inputs();
  std::mt19937 rng(7);
  const std::string invdrive = std::string(INVD_BINARY_DIR) + "/tools/invdrive";
  int cases = 0;
  for (int i = 0; cases < 30 && i < 1000; ++i) {
    const Input& in = base[size_t(rng() % base.size())];
    if (in.kind != Kind::scenario && in.kind != Kind::model) continue;
    const std::string text = mutate(in.text, rng, int(rng() % 7));
    const fs::path file = caseFile(root, in.kind);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    const fs::path log = root / "check.log";
    const std::string args = in.kind == Kind::model
                                 ? kSource.string() +
                                       "/scenarios/smoke/smoke-arterial-straight.yaml"
                                       " --model-config " +
                                       file.string()
                                 : file.string();
    const int rc = std::system(
        ("timeout 10 " + invdrive + " check " + args + " > " + log.string() + " 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    const int code = WEXITSTATUS(rc);
    EXPECT_TRUE(code == 0 || code == 2) << "exit " << code << " for\n" << text.substr(0, 400);
    EXPECT_GT(fs::file_size(log), 4u);
    size_t entries = 0;
    for (const auto& e : fs::recursive_directory_iterator(root / "scenarios/mut"))
      (void)e, ++entries;
    for (const auto& e : fs::recursive_directory_iterator(root / "planner/mut")) (void)e, ++entries;
    EXPECT_EQ(entries, 1u) << "check wrote a file";
    fs::remove(file);
    ++cases;
  }
  EXPECT_EQ(cases, 30);
}
#endif

}  // namespace
}  // namespace invd
