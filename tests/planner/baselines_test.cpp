#include "planner/baselines.h"

#include <gtest/gtest.h>

#include "sim/world/frames.h"
#include "sim/world/polyline.h"

namespace invd {
namespace {

// A straight 200 m route along +x with the ego's rear axle at x = 0.
struct StraightRoad {
  RoutePath path;
  Scene scene;
  StraightRoad(double speed) {
    for (int i = 0; i <= 100; ++i) path.points.emplace_back(2.0 * i, 0.0);
    path.s = arcLengths(path.points);
    path.speed_limit.assign(path.points.size(), 13.9);
    path.turn_sign.assign(path.points.size(), 0.0);
    scene.route = &path;
    scene.ego.speed = speed;
    scene.ego_box = egoBox(scene.ego.pose, scene.ego_geometry);
  }
  Observation obs() const {
    Observation o;
    o.speed = scene.ego.speed;
    return o;
  }
};

TEST(Idm, AcceleratesOnAnEmptyRoadUpToTheLimit) {
  StraightRoad r(5.0);
  IdmPlanner idm;
  const Plan p = idm.plan(r.obs(), r.scene);
  ASSERT_EQ(p.best().points.size(), 6u);
  EXPECT_GT(p.best().points.back().x(), 5.0 * 3.0);  // faster than constant speed
  EXPECT_LT(p.best().points.back().x(), 13.9 * 3.0);
  for (const auto& q : p.best().points) EXPECT_NEAR(q.y(), 0, 1e-9);
}

TEST(Idm, StopsBeforeARedLight) {
  StraightRoad r(10.0);
  StopLine red;
  red.s = 30;
  red.state = LightState::red;
  r.scene.stop_lines.push_back(red);
  IdmPlanner idm;
  const Plan p = idm.plan(r.obs(), r.scene);
  const double front_end = p.best().points.back().x() + r.scene.ego_geometry.frontOffset();
  EXPECT_LT(front_end, 30.0);
  // Green: drives through.
  r.scene.stop_lines[0].state = LightState::green;
  const Plan g = idm.plan(r.obs(), r.scene);
  EXPECT_GT(g.best().points.back().x() + r.scene.ego_geometry.frontOffset(), 30.0);
}

TEST(Idm, KeepsBehindAStoppedCarAndAPedestrianOnThePath) {
  for (AgentClass cls : {AgentClass::car, AgentClass::pedestrian}) {
    StraightRoad r(10.0);
    Agent a;
    a.id = "x";
    a.cls = cls;
    a.box = {25.0, 0.3, 0.0, cls == AgentClass::car ? 4.5 : 0.5,
             cls == AgentClass::car ? 1.8 : 0.6};
    r.scene.agents.push_back(a);
    IdmPlanner idm;
    const Plan p = idm.plan(r.obs(), r.scene);
    EXPECT_LT(p.best().points.back().x() + r.scene.ego_geometry.frontOffset(),
              25.0 - 0.5 * a.box.length)
        << toString(cls);
  }
}

TEST(Idm, IgnoresTrafficInTheNextLane) {
  StraightRoad r(10.0);
  Agent a;
  a.id = "x";
  a.box = {20.0, 3.5, 0.0, 4.5, 1.8};
  r.scene.agents.push_back(a);
  IdmPlanner idm;
  EXPECT_GT(idm.plan(r.obs(), r.scene).best().points.back().x(), 30.0);
}

TEST(ConstantVelocity, DrivesStraightAtTheCurrentSpeed) {
  ConstantVelocityPlanner cv;
  Observation o;
  o.speed = 4;
  const Plan p = cv.plan(o);
  ASSERT_EQ(p.best().points.size(), 6u);
  EXPECT_NEAR(p.best().points[5].x(), 12.0, 1e-12);
  EXPECT_NEAR(p.best().points[5].y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace invd
