#include "planner/invdriver/eval/open_loop_ap.h"

#include <algorithm>
#include <cmath>

namespace invd {
namespace {

// Sorted by descending score (stable), cumulative precision and recall.
void precisionRecall(std::vector<std::pair<double, bool>>& dets, size_t num_gt,
                     std::vector<double>& prec, std::vector<double>& rec) {
  std::stable_sort(dets.begin(), dets.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  double tp = 0, fp = 0;
  for (const auto& d : dets) {
    (d.second ? tp : fp) += 1;
    prec.push_back(tp / (tp + fp));
    rec.push_back(tp / double(num_gt));
  }
}

}  // namespace

double apArea(std::vector<std::pair<double, bool>> dets, size_t num_gt) {
  if (num_gt == 0 || dets.empty()) return 0;
  std::vector<double> prec, rec;
  precisionRecall(dets, num_gt, prec, rec);
  std::vector<double> mrec{0}, mpre{0};
  mrec.insert(mrec.end(), rec.begin(), rec.end());
  mpre.insert(mpre.end(), prec.begin(), prec.end());
  mrec.push_back(1);
  mpre.push_back(0);
  for (size_t i = mpre.size() - 1; i > 0; --i) mpre[i - 1] = std::max(mpre[i - 1], mpre[i]);
  double ap = 0;
  for (size_t i = 0; i + 1 < mrec.size(); ++i)
    if (mrec[i + 1] != mrec[i]) ap += (mrec[i + 1] - mrec[i]) * mpre[i + 1];
  return ap;
}

double apNuScenes(std::vector<std::pair<double, bool>> dets, size_t num_gt) {
  if (num_gt == 0 || dets.empty()) return 0;
  std::vector<double> prec, rec;
  precisionRecall(dets, num_gt, prec, rec);
  const double min_recall = 0.1, min_precision = 0.1;
  // np.interp(linspace(0, 1, 101), rec, prec, right=0)
  std::vector<double> interp;
  for (int i = 0; i <= 100; ++i) {
    const double x = i / 100.0;
    double v;
    if (x > rec.back() + 1e-12) {
      v = 0;
    } else if (x <= rec.front()) {
      v = prec.front();
    } else {
      const size_t j = size_t(std::upper_bound(rec.begin(), rec.end(), x) - rec.begin()) - 1;
      if (j + 1 >= rec.size()) {
        v = prec[j];
      } else {
        const double f = (x - rec[j]) / (rec[j + 1] - rec[j]);
        v = prec[j] + f * (prec[j + 1] - prec[j]);
      }
    }
    interp.push_back(v);
  }
  double acc = 0;
  int k = 0;
  for (size_t i = size_t(std::lround(100 * min_recall)) + 1; i < interp.size(); ++i, ++k)
    acc += std::max(0.0, interp[i] - min_precision);
  return k > 0 ? acc / k / (1 - min_precision) : 0;
}

}  // namespace invd
