#include "planner/invdriver/model/agent_decoder.h"

#include <cmath>

#include "planner/invdriver/model/gt_perception.h"

namespace invd {

AgentSeeds heatmapSeeds(const torch::Tensor& heatmap_logits, const torch::Tensor& boxes,
                        int64_t n) {
  torch::NoGradGuard no_grad;
  const int64_t b = heatmap_logits.size(0), h = heatmap_logits.size(2), w = heatmap_logits.size(3);
  TORCH_CHECK(heatmap_logits.size(1) == 1 && boxes.size(0) == b && boxes.size(2) == h &&
                  boxes.size(3) == w && boxes.size(1) >= 2 && n <= h * w,
              "heatmapSeeds: a (B, 1, H, W) heatmap, (B, code, H, W) boxes and n <= H * W");
  const auto score = torch::sigmoid(heatmap_logits.to(torch::kFloat));
  const auto local_max = torch::max_pool2d(score, {3, 3}, {1, 1}, {1, 1});
  const auto peaks = (score * (score == local_max).to(torch::kFloat)).view({b, h * w});
  AgentSeeds s;
  auto [top, cells] = peaks.topk(n, 1);
  s.cells = cells;
  s.scores = top.unsqueeze(-1);
  const auto at_cells = cells.unsqueeze(1).expand({b, 2, n});
  const auto offsets = boxes.narrow(1, 0, 2).to(torch::kFloat).flatten(2).gather(2, at_cells);
  const auto col = (cells % w).to(torch::kFloat);
  const auto row = torch::div(cells, w, "floor").to(torch::kFloat);
  const auto x01 = (col + 0.5 + offsets.select(1, 0).clamp(-1, 1)) / double(w);
  const auto y01 = (row + 0.5 + offsets.select(1, 1).clamp(-1, 1)) / double(h);
  s.reference01 = torch::stack({x01, y01}, -1).clamp(1e-3, 1 - 1e-3);
  return s;
}

torch::Tensor seedKeyMask(const AgentSeeds& seeds, double min_score) {
  return keyMaskFromLabels((seeds.scores.squeeze(-1) >= min_score).to(torch::kLong) - 1);
}

AgentDecoderLayerImpl::AgentDecoderLayerImpl(const InvDriverConfig& c) {
  const int64_t d = c.embed_dim;
  self_attn = register_module("self_attn", AttentionBlock(d, c.num_heads, c.dropout));
  cross = register_module("cross", BevSamplingAttention(d, c.num_heads, c.sampling_points));
  ffn = register_module("ffn", Ffn(d, c.ffn_dim, c.dropout));
}

torch::Tensor AgentDecoderLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& pos,
                                             const torch::Tensor& reference,
                                             const torch::Tensor& bev) {
  auto y = self_attn(x, pos, x, pos);
  y = cross(y, pos, reference, bev);
  return ffn(y);
}

AgentDecoderImpl::AgentDecoderImpl(const InvDriverConfig& c) : config_(c) {
  const int64_t d = c.embed_dim;
  if (c.agent_queries_from_heatmap) {
    seed_content = register_module("seed_content", torch::nn::Linear(d + 1, d));
    seed_pos = register_module("seed_pos", PositionEncoder(d));
  } else {
    query_embed = register_parameter("query_embed", torch::randn({c.agent_queries, 2 * d}));
    reference = register_module("reference", torch::nn::Linear(d, 2));
  }
  layers = register_module("layers", torch::nn::ModuleList());
  reg_heads = register_module("reg_heads", torch::nn::ModuleList());
  cls_heads = register_module("cls_heads", torch::nn::ModuleList());
  for (int i = 0; i < c.det_layers; ++i) {
    layers->push_back(AgentDecoderLayer(c));
    auto reg = Mlp(d, d, kBoxCode);
    auto cls = torch::nn::Linear(d, c.agent_classes);
    torch::NoGradGuard no_grad;
    // Start boxes as a 4.5 x 1.9 m car heading forward, at rest.
    reg->fc2->bias.zero_();
    reg->fc2->bias[2] = std::log(4.5);
    reg->fc2->bias[3] = std::log(1.9);
    reg->fc2->bias[5] = 1.0;
    cls->bias.fill_(-4.595);  // prior 0.01
    reg_heads->push_back(reg);
    cls_heads->push_back(cls);
  }
}

AgentDecoderOutput AgentDecoderImpl::forward(const torch::Tensor& bev, const AgentSeeds* seeds) {
  const int64_t b = bev.size(0), d = config_.embed_dim;
  torch::Tensor pos, x, ref;
  if (config_.agent_queries_from_heatmap) {
    TORCH_CHECK(seeds && seeds->cells.defined() && seeds->cells.size(0) == b &&
                    seeds->cells.size(1) == config_.agent_queries,
                "AgentDecoder: agent_queries_from_heatmap needs heatmapSeeds for ",
                config_.agent_queries, " queries");
    const auto cells = seeds->cells.unsqueeze(-1).expand({b, -1, d});
    const auto at_peaks = bev.flatten(2).transpose(1, 2).gather(1, cells);  // (B, N, d)
    x = seed_content(torch::cat({at_peaks, seeds->scores.to(bev.scalar_type())}, -1));
    ref = seeds->reference01.to(bev.scalar_type());
    pos = seed_pos(ref);
  } else {
    pos = query_embed.narrow(1, 0, d).unsqueeze(0).expand({b, -1, -1});
    x = query_embed.narrow(1, d, d).unsqueeze(0).expand({b, -1, -1});
    ref = torch::sigmoid(reference(pos));
  }
  const BevRange range = BevRange::of(config_);
  AgentDecoderOutput out;
  for (size_t i = 0; i < layers->size(); ++i) {
    x = layers[i]->as<AgentDecoderLayer>()->forward(x, pos, ref, bev);
    auto raw = reg_heads[i]->as<Mlp>()->forward(x);  // (B, N, 8)
    auto centre01 = torch::sigmoid(inverseSigmoid(ref) + raw.narrow(2, 0, 2));
    auto boxes = torch::cat({range.denormalize(centre01), raw.narrow(2, 2, kBoxCode - 2)}, -1);
    out.layer_boxes.push_back(boxes);
    out.layer_logits.push_back(cls_heads[i]->as<torch::nn::Linear>()->forward(x));
    ref = centre01.detach();
  }
  out.logits = out.layer_logits.back();
  out.boxes = out.layer_boxes.back();
  out.centres01 = ref;
  out.features = x;
  out.pos = pos;
  return out;
}

}  // namespace invd
