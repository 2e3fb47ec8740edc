#include "sim/collision/red_light.h"

#include <gtest/gtest.h>

namespace invd {
namespace {

std::vector<StopLine> line(double s, LightState state) { return {StopLine{s, Vec2(0, 0), state}}; }

TEST(RedLight, CrossedOnlyWhenRed) {
  RedLightMonitor m;
  EXPECT_FALSE(m.update(49.5, 50.5, line(50, LightState::green)));
  EXPECT_FALSE(m.update(49.5, 50.5, line(50, LightState::yellow)));
  EXPECT_FALSE(m.update(48.0, 49.0, line(50, LightState::red)));  // not there yet
  EXPECT_FALSE(m.update(50.0, 51.0, line(50, LightState::red)));  // already over it
  EXPECT_TRUE(m.update(49.0, 50.0, line(50, LightState::red)));   // front reaches the line
  EXPECT_EQ(m.count(), 1);
}

TEST(RedLight, EachLineCountedOnce) {
  RedLightMonitor m;
  std::vector<StopLine> lines = {StopLine{50, Vec2(0, 0), LightState::red},
                                 StopLine{120, Vec2(0, 0), LightState::red}};
  EXPECT_TRUE(m.update(49.8, 50.3, lines));
  EXPECT_FALSE(m.update(49.8, 50.3, lines));  // the same crossing reported again
  EXPECT_FALSE(m.update(50.3, 119.0, lines));
  EXPECT_TRUE(m.update(119.0, 121.0, lines));
  EXPECT_EQ(m.count(), 2);
  m.reset();
  EXPECT_EQ(m.count(), 0);
}

TEST(RedLight, SeveralLinesInOneTick) {
  RedLightMonitor m;
  std::vector<StopLine> lines = {StopLine{10, Vec2(0, 0), LightState::red},
                                 StopLine{11, Vec2(0, 0), LightState::green},
                                 StopLine{12, Vec2(0, 0), LightState::red}};
  EXPECT_TRUE(m.update(9, 13, lines));
  EXPECT_EQ(m.count(), 2);
}

}  // namespace
}  // namespace invd
