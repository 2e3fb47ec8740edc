// Dense BEV targets: a hand-made sample rasterises to known cells, and its centre heatmap and
// boxes decode back to its agents.
#include "planner/bev_raster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace invd {
namespace {

int count(const std::vector<uint8_t>& cells) {
  return std::accumulate(cells.begin(), cells.end(), 0);
}

DatasetSample handMade() {
  DatasetSample s;
  SampleAgent car;
  car.cls = AgentClass::car;
  car.box = {6.0, 0.0, 0.0, 4.5, 1.8};
  car.velocity = {3.0, 0.5};
  SampleAgent walker;
  walker.cls = AgentClass::pedestrian;
  walker.box = {-3.1, 5.0, 0.3, 0.6, 0.6};
  s.agents = {car, walker};
  SampleMapElement divider;
  divider.cls = MapClass::divider;
  divider.points = {{-30.0, 3.3}, {30.0, 3.3}};
  SampleMapElement crossing;
  crossing.cls = MapClass::ped_crossing;
  crossing.closed = true;
  crossing.points = {{10.0, -6.0}, {14.0, -6.0}, {14.0, -2.0}, {10.0, -2.0}};
  s.map = {divider, crossing};
  return s;
}

TEST(BevRaster, AHandMadeSampleRasterisesToKnownCells) {
  const BevGrid g;  // 50 x 25 cells of 1.2 m
  DatasetSample s = handMade();
  const BevRaster r = rasterize(s, g);
  const auto at = [&](int ch, int row, int col) {
    return r.cells[size_t(ch)][size_t(row * 50 + col)];
  };
  // The car covers the centres of columns 28-31 of row 12 (x 4.2 to 7.8 m, y 0).
  EXPECT_EQ(count(r.cells[kVehicle]), 4);
  for (int c = 28; c <= 31; ++c) EXPECT_EQ(at(kVehicle, 12, c), 1) << c;
  // The pedestrian: its own cell only (column 22, row 16); the car is not a pedestrian.
  EXPECT_EQ(count(r.cells[kPedestrian]), 1);
  EXPECT_EQ(at(kPedestrian, 16, 22), 1);
  // The divider runs along row 15 (y 3.3 m) from edge to edge.
  EXPECT_EQ(count(r.cells[kDivider]), 50);
  for (int c = 0; c < 50; ++c) EXPECT_EQ(at(kDivider, 15, c), 1);
  EXPECT_EQ(count(r.cells[kBoundary]), 0);
  // The crossing's 4 m square, outline and inside: columns 33-36 (x 10-14 m) and
  // rows 7-10 (y -6 to -2 m).
  for (int row = 0; row < 25; ++row)
    for (int c = 0; c < 50; ++c) {
      const bool in_square = c >= 33 && c <= 36 && row >= 7 && row <= 10;
      EXPECT_EQ(at(kCrossing, row, c), in_square ? 1 : 0) << row << ", " << c;
    }
  // No mask: the drivable area is unknown.
  EXPECT_FALSE(r.known[kDrivable]);
  EXPECT_TRUE(r.known[kVehicle]);
  // Peaks, heatmap and boxes at the agents' centre cells.
  EXPECT_EQ(count(r.peaks), 2);
  const size_t car = 12 * 50 + 30;
  EXPECT_EQ(r.peaks[car], 1);
  EXPECT_FLOAT_EQ(r.heatmap[car], 1.f);
  EXPECT_GT(r.heatmap[car + 1], 0.1f);
  EXPECT_LT(r.heatmap[car + 1], 1.f);
  EXPECT_EQ(r.heatmap[0], 0.f);
  EXPECT_NEAR(r.boxes[car * kBevBoxCode + 0], (6.0 - 6.6) / 1.2, 1e-5);
  EXPECT_NEAR(r.boxes[car * kBevBoxCode + 2], std::log(4.5), 1e-5);
  EXPECT_NEAR(r.boxes[car * kBevBoxCode + 5], 1.0, 1e-6);
  EXPECT_NEAR(r.boxes[car * kBevBoxCode + 6], 3.0, 1e-6);
}

TEST(BevRaster, TheDrivableMaskIsTheMajorityOfItsCellsInEachGridCell) {
  DatasetSample s = handMade();
  s.drivable.assign((kDrivableW * kDrivableH + 7) / 8, 0);
  for (int row = 0; row < kDrivableH / 2; ++row)  // y < 0 is drivable
    for (int col = 0; col < kDrivableW; ++col) {
      const size_t i = size_t(row * kDrivableW + col);
      s.drivable[i / 8] = uint8_t(s.drivable[i / 8] | (1u << (i % 8)));
    }
  const BevRaster r = rasterize(s, BevGrid{});
  EXPECT_TRUE(r.known[kDrivable]);
  for (int row = 0; row < 25; ++row) {
    if (row == 12) continue;  // straddles y = 0: half of it
    for (int c = 0; c < 50; ++c)
      EXPECT_EQ(r.cells[kDrivable][size_t(row * 50 + c)], row < 12 ? 1 : 0) << row << ", " << c;
  }
}

TEST(BevRaster, ItsCentreHeatmapAndBoxesDecodeBackToTheAgents) {
  DatasetSample s = handMade();
  SampleAgent truck;  // two cells from the car's: a second peak, not suppressed by the car's
  truck.cls = AgentClass::truck;
  truck.box = {8.7, -2.3, 0.4, 7.0, 2.5};
  s.agents.push_back(truck);
  const BevRaster r = rasterize(s, BevGrid{});
  const std::vector<BevCentre> found = decodeCentres(r.heatmap, r.boxes, r.grid, 0.5);
  ASSERT_EQ(found.size(), 3u);
  for (const SampleAgent& a : s.agents) {
    const BevCentre* match = nullptr;
    for (const BevCentre& f : found)
      if ((f.box.centre() - a.box.centre()).norm() < 1e-4) match = &f;
    ASSERT_NE(match, nullptr) << a.box.x << ", " << a.box.y;
    EXPECT_FLOAT_EQ(float(match->score), 1.f);
    EXPECT_NEAR(match->box.length, a.box.length, 1e-4);
    EXPECT_NEAR(match->box.width, a.box.width, 1e-4);
    EXPECT_NEAR(match->box.yaw, a.box.yaw, 1e-5);
    EXPECT_NEAR((match->velocity - a.velocity).norm(), 0, 1e-5);
  }
  // A lower threshold admits the Gaussians' shoulders only where they are a local maximum:
  // none here; a cap keeps the best.
  EXPECT_EQ(decodeCentres(r.heatmap, r.boxes, r.grid, 0.01).size(), 3u);
  EXPECT_EQ(decodeCentres(r.heatmap, r.boxes, r.grid, 0.5, 2).size(), 2u);
  // A plateau of equal values is one agent, not nine.
  std::vector<float> flat(r.heatmap.size(), 0.f);
  for (int row = 3; row <= 5; ++row)
    for (int col = 3; col <= 5; ++col) flat[size_t(row * 50 + col)] = 0.7f;
  EXPECT_EQ(decodeCentres(flat, r.boxes, r.grid, 0.5).size(), 1u);
}

}  // namespace
}  // namespace invd
