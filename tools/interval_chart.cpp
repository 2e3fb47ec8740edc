#include "tools/interval_chart.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace invd {

cv::Mat intervalPanel(const std::string& title, const std::vector<ChartItem>& items, bool zero_line,
                      int width) {
  const int label_w = 170, right = 70, top = 40, row_h = 30, bottom = 40;
  const int h = top + row_h * int(std::max<size_t>(items.size(), 1)) + bottom;
  cv::Mat img(h, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(img, title, {10, 22}, font, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  double lo = zero_line ? 0 : INFINITY, hi = zero_line ? 0 : -INFINITY;
  auto take = [&](double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  };
  for (const auto& it : items) {
    take(it.value), take(it.lo), take(it.hi);
    for (double d : it.dots) take(d);
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  const double pad = 0.05 * (hi - lo);
  lo -= pad, hi += pad;
  const int x0 = label_w, x1 = width - right;
  auto px = [&](double v) { return x0 + int(std::lround((v - lo) / (hi - lo) * (x1 - x0))); };
  const int axis_y = h - bottom + 8;
  cv::line(img, {x0, axis_y}, {x1, axis_y}, {120, 120, 120});
  // Tick labels with as many decimals as their spacing needs, so that neighbours differ.
  const int decimals = std::clamp(int(std::ceil(-std::log10((hi - lo) / 3))) + 1, 0, 6);
  for (int t = 0; t <= 3; ++t) {
    const double v = lo + (hi - lo) * t / 3;
    cv::line(img, {px(v), top - 6}, {px(v), axis_y}, {232, 232, 232});
    cv::putText(img, cv::format("%.*f", decimals, v), {px(v) - 14, axis_y + 18}, font, 0.38,
                {80, 80, 80}, 1, cv::LINE_AA);
  }
  if (zero_line) cv::line(img, {px(0), top - 6}, {px(0), axis_y}, {90, 90, 90}, 1);
  for (size_t i = 0; i < items.size(); ++i) {
    const ChartItem& it = items[i];
    const int y = top + row_h * int(i) + row_h / 2;
    const cv::Scalar colour = it.highlight ? cv::Scalar(30, 120, 230) : cv::Scalar(160, 70, 30);
    std::string label = it.label.size() > 22 ? it.label.substr(0, 21) + "." : it.label;
    cv::putText(img, label, {8, y + 5}, font, 0.42, {30, 30, 30}, 1, cv::LINE_AA);
    if (std::isfinite(it.lo) && std::isfinite(it.hi)) {
      cv::line(img, {px(it.lo), y}, {px(it.hi), y}, colour, 2, cv::LINE_AA);
      cv::line(img, {px(it.lo), y - 5}, {px(it.lo), y + 5}, colour, 2);
      cv::line(img, {px(it.hi), y - 5}, {px(it.hi), y + 5}, colour, 2);
    }
    for (double d : it.dots)
      if (std::isfinite(d)) cv::circle(img, {px(d), y}, 3, {110, 110, 110}, 1, cv::LINE_AA);
    if (std::isfinite(it.value)) {
      cv::circle(img, {px(it.value), y}, 5, colour, cv::FILLED, cv::LINE_AA);
      cv::putText(img, cv::format(zero_line ? "%+.3f" : "%.3f", it.value), {x1 + 6, y + 5}, font,
                  0.4, {30, 30, 30}, 1, cv::LINE_AA);
    } else {
      cv::putText(img, "-", {x1 + 6, y + 5}, font, 0.4, {30, 30, 30});
    }
  }
  return img;
}

bool writePanels(const std::vector<cv::Mat>& panels, const std::string& png) {
  if (panels.empty()) return false;
  int h = 0;
  for (const auto& p : panels) h = std::max(h, p.rows);
  std::vector<cv::Mat> padded;
  for (const auto& p : panels) {
    cv::Mat q;
    cv::copyMakeBorder(p, q, 0, h - p.rows, 0, 0, cv::BORDER_CONSTANT, {255, 255, 255});
    padded.push_back(q);
  }
  cv::Mat all;
  cv::hconcat(padded, all);
  return cv::imwrite(png, all);
}

}  // namespace invd
