// Expert rollouts to samples, with the real SUMO and OSMesa renderer, on a smoke scenario.
#include "sim/loop/dataset_recorder.h"

#include <gtest/gtest.h>

#include <fstream>

#include "planner/baselines.h"
#include "planner/mixture.h"
#include "sim/metrics/scenario_metrics.h"
#include "sim/metrics/suite_metrics.h"
#include "sim/traffic/route_path.h"
#include "sim/world/frames.h"
#include "sim/world/polyline.h"

namespace invd {
namespace {

TEST(DatasetRecorder, SamplesCarryConsistentLabelsAndImages) {
  ScenarioSpec spec = loadScenario(std::string(INVD_SOURCE_DIR) +
                                   "/scenarios/smoke/smoke-arterial-lead-brake.yaml");
  const RoadNetwork net = RoadNetwork::load(spec.map_path);
  resolveAndCheck(spec, net);
  const ExtractedMap map = extractMap(net);
  RenderConfig rc;
  rc.width = 64;
  rc.height = 36;
  SceneRenderer renderer(rc);
  const LoopConfig loop;
  const Shard shard = recordExpertRollout({spec, net, map, 0, loop, false}, renderer, rc.rig());
  ASSERT_GE(shard.samples.size(), 10u);  // 2 Hz until the ego reaches the route's end
  ASSERT_EQ(shard.rig.size(), 6u);
  for (size_t i = 0; i < shard.samples.size(); ++i) {
    const DatasetSample& s = shard.samples[i];
    ASSERT_EQ(s.jpeg.size(), 6u);
    // Depth pooled at stride 8 (DatasetOptions' default): 8 x 5 cells per camera; the bottom
    // row's centre cell of CAM_FRONT sees the road a few metres ahead.
    ASSERT_EQ(s.depth_cm.size(), 6u);
    ASSERT_EQ(s.depth_w, 8);
    ASSERT_EQ(s.depth_h, 5);
    ASSERT_EQ(s.depth_cm[1].size(), 40u);
    const uint16_t road = s.depth_cm[1][4 * 8 + 4];
    EXPECT_GT(road, 100);
    EXPECT_LT(road, 1500);
    // The drivable mask: the ego stands on the road, and 14 m to either side of an arterial is
    // off it somewhere.
    ASSERT_EQ(s.drivable.size(), size_t((kDrivableW * kDrivableH + 7) / 8));
    EXPECT_TRUE(s.drivableAt(kDrivableW / 2, kDrivableH / 2));
    EXPECT_FALSE(s.drivableAt(kDrivableW / 2, 1) && s.drivableAt(kDrivableW / 2, kDrivableH - 2));
    ASSERT_EQ(s.ego_future.size(), size_t(kFutureSteps));
    EXPECT_NEAR(s.time, 0.1 + 0.5 * double(i), 1e-6);
    for (const auto& m : s.map) {
      ASSERT_EQ(m.points.size(), size_t(kMapPoints));
      for (const auto& p : m.points) {
        EXPECT_LE(std::abs(p.x()), kRangeX + 1e-6);
        EXPECT_LE(std::abs(p.y()), kRangeY + 1e-6);
      }
    }
    // The ego drives forward: the future moves ahead, sideways at most a lane change (the
    // expert overtakes the braking lead).
    if (s.ego_future_valid.back() && s.speed > 2) {
      EXPECT_GT(s.ego_future.back().x(), 3.0);
      EXPECT_LT(std::abs(s.ego_future.back().y()), 4.5);
    }
  }
  // The lead car (30 m ahead at the start) is labelled ahead in the ego lane once in range,
  // and its first future point lies ahead of where it is.
  bool lead = false;
  for (const auto& smp : shard.samples)
    for (const auto& a : smp.agents)
      if (a.id == "lead" && !lead && smp.time < 3.0) {
        lead = true;
        EXPECT_GT(a.box.x, 15);
        EXPECT_LT(std::abs(a.box.y), 1.0);
        EXPECT_EQ(a.future_valid[0], 1);
        EXPECT_GT(a.future[0].x(), a.box.x);
      }
  EXPECT_TRUE(lead);
  // The last samples lack a full future.
  EXPECT_EQ(shard.samples.back().ego_future_valid.back(), 0);
  const auto images = decodeImages(shard, shard.samples[0]);
  EXPECT_EQ(images[1].width, 64);
  EXPECT_EQ(images[1].height, 36);
}

TEST(DatasetRecorder, VariationIsSeededAndBounded) {
  ScenarioSpec spec;
  spec.name = "x";
  spec.traffic.vehicles_per_hour = 1000;
  const ScenarioSpec a = varyScenario(spec, 1), b = varyScenario(spec, 1),
                     c = varyScenario(spec, 2);
  EXPECT_EQ(a.traffic.vehicles_per_hour, b.traffic.vehicles_per_hour);
  EXPECT_EQ(a.render.sun_elevation, b.render.sun_elevation);
  EXPECT_NE(a.traffic.vehicles_per_hour, c.traffic.vehicles_per_hour);
  EXPECT_GE(a.traffic.vehicles_per_hour, 700);
  EXPECT_LE(a.traffic.vehicles_per_hour, 1300);
  EXPECT_GE(a.render.sun_elevation, 5);
}

}  // namespace
}  // namespace invd

