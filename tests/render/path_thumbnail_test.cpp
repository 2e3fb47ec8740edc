// The report's BEV thumbnail: square, the path and its markers where the world puts them.
#include "render/path_thumbnail.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

namespace invd {
namespace {

cv::Vec3b at(const cv::Mat& img, int col, int row) { return img.at<cv::Vec3b>(row, col); }

TEST(PathThumbnail, DrawsRoadPathAndMarkers) {
  DrivableArea area;
  area.lanes.push_back({{-100, -2}, {100, -2}, {100, 2}, {-100, 2}});
  const std::vector<Vec2> path{{0, 0}, {20, 0}, {40, 0}};
  const std::vector<PathMarker> markers{{{40, 0}, "collision"}};
  ThumbnailStyle style;  // 320 px; the span is 40 + 2 * 20 = 80 m: 4 px per m, centre (20, 0)
  const cv::Mat img = drawPathThumbnail(area, {}, path, markers, {}, style);
  ASSERT_EQ(img.rows, 320);
  ASSERT_EQ(img.cols, 320);
  // Road, away from the path: grey; off the road: the background.
  EXPECT_EQ(at(img, 160, 166), cv::Vec3b(88, 88, 88));
  EXPECT_EQ(at(img, 160, 40), cv::Vec3b(38, 38, 38));
  // The start dot is green at world (0, 0) = pixel (80, 160).
  const cv::Vec3b start = at(img, 80, 160);
  EXPECT_GT(start[1], 150);
  EXPECT_LT(start[0], 120);
  // The collision ring (radius 7 px) around world (40, 0) = pixel (240, 160) is red.
  const cv::Vec3b ring = at(img, 240, 160 - 7);
  EXPECT_GT(ring[2], 180);
  EXPECT_LT(ring[0], 100);
}

TEST(PathThumbnail, RouteSetsTheView) {
  // The route reaches 80 m: span 80 + 40 = 120 m, centre (40, 0), 320 / 120 px per m.
  const std::vector<Vec2> path{{0, 0}, {10, 0}};
  const cv::Mat img = drawPathThumbnail({}, {}, path, {}, {{0, 0}, {80, 0}});
  const double k = 320.0 / 120;
  const cv::Vec3b start = at(img, int(std::lround((0 - (-20)) * k)), 160);
  EXPECT_GT(start[1], 150);  // the start dot where the route's view puts it
  const cv::Vec3b route = at(img, int(std::lround((70 - (-20)) * k)), 160);
  EXPECT_GT(route[0], 180);  // the route line (violet), past the path's end
  EXPECT_GT(route[2], 120);
}

TEST(PathThumbnail, EmptyPathAndPngBytes) {
  const cv::Mat img = drawPathThumbnail({}, {}, {}, {});
  EXPECT_EQ(img.rows, 320);
  const std::string png = encodePng(img);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const cv::Mat back = cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_COLOR);
  EXPECT_EQ(back.cols, 320);
}

}  // namespace
}  // namespace invd
