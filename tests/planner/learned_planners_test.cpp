// The LibTorch planners through the factory: built by name from real checkpoints, neither is
// privileged, so the loop never hands them the Scene (their classes have no plan taking one).
#include "planner/invdriver/learned_planners.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <type_traits>

#include "planner/invdriver/ego_mlp_planner.h"
#include "planner/invdriver/gt_planner.h"
#include "planner/invdriver/inference.h"
#include "planner/invdriver/model/model.h"
#include "sim/world/frames.h"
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

// A road along the ego's heading (yaw 0.3 at (100, 50)) with dividers and a car `ahead` m in front.
Scene roadScene(double ahead) {
  Scene scene;
  scene.time = 3.0;
  scene.ego.pose = Pose2{100, 50, 0.3};
  scene.ego.speed = 8;
  scene.command = Command::straight;
  scene.target = egoToWorld(scene.ego.pose, Vec2(30, 0));
  for (double y : {-5.25, -1.75, 1.75, 5.25}) {
    MapElement el;
    el.cls = std::abs(y) > 3 ? MapClass::boundary : MapClass::divider;
    for (double x = -40; x <= 40; x += 10) el.points.push_back(egoToWorld(scene.ego.pose, {x, y}));
    scene.map.push_back(el);
  }
  Agent lead;
  lead.id = "lead";
  const Vec2 c = egoToWorld(scene.ego.pose, Vec2(ahead, 0));
  lead.box = {c.x(), c.y(), 0.3, 4.5, 1.9};
  scene.agents.push_back(lead);
  return scene;
}

TEST(LearnedPlanners, OnGroundTruthPerceptionInVDriverIsPrivilegedAndReadsTheScene) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "invd_gt_planner_test.pt").string();
  InvDriverConfig c;
  c.perception = "ground_truth";
  torch::manual_seed(0);
  InvDriverModel model(c);
  saveCheckpoint(path, model);
  PlannerOptions o = learned("");
  o.weights = path;
  const auto planner = makePlanner("invdriver", o);
  EXPECT_EQ(planner->name(), "invdriver");
  EXPECT_TRUE(planner->privileged());
  EXPECT_TRUE(planner->needsSceneMap());
  EXPECT_FALSE(planner->needsImages());
  EXPECT_THROW(planner->plan(Observation{}), std::logic_error);
  const Plan near = planFrom(*planner, Observation{}, roadScene(8));
  const Plan far = planFrom(*planner, Observation{}, roadScene(25));
  ASSERT_EQ(near.modes.size(), 3u);
  ASSERT_EQ(near.best().points.size(), 6u);
  double moved = 0;
  for (size_t i = 0; i < 6; ++i)
    moved = std::max(moved, (near.best().points[i] - far.best().points[i]).norm());
  EXPECT_GT(moved, 1e-5) << "the plan does not read the agents";
  // A camera InVDriver cannot be wrapped as one.
  InvDriverPlannerOptions po;
  po.threads = 1;
  EXPECT_THROW(InvDriverGtPlanner(std::make_unique<InvDriverPlanner>(
                   InvDriverConfig{}, CameraRig::nuscenes(176, 99), po)),
               std::invalid_argument);
}

}  // namespace
}  // namespace invd
