#include "planner/invdriver/train/loss_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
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

// --- the plots ----------------------------------------------------------------------------------

namespace {

// A CSV's header names and, per column after the first, its (first column, value) points of
// finite positive values. False if the file has no header.
bool readCsvColumns(const std::string& path, std::vector<std::string>* names,
                    std::vector<std::vector<std::pair<double, double>>>* cols) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return false;
  const auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream ss(text);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    return cells;
  };
  *names = split(line);
  cols->assign(names->size(), {});
  while (std::getline(in, line)) {
    const auto cells = split(line);
    if (cells.empty()) continue;
    const double x = std::atof(cells[0].c_str());
    for (size_t i = 1; i < cells.size() && i < names->size(); ++i) {
      if (cells[i].empty()) continue;
      const double v = std::atof(cells[i].c_str());
      if (std::isfinite(v) && v > 0) (*cols)[i].emplace_back(x, v);
    }
  }
  return true;
}

// The frame of a plot: axes box, x ticks at fifths of x_max and the x label.
void drawFrame(cv::Mat& img, int left, int right, int top, int bottom, double x_max,
               const std::function<int(double)>& px, const char* title) {
  const int w = img.cols, h = img.rows;
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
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
  cv::putText(img, title, {left, 20}, font, 0.5, {60, 60, 60}, 1, cv::LINE_AA);
}

}  // namespace

ValidationLog::ValidationLog(const std::string& path, int resume_step) : path_(path) {
  if (resume_step <= 0) return;
  std::ifstream in(path_);
  std::string line;
  while (std::getline(in, line))
    if (kept_.empty() ||
        (!line.empty() && std::stol(line.substr(0, line.find(','))) <= resume_step))
      kept_.push_back(line);
}

void ValidationLog::row(int step, const std::map<std::string, double>& metrics) {
  std::string header = "step";
  for (const auto& kv : metrics) header += "," + kv.first;
  std::ofstream out;
  if (!started_) {
    out.open(path_, std::ios::trunc);
    out << header << "\n";
    if (!kept_.empty() && kept_[0] == header)
      for (size_t i = 1; i < kept_.size(); ++i) out << kept_[i] << "\n";
    started_ = true;
  } else {
    out.open(path_, std::ios::app);
  }
  out << step;
  for (const auto& kv : metrics) out << "," << kv.second;
  out << "\n";
}

bool plotValidationCsv(const std::string& csv_path, const std::string& png_path) {
  std::vector<std::string> names;
  std::vector<std::vector<std::pair<double, double>>> cols;
  if (!readCsvColumns(csv_path, &names, &cols)) return false;
  const int w = 960, h = 540, left = 60, right = 170, top = 30, bottom = 50;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double x_max = 1;
  for (const auto& c : cols)
    for (const auto& p : c) x_max = std::max(x_max, p.first);
  const auto px = [&](double x) { return left + int((w - left - right) * x / x_max); };
  const auto py = [&](double y) {
    return top + int((h - top - bottom) * (1 - std::clamp(y, 0.0, 1.0)));
  };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  for (int i = 0; i <= 10; ++i) {
    const int yy = py(i / 10.0);
    cv::line(img, {left, yy}, {w - right, yy},
             i % 5 ? cv::Scalar(235, 235, 235) : cv::Scalar(200, 200, 200));
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.1f", i / 10.0);
    cv::putText(img, buf, {20, yy + 4}, font, 0.4, {60, 60, 60}, 1, cv::LINE_AA);
  }
  drawFrame(img, left, right, top, bottom, x_max, px, "validation (IoU per raster, depth abs-rel)");
  const cv::Scalar palette[] = {{40, 40, 200}, {20, 140, 20}, {200, 120, 0}, {160, 0, 160},
                                {0, 140, 200}, {90, 90, 90},  {0, 200, 200}, {200, 0, 90}};
  int legend_y = top + 10;
  for (size_t i = 1; i < names.size(); ++i) {
    if (cols[i].empty()) continue;
    const cv::Scalar colour = palette[(i - 1) % 8];
    std::vector<cv::Point> poly;
    for (const auto& p : cols[i]) poly.emplace_back(px(p.first), py(p.second));
    cv::polylines(img, poly, false, colour, 2, cv::LINE_AA);
    for (const auto& q : poly) cv::circle(img, q, 3, colour, cv::FILLED, cv::LINE_AA);
    cv::line(img, {w - right + 10, legend_y}, {w - right + 35, legend_y}, colour, 2);
    cv::putText(img, names[i], {w - right + 40, legend_y + 4}, font, 0.45, {40, 40, 40}, 1,
                cv::LINE_AA);
    legend_y += 20;
  }
  return cv::imwrite(png_path, img);
}

bool plotLossCsv(const std::string& csv_path, const std::string& png_path) {
  std::vector<std::string> names;
  std::vector<std::vector<std::pair<double, double>>> cols;
  if (!readCsvColumns(csv_path, &names, &cols)) return false;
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
                                      {"plan_l1", {90, 90, 90}, true, false, nullptr},
                                      {"depth", {0, 160, 160}, true, false, nullptr},
                                      {"bev_raster", {200, 0, 90}, true, false, nullptr}};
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
  drawFrame(img, left, right, top, bottom, x_max, px, "loss (log scale)");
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
