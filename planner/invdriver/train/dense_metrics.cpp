#include "planner/invdriver/train/dense_metrics.h"

#include "planner/bev_raster.h"

namespace invd {

std::map<std::string, double> denseCounts(const ModelOutput& out,
                                          const std::vector<SampleTargets>& targets,
                                          const InvDriverConfig& c) {
  torch::NoGradGuard no_grad;
  std::map<std::string, double> n;
  if (out.dense.rasters.defined()) {
    for (size_t i = 0; i < targets.size(); ++i) {
      const SampleTargets& t = targets[i];
      if (!t.bev_rasters.defined()) continue;
      auto pred = out.dense.rasters[int64_t(i)].cpu().sigmoid() >= 0.5;
      auto gt = t.bev_rasters >= 0.5;
      for (int k = 0; k < kBevRasterChannels; ++k) {
        if (!t.bev_known[k].item<bool>()) continue;
        const std::string name = kBevRasterNames[size_t(k)];
        n["inter/" + name] += double(pred[k].logical_and(gt[k]).sum().item<int64_t>());
        n["union/" + name] += double(pred[k].logical_or(gt[k]).sum().item<int64_t>());
      }
    }
  }
  if (out.depth_logits.defined()) {
    std::vector<torch::Tensor> depths;
    for (const auto& t : targets)
      if (t.depth.defined()) depths.push_back(t.depth);
    if (depths.size() == targets.size()) {
      auto gt = torch::stack(depths);  // (B, C, H8, W8)
      auto pred = expectedDepth(out.depth_logits.cpu(), c);
      auto seen = (gt > 0).logical_and(gt < c.depth_max);
      n["depth_abs_rel_sum"] +=
          ((pred - gt).abs() / gt.clamp_min(1e-3)).masked_select(seen).sum().item<double>();
      n["depth_cells"] += double(seen.sum().item<int64_t>());
    }
  }
  return n;
}

void addCounts(const std::map<std::string, double>& batch, std::map<std::string, double>* total) {
  for (const auto& [k, v] : batch) (*total)[k] += v;
}

std::map<std::string, double> denseMetrics(const std::map<std::string, double>& counts) {
  std::map<std::string, double> m;
  for (const char* name : kBevRasterNames) {
    const auto u = counts.find(std::string("union/") + name);
    if (u == counts.end() || u->second <= 0) continue;
    m[std::string("iou_") + name] = counts.at(std::string("inter/") + name) / u->second;
  }
  const auto cells = counts.find("depth_cells");
  if (cells != counts.end() && cells->second > 0)
    m["depth_abs_rel"] = counts.at("depth_abs_rel_sum") / cells->second;
  return m;
}

}  // namespace invd
