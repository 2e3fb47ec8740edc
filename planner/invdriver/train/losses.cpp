#include "planner/invdriver/train/losses.h"

#include <algorithm>
#include <stdexcept>

#include "planner/invdriver/model/layers.h"
#include "planner/invdriver/train/hungarian.h"
#include "sim/world/types.h"

namespace invd {
namespace {

// mmdet's FocalLossCost: (M, C) logits, (n) labels -> (M, n).
torch::Tensor focalCost(const torch::Tensor& logits, const torch::Tensor& labels, double alpha,
                        double gamma) {
  const double eps = 1e-12;
  auto p = torch::sigmoid(logits);
  auto neg = -(1 - p + eps).log() * (1 - alpha) * p.pow(gamma);
  auto pos = -(p + eps).log() * alpha * (1 - p).pow(gamma);
  return (pos - neg).index_select(1, labels);
}

struct Match {
  torch::Tensor pred, gt;  // (k) int64 each
};

Match hungarian(const torch::Tensor& cost) {
  auto c = cost.detach().to(torch::kCPU, torch::kDouble).contiguous();
  const int rows = int(c.size(0)), cols = int(c.size(1));
  std::vector<double> v(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
  const auto a = solveAssignment(v, rows, cols);
  std::vector<int64_t> pi, gi;
  for (int i = 0; i < rows; ++i)
    if (a[size_t(i)] >= 0) {
      pi.push_back(i);
      gi.push_back(a[size_t(i)]);
    }
  auto opts = torch::TensorOptions().dtype(torch::kLong).device(cost.device());
  return {torch::tensor(pi, opts), torch::tensor(gi, opts)};
}

torch::Tensor scalar0(const torch::Tensor& like) { return torch::zeros({}, like.options()); }

}  // namespace

torch::Tensor sigmoidFocalLoss(const torch::Tensor& logits, const torch::Tensor& targets,
                               double alpha, double gamma) {
  if (logits.numel() == 0) return scalar0(logits);
  auto p = torch::sigmoid(logits);
  auto pt = (1 - p) * targets + p * (1 - targets);
  auto w = (alpha * targets + (1 - alpha) * (1 - targets)) * pt.pow(gamma);
  auto bce = torch::binary_cross_entropy_with_logits(logits, targets, {}, {}, at::Reduction::None);
  return (bce * w).sum();
}

torch::Tensor equivalentOrderings(const torch::Tensor& points, const torch::Tensor& closed) {
  const int64_t n = points.size(0), p = points.size(1);
  std::vector<int64_t> line, poly;
  for (int64_t s = 0; s < 2 * p; ++s)
    for (int64_t j = 0; j < p; ++j) {
      line.push_back(s % 2 == 0 ? j : p - 1 - j);
      poly.push_back(s < p ? (j + s) % p : (((s - p) - j) % p + p) % p);
    }
  auto opts = torch::TensorOptions().dtype(torch::kLong).device(points.device());
  auto l = points.index_select(1, torch::tensor(line, opts)).view({n, 2 * p, p, 2});
  auto g = points.index_select(1, torch::tensor(poly, opts)).view({n, 2 * p, p, 2});
  return torch::where(closed.to(torch::kBool).view({n, 1, 1, 1}), g, l);
}

torch::Tensor encodeBoxes(const torch::Tensor& boxes, const torch::Tensor& velocity) {
  auto yaw = boxes.select(1, 4);
  return torch::stack(
      {boxes.select(1, 0), boxes.select(1, 1), boxes.select(1, 2).clamp_min(0.1).log(),
       boxes.select(1, 3).clamp_min(0.1).log(), yaw.sin(), yaw.cos(), velocity.select(1, 0),
       velocity.select(1, 1)},
      1);
}

LossTerms mapLosses(const torch::Tensor& points01, const torch::Tensor& logits,
                    const std::vector<SampleTargets>& targets, const InvDriverConfig& c) {
  const LossConfig& l = c.loss;
  const BevRange range = BevRange::of(c);
  const int64_t b = points01.size(0), m = points01.size(1), p = points01.size(2);
  TORCH_CHECK(int64_t(targets.size()) == b, "mapLosses: ", targets.size(), " targets for batch ",
              b);
  auto cls_targets = torch::zeros_like(logits);
  auto l1 = scalar0(points01), dir = scalar0(points01);
  int64_t npos = 0;
  for (int64_t i = 0; i < b; ++i) {
    const SampleTargets& t = targets[size_t(i)];
    const int64_t n = t.map_labels.defined() ? t.map_labels.numel() : 0;
    if (n == 0) continue;
    TORCH_CHECK(t.map_points.size(1) == p, "mapLosses: targets have ", t.map_points.size(1),
                " points per element, the model ", p);
    auto labels = t.map_labels.to(torch::kLong);
    auto orders =
        equivalentOrderings(range.normalize(t.map_points.to(points01.options())), t.map_closed);
    const int64_t s = orders.size(1);
    auto pred = points01[i];
    Match match;
    torch::Tensor shift;
    {
      torch::NoGradGuard no_grad;
      auto dist =
          torch::cdist(pred.reshape({m, p * 2}), orders.reshape({n * s, p * 2}), 1).view({m, n, s});
      auto [min_l1, best] = dist.min(2);
      match =
          hungarian(l.match_map_cls * focalCost(logits[i], labels, l.focal_alpha, l.focal_gamma) +
                    l.match_map_pts * min_l1);
      shift = best.index({match.pred, match.gt});
    }
    const int64_t k = match.pred.numel();
    cls_targets[i].index_put_({match.pred, labels.index_select(0, match.gt)},
                              torch::ones({k}, logits.options()));
    auto tgt = orders.index({match.gt, shift});  // (k, P, 2)
    auto mp = pred.index_select(0, match.pred);
    l1 = l1 + (mp - tgt).abs().sum();
    // Direction of consecutive edges, in metres.
    auto pm = range.denormalize(mp), tm = range.denormalize(tgt);
    auto pe = pm.narrow(1, 1, p - 1) - pm.narrow(1, 0, p - 1);
    auto te = tm.narrow(1, 1, p - 1) - tm.narrow(1, 0, p - 1);
    auto valid = (te.norm(2, -1) > 1e-6).to(pe.scalar_type());
    auto cos = torch::cosine_similarity(pe, te, -1, 1e-8);
    dir = dir + ((1 - cos) * valid).sum();
    npos += k;
  }
  const double norm = double(std::max<int64_t>(npos, 1));
  LossTerms out;
  out["map_cls"] =
      l.map_cls * sigmoidFocalLoss(logits, cls_targets, l.focal_alpha, l.focal_gamma) / norm;
  out["map_pts"] = l.map_pts * l1 / norm;
  out["map_dir"] = l.map_dir * dir / norm;
  return out;
}

// Best of N_I modes (lowest ADE over the valid steps) of predictions pred_idx against the
// futures of targets gt_idx of one sample: L1 into reg, mode focal loss into mcls, count into nmot.
void addMotionLoss(const torch::Tensor& motion, const torch::Tensor& motion_logits,
                   const SampleTargets& t, const torch::Tensor& pred_idx_all,
                   const torch::Tensor& gt_idx, const LossConfig& l, torch::Tensor& reg,
                   torch::Tensor& mcls, int64_t& nmot) {
  if (!t.agent_future.defined() || gt_idx.numel() == 0) return;
  const int64_t modes = motion.size(1), steps = motion.size(2);
  TORCH_CHECK(t.agent_future.size(1) == steps, "agentLosses: targets have ", t.agent_future.size(1),
              " future steps, the model ", steps);
  auto fut = t.agent_future.to(motion.options()).index_select(0, gt_idx);          // (k, T, 2)
  auto valid = t.agent_future_valid.to(motion.options()).index_select(0, gt_idx);  // (k, T)
  auto has = valid.sum(1) > 0;
  if (!has.any().item<bool>()) return;
  auto sel = has.nonzero().squeeze(1);
  fut = fut.index_select(0, sel);
  valid = valid.index_select(0, sel);
  auto pred_idx = pred_idx_all.index_select(0, sel);
  auto pm = motion.index_select(0, pred_idx);  // (k', N_I, T, 2)
  torch::Tensor best;
  {
    torch::NoGradGuard no_grad;
    auto err = (pm - fut.unsqueeze(1)).norm(2, -1) * valid.unsqueeze(1);  // (k', N_I, T)
    best = (err.sum(-1) / valid.sum(-1, true).clamp_min(1)).argmin(1);
  }
  const int64_t kk = sel.numel();
  auto bt = pm.gather(1, best.view({kk, 1, 1, 1}).expand({kk, 1, steps, 2})).squeeze(1);
  reg = reg + ((bt - fut).abs() * valid.unsqueeze(-1)).sum();
  auto onehot = torch::one_hot(best, modes).to(motion.scalar_type());
  mcls = mcls + sigmoidFocalLoss(motion_logits.index_select(0, pred_idx), onehot, l.focal_alpha,
                                 l.focal_gamma);
  nmot += kk;
}

LossTerms agentLosses(const torch::Tensor& logits, const torch::Tensor& boxes,
                      const torch::Tensor& motion, const torch::Tensor& motion_logits,
                      const std::vector<SampleTargets>& targets, const InvDriverConfig& c) {
  const LossConfig& l = c.loss;
  const int64_t b = logits.size(0);
  TORCH_CHECK(int64_t(targets.size()) == b, "agentLosses: ", targets.size(), " targets for batch ",
              b);
  auto code_w = torch::ones({kBoxCode}, boxes.options());
  code_w.narrow(0, 6, 2).fill_(l.velocity_code_weight);
  auto cls_targets = torch::zeros_like(logits);
  auto box = scalar0(boxes), reg = scalar0(boxes), mcls = scalar0(boxes);
  int64_t npos = 0, nmot = 0;
  for (int64_t i = 0; i < b; ++i) {
    const SampleTargets& t = targets[size_t(i)];
    const int64_t n = t.agent_labels.defined() ? t.agent_labels.numel() : 0;
    if (n == 0) continue;
    auto labels = t.agent_labels.to(torch::kLong);
    auto gt = encodeBoxes(t.agent_boxes.to(boxes.options()), t.agent_velocity.to(boxes.options()));
    Match match;
    {
      torch::NoGradGuard no_grad;
      auto box_cost = torch::cdist(boxes[i].narrow(1, 0, 6), gt.narrow(1, 0, 6), 1);
      match =
          hungarian(l.match_det_cls * focalCost(logits[i], labels, l.focal_alpha, l.focal_gamma) +
                    l.match_det_box * box_cost);
    }
    const int64_t k = match.pred.numel();
    cls_targets[i].index_put_({match.pred, labels.index_select(0, match.gt)},
                              torch::ones({k}, logits.options()));
    box =
        box + ((boxes[i].index_select(0, match.pred) - gt.index_select(0, match.gt)).abs() * code_w)
                  .sum();
    npos += k;

    addMotionLoss(motion[i], motion_logits[i], t, match.pred, match.gt, l, reg, mcls, nmot);
  }
  const double np = double(std::max<int64_t>(npos, 1)), nm = double(std::max<int64_t>(nmot, 1));
  LossTerms out;
  out["det_cls"] =
      l.det_cls * sigmoidFocalLoss(logits, cls_targets, l.focal_alpha, l.focal_gamma) / np;
  out["det_box"] = l.det_box * box / np;
  out["motion_reg"] = l.motion_reg * reg / nm;
  out["motion_cls"] = l.motion_cls * mcls / nm;
  return out;
}

namespace {

constexpr double kRearAxleToCentre = EgoGeometry{}.rear_axle_to_centre;

// What the planning constraints read: agent positions per future step (B, A, T, 2) with their
// validity (B, A) or (B, A, T), their length, width and yaw (B, A, 3), and map elements
// (B, V, P, 2) with per-class validity (B, V).
struct ConstraintInputs {
  torch::Tensor agents, agent_valid, map, boundary_valid, divider_valid, agent_shapes;
};

ConstraintInputs predictedConstraints(const ModelOutput& out, const InvDriverConfig& c,
                                      int64_t steps) {
  const LossConfig& l = c.loss;
  const int64_t b = out.plan.size(0), a = out.motion.size(1);
  ConstraintInputs in;
  auto agent_score = std::get<0>(torch::sigmoid(out.agent_logits.detach()).max(-1));
  in.agent_valid = agent_score >= l.score_threshold;
  auto best = out.motion_logits.detach().argmax(-1);  // (B, A)
  auto traj = out.motion.detach()
                  .gather(2, best.view({b, a, 1, 1, 1}).expand({b, a, 1, out.motion.size(3), 2}))
                  .squeeze(2)
                  .narrow(2, 0, steps);
  in.agents = out.agent_boxes.detach().narrow(2, 0, 2).unsqueeze(2) + traj;
  const auto box = out.agent_boxes.detach();  // box code: x, y, log l, log w, sin, cos, ...
  in.agent_shapes = torch::stack({box.select(-1, 2).exp(), box.select(-1, 3).exp(),
                                  torch::atan2(box.select(-1, 4), box.select(-1, 5))},
                                 -1);
  const BevRange range = BevRange::of(c);
  auto map_score = torch::sigmoid(out.map_logits.detach());
  in.map = range.denormalize(out.map_points.detach());
  in.boundary_valid = map_score.select(-1, 2) >= l.score_threshold;
  in.divider_valid = map_score.select(-1, 0) >= l.score_threshold;
  return in;
}

// The samples' own agents (centre + future offsets, valid where the future is) and map, padded
// to the largest sample.
ConstraintInputs groundTruthConstraints(const std::vector<SampleTargets>& targets, int64_t steps,
                                        const torch::TensorOptions& opts) {
  const int64_t b = int64_t(targets.size());
  int64_t na = 0, nm = 0, p = 2;
  for (const auto& t : targets) {
    na = std::max(na, t.agent_boxes.size(0));
    nm = std::max(nm, t.map_points.size(0));
    if (t.map_points.size(0) > 0) p = t.map_points.size(1);
  }
  const auto flags = torch::TensorOptions().dtype(torch::kBool);
  ConstraintInputs in{torch::zeros({b, na, steps, 2}, opts),
                      torch::zeros({b, na, steps}, flags),
                      torch::full({b, nm, p, 2}, kFarAway, opts),
                      torch::zeros({b, nm}, flags),
                      torch::zeros({b, nm}, flags),
                      torch::zeros({b, na, 3}, opts)};
  for (int64_t i = 0; i < b; ++i) {
    const SampleTargets& t = targets[size_t(i)];
    if (const int64_t k = t.agent_boxes.size(0); k > 0) {
      const int64_t n = std::min<int64_t>(steps, t.agent_future.size(1));
      auto centre = t.agent_boxes.narrow(1, 0, 2).to(opts).unsqueeze(1);  // (k, 1, 2)
      in.agents[i].narrow(0, 0, k).narrow(1, 0, n).copy_(centre +
                                                         t.agent_future.to(opts).narrow(1, 0, n));
      in.agent_valid[i].narrow(0, 0, k).narrow(1, 0, n).copy_(
          t.agent_future_valid.to(torch::kBool).narrow(1, 0, n));
      in.agent_shapes[i].narrow(0, 0, k).copy_(t.agent_boxes.narrow(1, 2, 3).to(opts));
    }
    if (const int64_t k = t.map_points.size(0); k > 0) {
      in.map[i].narrow(0, 0, k).copy_(t.map_points.to(opts));
      auto labels = t.map_labels.to(torch::kLong);
      in.boundary_valid[i].narrow(0, 0, k).copy_(labels == int64_t(MapClass::boundary));
      in.divider_valid[i].narrow(0, 0, k).copy_(labels == int64_t(MapClass::divider));
    }
  }
  return in;
}

}  // namespace

LossTerms groundTruthMotionLosses(const torch::Tensor& motion, const torch::Tensor& motion_logits,
                                  const std::vector<SampleTargets>& targets,
                                  const InvDriverConfig& c) {
  TORCH_CHECK(int64_t(targets.size()) == motion.size(0),
              "groundTruthMotionLosses: ", targets.size(), " targets for batch ", motion.size(0));
  auto reg = scalar0(motion), mcls = scalar0(motion);
  int64_t nmot = 0;
  for (size_t i = 0; i < targets.size(); ++i) {
    const SampleTargets& t = targets[i];
    const int64_t n = t.agent_labels.defined() ? t.agent_labels.numel() : 0;
    const auto idx = torch::arange(std::min<int64_t>(n, motion.size(1)), torch::kLong);
    addMotionLoss(motion[int64_t(i)], motion_logits[int64_t(i)], t, idx, idx, c.loss, reg, mcls,
                  nmot);
  }
  const double nm = double(std::max<int64_t>(nmot, 1));
  return {{"motion_reg", c.loss.motion_reg * reg / nm},
          {"motion_cls", c.loss.motion_cls * mcls / nm}};
}

LossTerms bevLosses(const BevHeadsOutput& dense, const std::vector<SampleTargets>& targets) {
  std::vector<torch::Tensor> rasters, known, heat, boxes, peaks;
  for (const auto& t : targets) {
    TORCH_CHECK(t.bev_rasters.defined(), "bevLosses: a sample without BEV targets");
    rasters.push_back(t.bev_rasters);
    known.push_back(t.bev_known);
    heat.push_back(t.bev_heatmap);
    boxes.push_back(t.bev_boxes);
    peaks.push_back(t.bev_peaks);
  }
  const auto opts = dense.rasters.options();
  auto r = torch::stack(rasters).to(opts);                            // (B, K, H, W)
  auto k = torch::stack(known).to(opts).view({-1, r.size(1), 1, 1});  // (B, K, 1, 1)
  // Balanced: each channel's positives weigh its negatives per positive in the batch.
  auto pos = (r * k).sum({0, 2, 3}), all = k.sum({0, 2, 3}) * double(r.size(2) * r.size(3));
  auto pos_weight = ((all - pos) / pos.clamp_min(1)).clamp(1, 20).view({1, -1, 1, 1}).detach();
  auto bce = torch::binary_cross_entropy_with_logits(dense.rasters, r, {}, pos_weight,
                                                     at::Reduction::None);
  auto raster = (bce * k).sum() / (k.sum() * double(r.size(2) * r.size(3))).clamp_min(1);
  // CenterNet: -(1-p)^2 log p at the peaks, -(1-y)^4 p^2 log(1-p) elsewhere, over the peaks.
  auto y = torch::stack(heat).to(opts);
  auto is_peak = torch::stack(peaks).to(dense.heatmap.device()).unsqueeze(1);  // (B, 1, H, W)
  auto logp = torch::nn::functional::logsigmoid(dense.heatmap);
  auto log1mp = torch::nn::functional::logsigmoid(-dense.heatmap);
  auto p = torch::sigmoid(dense.heatmap);
  auto peak_term = (1 - p).pow(2) * logp;
  auto other_term = (1 - y).pow(4) * p.pow(2) * log1mp;
  const auto npos = is_peak.sum().to(opts.dtype()).clamp_min(1);
  auto centre = -torch::where(is_peak, peak_term, other_term).sum() / npos;
  auto b = torch::stack(boxes).to(opts);
  auto box = ((dense.boxes - b).abs() * is_peak).sum() / (npos * double(b.size(1)));
  return {{"bev_raster", raster}, {"bev_centre", centre}, {"bev_box", box}};
}

torch::Tensor depthLoss(const ModelOutput& out, const std::vector<SampleTargets>& targets,
                        const InvDriverConfig& c) {
  std::vector<torch::Tensor> depths;
  for (const auto& t : targets) {
    TORCH_CHECK(t.depth.defined(), "depthLoss: a sample without depth targets");
    depths.push_back(t.depth);
  }
  const auto& logits = out.depth_logits;                                // (B, C, D, H8, W8)
  auto target = depthBin(torch::stack(depths).to(logits.device()), c);  // (B, C, H8, W8)
  TORCH_CHECK(target.sizes() == torch::IntArrayRef({logits.size(0), logits.size(1), logits.size(3),
                                                    logits.size(4)}),
              "depthLoss: depth targets ", target.sizes(), " for logits ", logits.sizes());
  return torch::nn::functional::cross_entropy(logits.flatten(0, 1), target.flatten(0, 1));
}

LossTerms trunkLosses(const ModelOutput& out, const std::vector<SampleTargets>& targets,
                      const InvDriverConfig& c) {
  const LossConfig& l = c.loss;
  LossTerms terms;
  if (l.depth > 0 && out.depth_logits.defined())
    terms["depth"] = l.depth * depthLoss(out, targets, c);
  if (out.dense.rasters.defined() && (l.bev_raster > 0 || l.bev_centre > 0 || l.bev_box > 0)) {
    const LossTerms d = bevLosses(out.dense, targets);
    if (l.bev_raster > 0) terms["bev_raster"] = l.bev_raster * d.at("bev_raster");
    if (l.bev_centre > 0) terms["bev_centre"] = l.bev_centre * d.at("bev_centre");
    if (l.bev_box > 0) terms["bev_box"] = l.bev_box * d.at("bev_box");
  }
  TORCH_CHECK(!c.trunk_only || !terms.empty(),
              "trunk_only: no trunk loss is on (loss.depth, loss.bev_raster, ...)");
  torch::Tensor total;
  for (const auto& kv : terms) total = total.defined() ? total + kv.second : kv.second;
  if (total.defined()) terms["total"] = total;
  return terms;
}

LossTerms computeLosses(const ModelOutput& out, const std::vector<SampleTargets>& targets,
                        const InvDriverConfig& c, bool plan_losses) {
  const LossConfig& l = c.loss;
  const bool on_gt = groundTruthPerception(c);
  if (c.trunk_only) return trunkLosses(out, targets, c);
  LossTerms terms = on_gt ? groundTruthMotionLosses(out.motion, out.motion_logits, targets, c)
                          : mapLosses(out.map_points, out.map_logits, targets, c);
  if (!on_gt)
    for (auto& kv :
         agentLosses(out.agent_logits, out.agent_boxes, out.motion, out.motion_logits, targets, c))
      terms[kv.first] = kv.second;
  if (l.aux_layers && !on_gt) {
    // Deep supervision of the earlier decoder layers (each matched on its own).
    const auto& mp = out.map.layer_points;
    for (size_t i = 0; i + 1 < mp.size(); ++i) {
      auto t = mapLosses(mp[i], out.map.layer_logits[i], targets, c);
      auto sum = t["map_cls"] + t["map_pts"] + t["map_dir"];
      terms["aux_map"] = terms.count("aux_map") ? terms["aux_map"] + sum : sum;
    }
    const auto& ab = out.agents.layer_boxes;
    for (size_t i = 0; i + 1 < ab.size(); ++i) {
      auto t =
          agentLosses(out.agents.layer_logits[i], ab[i], out.motion, out.motion_logits, targets, c);
      auto sum = t["det_cls"] + t["det_box"];
      terms["aux_det"] = terms.count("aux_det") ? terms["aux_det"] + sum : sum;
    }
  }

  for (auto& kv : trunkLosses(out, targets, c))
    if (kv.first != "total") terms[kv.first] = kv.second;

  // Planning: the plan's mode (planMode of the command) against the ego future.
  const int64_t b = out.plan.size(0), kp = out.plan.size(2);
  std::vector<int64_t> cmds;
  std::vector<torch::Tensor> fut, fut_valid;
  for (const auto& t : targets) {
    cmds.push_back(planMode(c, t.command));
    fut.push_back(t.ego_future.to(out.plan.options()));
    fut_valid.push_back(t.ego_future_valid.to(out.plan.options()));
  }
  auto cmd =
      torch::tensor(cmds, torch::TensorOptions().dtype(torch::kLong).device(out.plan.device()));
  auto ego = out.plan.gather(1, cmd.view({b, 1, 1, 1}).expand({b, 1, kp, 2})).squeeze(1);
  auto gt = torch::stack(fut), valid = torch::stack(fut_valid);
  terms["plan_l1"] =
      l.plan_l1 * ((ego - gt).abs() * valid.unsqueeze(-1)).sum() / (2 * valid.sum()).clamp_min(1);
  if (plan_losses) {
    // Constraints move the ego plan only (agents and map are detached or ground truth).
    const int64_t steps = std::min<int64_t>(out.motion.size(3), kp);
    auto ego_s = ego.narrow(1, 0, steps);
    const ConstraintInputs in = l.constraint_targets == "gt"
                                    ? groundTruthConstraints(targets, steps, out.plan.options())
                                    : predictedConstraints(out, c, steps);
    // The collision box sits at the ego's centre, ahead of the rear axle along the plan.
    auto heading = ego_s - stepStarts(ego_s).detach();
    auto unit = heading.detach() / heading.detach().norm(2, -1, true).clamp_min(1e-3);
    auto still = heading.detach().norm(2, -1, true) < 1e-3;
    unit = torch::where(still, torch::tensor({1.0, 0.0}, unit.options()).expand_as(unit), unit);
    auto centre = ego_s + kRearAxleToCentre * unit;
    terms["plan_collision"] =
        l.plan_collision * planCollisionCost(centre, in.agents, in.agent_valid, l).mean();
    if (l.plan_clearance > 0)
      terms["plan_clearance"] =
          l.plan_clearance *
          planClearanceCost(centre, unit, in.agents, in.agent_shapes, in.agent_valid, l).mean();
    terms["plan_boundary"] =
        l.plan_boundary * planBoundaryCost(ego, in.map, in.boundary_valid, l).mean();
    terms["plan_direction"] =
        l.plan_direction * planDirectionCost(ego, in.map, in.divider_valid, l).mean();
  }
  auto total = scalar0(out.plan);
  for (const auto& kv : terms) total = total + kv.second;
  terms["total"] = total;
  return terms;
}

LossTerms egoMlpLoss(const torch::Tensor& plan, const std::vector<SampleTargets>& targets) {
  std::vector<torch::Tensor> fut, valid;
  const int64_t steps = plan.size(1);
  for (const auto& t : targets) {
    fut.push_back(t.ego_future.narrow(0, 0, steps).to(plan.options()));
    valid.push_back(t.ego_future_valid.narrow(0, 0, steps).to(plan.options()));
  }
  auto gt = torch::stack(fut), v = torch::stack(valid);
  auto l1 = ((plan - gt).abs() * v.unsqueeze(-1)).sum() / (2 * v.sum()).clamp_min(1);
  return {{"plan_l1", l1}, {"total", l1}};
}

}  // namespace invd
