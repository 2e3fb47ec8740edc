// The planner factory: every built-in name, the refusals (unknown name, no weights, no LibTorch)
// and the makers its caller passes; and that the Scene reaches privileged planners only.
#include "planner/planner_factory.h"

#include <gtest/gtest.h>

#include <type_traits>

#include "planner/baselines.h"
#include "takes_scene.h"

namespace invd {
namespace {

// A stand-in for a learned planner: it records what it was handed.
class Learned : public Planner {
 public:
  std::string name() const override { return "learned"; }
  Plan plan(const Observation& obs) override {
    seen_time = obs.time;
    return {};
  }
  double seen_time = -1;
};

class Privileged : public PrivilegedPlanner {
 public:
  std::string name() const override { return "privileged"; }
  const Scene* seen = nullptr;

 protected:
  Plan planWithScene(const Observation&, const Scene& scene) override {
    seen = &scene;
    return {};
  }
};

std::string message(const std::string& name, const PlannerOptions& o = {}) {
  try {
    makePlanner(name, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerFactory, BuildsTheBaselinesByName) {
  for (const std::string n : {"sumo-expert", "idm", "constant-velocity"})
    EXPECT_EQ(makePlanner(n)->name(), n);
  EXPECT_TRUE(makePlanner("sumo-expert")->sumoDrivesEgo());
  EXPECT_TRUE(makePlanner("idm")->privileged());
  EXPECT_TRUE(makePlanner("sumo-expert")->privileged());
  EXPECT_FALSE(makePlanner("constant-velocity")->privileged());
  const auto names = plannerNames();
  for (const std::string n : {"sumo-expert", "idm", "constant-velocity", "invdriver", "ego-mlp"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(PlannerFactory, RefusesUnknownNamesAndLearnedPlannersItCannotBuild) {
  EXPECT_EQ(message("nope"), "unknown planner 'nope'");
  EXPECT_EQ(message("python:m:f"), "unknown planner 'python:m:f'");  // no extension given
  EXPECT_EQ(message("invdriver"), "--planner invdriver needs --weights CHECKPOINT");
  PlannerOptions o;
  o.weights = "w.pt";
  // Without a maker for learned planners (the simulator-only build): a clear refusal.
  EXPECT_NE(message("ego-mlp", o).find("built without LibTorch"), std::string::npos);
  EXPECT_TRUE(isLearnedPlanner("invdriver") && isLearnedPlanner("ego-mlp"));
  EXPECT_FALSE(isLearnedPlanner("idm"));
}

TEST(PlannerFactory, HandsLearnedAndOtherNamesToTheCallersMakers) {
  PlannerOptions o;
  o.weights = "w.pt";
  o.threads = 3;
  std::string learned_call, extension_call;
  o.learned = [&](const std::string& name, const PlannerOptions& opt) -> std::unique_ptr<Planner> {
    learned_call = name + " " + opt.weights + " " + std::to_string(opt.threads);
    return std::make_unique<Learned>();
  };
  o.extension = [&](const std::string& name, const PlannerOptions&) -> std::unique_ptr<Planner> {
    extension_call = name;
    if (name.rfind("python:", 0) != 0) return nullptr;
    return std::make_unique<Learned>();
  };
  EXPECT_EQ(makePlanner("invdriver", o)->name(), "learned");
  EXPECT_EQ(learned_call, "invdriver w.pt 3");
  EXPECT_EQ(makePlanner("python:m:f", o)->name(), "learned");
  EXPECT_EQ(extension_call, "python:m:f");
  EXPECT_EQ(message("other", o), "unknown planner 'other'");  // the extension returned nullptr
  EXPECT_EQ(makePlanner("idm", o)->name(), "idm");            // built-ins come first
  EXPECT_EQ(extension_call, "other");
}

TEST(PlannerInterface, OnlyPrivilegedPlannersCanBeHandedTheScene) {
  // By construction: a planner that is not privileged has no member that takes a Scene.
  static_assert(!TakesScene<Planner>::value);
  static_assert(!TakesScene<Learned>::value);
  static_assert(TakesScene<PrivilegedPlanner>::value);
  static_assert(TakesScene<IdmPlanner>::value);
  static_assert(std::is_base_of_v<PrivilegedPlanner, IdmPlanner>);
  static_assert(!std::is_base_of_v<PrivilegedPlanner, ConstantVelocityPlanner>);
  // planFrom, the loop's call: the Scene goes to the privileged planner only.
  Scene scene;
  Observation obs;
  obs.time = 2.5;
  Learned learned;
  Privileged privileged;
  planFrom(learned, obs, scene);
  planFrom(privileged, obs, scene);
  EXPECT_EQ(learned.seen_time, 2.5);
  EXPECT_EQ(privileged.seen, &scene);
  EXPECT_FALSE(learned.privileged());
  EXPECT_TRUE(privileged.privileged());
  // A privileged planner called without the Scene refuses instead of guessing.
  EXPECT_THROW(static_cast<Planner&>(privileged).plan(obs), std::logic_error);
}

}  // namespace
}  // namespace invd
