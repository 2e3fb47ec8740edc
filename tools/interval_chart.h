// PNG charts of `invdrive ablate` and `invdrive compare` (OpenCV): one horizontal line per item
// with its value, an interval whisker and optional dots (e.g. one per training seed).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace invd {

struct ChartItem {
  std::string label;
  double value = 0;          // NaN: drawn as "–"
  double lo = 0, hi = 0;     // the whisker; NaN: none
  std::vector<double> dots;  // drawn as small circles
  bool highlight = false;    // drawn in the accent colour (e.g. the reference row)
};

// One panel: a title, the items top to bottom, an x axis spanning every value, whisker and dot
// (and 0 when `zero_line`), with a vertical line at 0.
cv::Mat intervalPanel(const std::string& title, const std::vector<ChartItem>& items, bool zero_line,
                      int width = 440);

// Panels side by side (heights padded to the tallest), written as PNG. False if not written.
bool writePanels(const std::vector<cv::Mat>& panels, const std::string& png);

}  // namespace invd