namespace invd {
namespace {

struct Arterial {
  ScenarioSpec spec;
  RoadNetwork net;
  ExtractedMap map;
  explicit Arterial(const std::string& file)
      : spec(loadScenario(file)), net(RoadNetwork::load(spec.map_path)), map(extractMap(net)) {
    resolveAndCheck(spec, net);
  }
};

const std::string kLeadBrake =
    std::string(INVD_SOURCE_DIR) + "/scenarios/smoke/smoke-arterial-lead-brake.yaml";

// The teacher, keeping every plan it made.
class RecordingIdm : public IdmPlanner {
 public:
  explicit RecordingIdm(std::vector<Plan>* plans) : plans_(plans) {}

 protected:
  Plan planWithScene(const Observation& obs, const Scene& scene) override {
    plans_->push_back(IdmPlanner::planWithScene(obs, scene));
    return plans_->back();
  }

 private:
  std::vector<Plan>* plans_;
};

MixturePlanner mixture(std::unique_ptr<Planner> teacher, double beta) {
  MixtureOptions o;
  o.beta = beta;
  return MixturePlanner(std::make_unique<ConstantVelocityPlanner>(), std::move(teacher), o);
}

TEST(OnPolicy, MixtureWithBetaOneReproducesTheTeachersRun) {
  const Arterial a(kLeadBrake);
  const LoopConfig loop;
  IdmPlanner idm;
  MixturePlanner m = mixture(std::make_unique<IdmPlanner>(), 1.0);
  const RunRecord ref = runClosedLoop({a.spec, a.net, a.map, 0, loop, false}, idm);
  const RunRecord mix = runClosedLoop({a.spec, a.net, a.map, 0, loop, false}, m);
  ASSERT_EQ(ref.ticks.size(), mix.ticks.size());
  for (size_t i = 0; i < ref.ticks.size(); ++i) {
    EXPECT_EQ(ref.ticks[i].ego_pose.x, mix.ticks[i].ego_pose.x) << i;
    EXPECT_EQ(ref.ticks[i].ego_pose.y, mix.ticks[i].ego_pose.y) << i;
  }
  EXPECT_EQ(toJson(computeMetrics(ref)).dump(), toJson(computeMetrics(mix)).dump());
}

TEST(OnPolicy, EveryLabelIsTheTeachersPlanFromThatState) {
  const Arterial a(kLeadBrake);
  std::vector<Plan> teacher_plans;
  MixturePlanner m = mixture(std::make_unique<RecordingIdm>(&teacher_plans), 0.0);
  RenderConfig rc;
  rc.width = 48;
  rc.height = 32;
  SceneRenderer renderer(rc);
  LoopConfig loop;
  loop.on_collision = "continue";  // constant velocity runs into the braking lead
  const Shard shard =
      recordMixtureRollout({a.spec, a.net, a.map, 0, loop, false}, m, renderer, rc.rig());
  ASSERT_EQ(shard.samples.size(), teacher_plans.size());
  ASSERT_GE(shard.samples.size(), 12u);
  bool teacher_brakes_where_the_learner_does_not = false;
  for (size_t i = 0; i < shard.samples.size(); ++i) {
    const DatasetSample& s = shard.samples[i];
    EXPECT_NEAR(s.time, 0.5 * double(i), 1e-6);  // the state the plan was made in
    ASSERT_EQ(s.jpeg.size(), 6u);
    for (int k = 0; k < kFutureSteps; ++k) {
      EXPECT_EQ(s.ego_future[size_t(k)], teacher_plans[i].best().points[size_t(k)]) << i;
      EXPECT_EQ(s.ego_future_valid[size_t(k)], 1);
    }
    // Constant velocity would reach speed * 3 s; the teacher stops behind the lead.
    if (s.ego_future.back().x() < 0.5 * s.speed * 3.0)
      teacher_brakes_where_the_learner_does_not = true;
  }
  EXPECT_TRUE(teacher_brakes_where_the_learner_does_not);
  // Agent futures still come from the rollout: the lead is labelled with a future.
  bool lead = false;
  for (const auto& s : shard.samples)
    for (const auto& g : s.agents) lead |= g.id == "lead" && g.future_valid[0];
  EXPECT_TRUE(lead);
}

// Drives the teacher's plans pushed off the lane for the first 2 s, then the teacher alone.
class PushedOff : public PrivilegedPlanner {
 public:
  PushedOff(double lateral, double heading) : lateral_(lateral), heading_(heading) {}
  std::string name() const override { return "pushed-off"; }

