// runOne: the renderer draws the run's one rig (RunOneOptions::rig), the object the image planner
// was built with, so what the planner reads has that rig's cameras, names and sizes.
#include "tools/suite/run_one.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "planner/planner.h"
#include "sim/loop/config.h"
#include "sim/traffic/network.h"

namespace invd {
namespace {

// An image planner that records the views it is given and drives straight on at 5 m/s.
class ViewRecorder : public Planner {
 public:
  std::string name() const override { return "view-recorder"; }
  bool needsImages() const override { return true; }
  Plan plan(const Observation& obs) override {
    views.push_back(obs.images);
    Trajectory t;
    for (int k = 1; k <= 6; ++k) t.points.push_back({2.5 * k, 0});
    Plan p;
    p.modes = {t};
    return p;
  }
  std::vector<std::vector<CameraImage>> views;
};

TEST(RunOne, ThePlannerReadsTheRigTheRunWasGiven) {
  ScenarioSpec spec =
      loadScenario(std::string(INVD_SOURCE_DIR) + "/scenarios/smoke/smoke-arterial-straight.yaml");
  const RoadNetwork net = RoadNetwork::load(spec.map_path);
  resolveAndCheck(spec, net);
  spec.duration = 2;
  RunOneOptions o;
  o.rig = CameraRig::nuscenes(64, 36);  // not the default size: a second rig would show
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "run_one_rig";
  o.out = (dir / "scenarios" / "result.json").string();
  ViewRecorder planner;
  ASSERT_EQ(runOne(spec, net, planner, o), 0);
  ASSERT_FALSE(planner.views.empty());
  for (const auto& views : planner.views) {
    ASSERT_EQ(views.size(), o.rig.cameras.size());
    for (size_t i = 0; i < views.size(); ++i) {
      EXPECT_EQ(views[i].camera, o.rig.cameras[i].name);
      EXPECT_EQ(views[i].width, o.rig.cameras[i].width);
      EXPECT_EQ(views[i].height, o.rig.cameras[i].height);
      EXPECT_EQ(views[i].rgb.size(), size_t(64 * 36 * 3));
    }
  }
}

}  // namespace
}  // namespace invd
