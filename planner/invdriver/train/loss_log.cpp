#include "planner/invdriver/train/loss_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <utility>

namespace invd {

LossLog::LossLog(const std::string& path, const std::vector<std::string>& terms, int resume_step)
    : path_(path), terms_(terms) {
  header_ = "step,epoch,lr,total";
  for (const auto& t : terms_) header_ += "," + t;
  header_ += ",grad_norm,samples_per_s,val_total,val_plan_l1";
  std::vector<std::string> keep;
  if (resume_step > 0) {
    std::ifstream in(path_);
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
      if (first) {
        first = false;
        if (line != header_) break;  // another format: start afresh
        continue;
      }
      if (!line.empty() && std::stol(line.substr(0, line.find(','))) <= resume_step)
        keep.push_back(line);
    }
  }
  out_.open(path_, std::ios::trunc);
  out_ << header_ << "\n";
  for (const auto& l : keep) out_ << l << "\n";
  out_.flush();
}

void LossLog::row(int step, double epoch, double lr, const std::map<std::string, double>& v,
                  double grad_norm, double sps, double val_total, double val_plan) {
  std::ostringstream s;
  s.precision(9);
  s << step << "," << epoch << "," << lr << "," << v.at("total");
  for (const auto& t : terms_) {
    s << ",";
    auto it = v.find(t);
    if (it != v.end()) s << it->second;
  }
  s << "," << grad_norm << "," << sps << ",";
  if (val_total >= 0) s << val_total;
  s << ",";
  if (val_plan >= 0) s << val_plan;
  out_ << s.str() << "\n";
  out_.flush();
}

// --- the loss plot ------------------------------------------------------------------------------

bool plotLossCsv(const std::string& csv_path, const std::string& png_path) {
  std::ifstream in(csv_path);
  std::string line;
  if (!std::getline(in, line)) return false;
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) names.push_back(c);
  }
  std::vector<std::vector<std::pair<double, double>>> cols(names.size());
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (cells.empty()) continue;
    const double x = std::atof(cells[0].c_str());
    for (size_t i = 1; i < cells.size() && i < names.size(); ++i) {
      if (cells[i].empty()) continue;
      const double v = std::atof(cells[i].c_str());
      if (std::isfinite(v) && v > 0) cols[i].emplace_back(x, v);
    }
  }
  struct Series {
    const char* name;
    cv::Scalar colour;  // BGR
    bool smooth, markers;
    const char* label;
  };
  const std::vector<Series> wanted = {{"total", {190, 190, 245}, false, false, "total (raw)"},
                                      {"total", {40, 40, 200}, true, false, nullptr},
                                      {"val_total", {20, 140, 20}, false, true, nullptr},
                                      {"map_pts", {200, 120, 0}, true, false, nullptr},
                                      {"det_box", {160, 0, 160}, true, false, nullptr},
                                      {"motion_reg", {0, 140, 200}, true, false, nullptr},
                                      {"plan_l1", {90, 90, 90}, true, false, nullptr}};
  std::vector<std::pair<const Series*, std::vector<std::pair<double, double>>>> draw;
  double x_max = 1, y_lo = 1e30, y_hi = -1e30;
  for (const auto& s : wanted) {
    const auto it = std::find(names.begin(), names.end(), s.name);
    if (it == names.end()) continue;
    auto pts = cols[size_t(it - names.begin())];
    if (pts.empty()) continue;
    if (s.smooth && pts.size() >= 20) {  // running geometric mean over ~1/50 of the run
      const size_t w = std::max<size_t>(2, pts.size() / 50);
      std::vector<std::pair<double, double>> sm;
      double acc = 0;
      for (size_t i = 0; i < pts.size(); ++i) {
        acc += std::log10(pts[i].second);
        if (i >= w) acc -= std::log10(pts[i - w].second);
        if (i + 1 >= w) sm.emplace_back(pts[i].first, std::pow(10.0, acc / double(w)));
      }
      pts = sm;
    }
    for (const auto& p : pts) {
      x_max = std::max(x_max, p.first);
      y_lo = std::min(y_lo, p.second);
      y_hi = std::max(y_hi, p.second);
    }
    draw.emplace_back(&s, std::move(pts));
  }
  const int w = 960, h = 540, left = 70, right = 150, top = 30, bottom = 50;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  if (draw.empty()) return cv::imwrite(png_path, img);
  double ly0 = std::floor(std::log10(y_lo)), ly1 = std::ceil(std::log10(y_hi));
  if (ly1 <= ly0) ly1 = ly0 + 1;
  auto px = [&](double x) { return left + int((w - left - right) * x / x_max); };
  auto py = [&](double y) {
    return top + int((h - top - bottom) * (ly1 - std::log10(y)) / (ly1 - ly0));
  };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  for (double e = ly0; e <= ly1; e += 1)
    for (double m : {1.0, 2.0, 5.0}) {
      const double y = m * std::pow(10.0, e);
      if (std::log10(y) > ly1 + 1e-9) break;
      const int yy = py(y);
      cv::line(img, {left, yy}, {w - right, yy},
               m == 1 ? cv::Scalar(200, 200, 200) : cv::Scalar(235, 235, 235));
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", y);
      if (m == 1 || ly1 - ly0 <= 2)
        cv::putText(img, buf, {4, yy + 4}, font, 0.4, {60, 60, 60}, 1, cv::LINE_AA);
    }
  for (int i = 0; i <= 5; ++i) {
    const double x = x_max * i / 5;
    const int xx = px(x);
    cv::line(img, {xx, top}, {xx, h - bottom}, {235, 235, 235});
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", x);
    cv::putText(img, buf, {xx - 12, h - bottom + 18}, font, 0.4, {60, 60, 60}, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {w - right, h - bottom}, {120, 120, 120});
  cv::putText(img, "step", {w / 2 - 20, h - 12}, font, 0.5, {60, 60, 60}, 1, cv::LINE_AA);
  cv::putText(img, "loss (log scale)", {left, 20}, font, 0.5, {60, 60, 60}, 1, cv::LINE_AA);
  int legend_y = top + 10;
  for (const auto& [s, pts] : draw) {
    std::vector<cv::Point> poly;
    for (const auto& p : pts) poly.emplace_back(px(p.first), py(p.second));
    cv::polylines(img, poly, false, s->colour, s->markers || !s->smooth ? 1 : 2, cv::LINE_AA);
    if (s->markers)
      for (const auto& q : poly) cv::circle(img, q, 3, s->colour, cv::FILLED, cv::LINE_AA);
    cv::line(img, {w - right + 10, legend_y}, {w - right + 35, legend_y}, s->colour, 2);
    cv::putText(img, s->label ? s->label : s->name, {w - right + 40, legend_y + 4}, font, 0.45,
                {40, 40, 40}, 1, cv::LINE_AA);
    legend_y += 20;
  }
  return cv::imwrite(png_path, img);
}

}  // namespace invd