 protected:
  Plan planWithScene(const Observation& obs, const Scene& scene) override {
    const Plan p = idm_.plan(obs, scene);
    return obs.time < 2.0 ? offsetPlan(p, lateral_, heading_) : p;
  }

 private:
  IdmPlanner idm_;
  double lateral_, heading_;
};

TEST(OnPolicy, TheTeacherRecoversFromOffLaneAndOffHeadingStates) {
  const std::string file = testing::TempDir() + "/recovery.yaml";
  std::ofstream(file) << "name: recovery\nmap: " << INVD_SOURCE_DIR
                      << "/maps/arterial.net.xml\nduration: 12\n"
                      << "ego: {route: [eb1, eb2], depart_pos: 20, depart_lane: 1, "
                         "depart_speed: 8}\n";
  const Arterial a(file);
  const LaidOutRoute route = layOutRoute(a.net, a.spec.ego.route.edges, 1);
  for (const double lateral : {2.0, -2.0})
    for (const double heading : {0.35, -0.35}) {
      PushedOff planner(lateral, heading);
      const RunRecord r = runClosedLoop({a.spec, a.net, a.map, 0, LoopConfig{}, false}, planner);
      double worst = 0, worst_heading = 0, end_lateral = 0, end_heading = 0;
      for (const TickRecord& t : r.ticks) {
        const auto pr = project(route.path.points, route.path.s, t.ego_pose.position());
        const double dh =
            wrapAngle(t.ego_pose.yaw - headingAt(route.path.points, route.path.s, pr.s));
        if (t.time <= 3.0) {
          worst = std::max(worst, std::abs(pr.lateral));
          worst_heading = std::max(worst_heading, std::abs(dh));
        }
        if (t.time >= 9.0) {
          end_lateral = std::max(end_lateral, std::abs(pr.lateral));
          end_heading = std::max(end_heading, std::abs(dh));
        }
      }
      SCOPED_TRACE("lateral " + std::to_string(lateral) + ", heading " + std::to_string(heading));
      EXPECT_GT(worst, 1.0) << "pushed off its lane";
      EXPECT_GT(worst_heading, 0.1);
      EXPECT_LT(end_lateral, 0.3) << "back on the route";
      EXPECT_LT(end_heading, 0.05);
      EXPECT_EQ(computeMetrics(r).collisions, 0);
    }
}

}  // namespace
}  // namespace invd
