// The LibTorch planners through the factory: built by name from real checkpoints, neither is
// privileged, so the loop never hands them the Scene (their classes have no plan taking one).
#include "planner/invdriver/learned_planners.h"

#include <gtest/gtest.h>

#include <type_traits>

#include "planner/invdriver/ego_mlp_planner.h"
#include "planner/invdriver/inference.h"
#include "takes_scene.h"

namespace invd {
namespace {

static_assert(!TakesScene<InvDriverPlanner>::value, "InVDriver must not be able to read a Scene");
static_assert(!TakesScene<EgoMlpPlanner>::value, "the ego MLP must not be able to read a Scene");
static_assert(!std::is_base_of_v<PrivilegedPlanner, InvDriverPlanner>);
static_assert(!std::is_base_of_v<PrivilegedPlanner, EgoMlpPlanner>);

PlannerOptions learned(const std::string& weights) {
  PlannerOptions o;
  o.weights = std::string(INVD_SOURCE_DIR) + "/planner/weights/" + weights;
  o.threads = 1;
  o.learned = makeLearnedPlanner;
  return o;
}

TEST(LearnedPlanners, TheFactoryBuildsThemFromCheckpointsAndTheyAreNotPrivileged) {
  const auto inv = makePlanner("invdriver", learned("invdriver-masked.pt"));
  EXPECT_EQ(inv->name(), "invdriver");
  EXPECT_TRUE(inv->needsImages());
  EXPECT_FALSE(inv->privileged());
  const auto mlp = makePlanner("ego-mlp", learned("ego-mlp/ego-mlp.pt"));
  EXPECT_EQ(mlp->name(), "ego-mlp");
  EXPECT_FALSE(mlp->privileged());
  // planFrom gives it the Observation alone; it plans from the ego status.
  Observation obs;
  obs.speed = 5;
  EXPECT_FALSE(planFrom(*mlp, obs, Scene{}).modes.empty());
  EXPECT_TRUE(makeLearnedPlanner("idm", learned("")) == nullptr);  // not one of its names
  EXPECT_ANY_THROW(makePlanner("ego-mlp", learned("no-such.pt")));
}

}  // namespace
}  // namespace invd
