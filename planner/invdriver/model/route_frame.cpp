#include "planner/invdriver/model/route_frame.h"

namespace invd {
namespace {

constexpr double kExtension = 1000.0;  // m: beyond it the plan is a straight line anyway
constexpr double kDegenerate = 1e-3;   // m: shorter segments take their predecessor's direction

torch::Tensor unit(const torch::Tensor& v) { return v / (v.pow(2).sum(-1, true) + 1e-12).sqrt(); }

}  // namespace

torch::Tensor routeFrameToEgo(const torch::Tensor& sd, const torch::Tensor& route) {
  TORCH_CHECK(route.dim() == 3 && route.size(2) == 2 && route.size(0) == sd.size(0),
              "routeFrameToEgo: route must be (B, R, 2) with the plan's batch");
  TORCH_CHECK(sd.size(-1) == 2, "routeFrameToEgo: the plan's last dimension must be (s, d)");
  const int64_t b = sd.size(0), r = route.size(1);
  const auto flat = sd.reshape({b, -1, 2});  // (B, N, 2)
  torch::Tensor nodes, lengths, tangents;    // polyline (B, R+3, 2), arc length, vertex tangents
  {
    torch::NoGradGuard no_grad;
    const auto origin = torch::zeros({b, 1, 2}, route.options());
    auto core = torch::cat({origin, route.detach()}, 1);  // (B, R+1, 2)
    auto seg = core.narrow(1, 1, r) - core.narrow(1, 0, r);
    auto seg_len = seg.pow(2).sum(-1).sqrt();
    // Each segment's direction; a degenerate one keeps the previous direction (or +x).
    std::vector<torch::Tensor> dirs;
    auto prev = torch::tensor({1.0, 0.0}, route.options()).expand({b, 2});
    for (int64_t k = 0; k < r; ++k) {
      auto ok = (seg_len.select(1, k) > kDegenerate).unsqueeze(-1);
      prev = torch::where(ok, unit(seg.select(1, k)), prev);
      dirs.push_back(prev);
    }
    // Degenerate segments then take the next direction: a leading run gets the first real one
    // (a degenerate segment's own direction only shapes the vertex tangents).
    for (int64_t k = r - 2; k >= 0; --k) {
      auto ok = (seg_len.select(1, k) > kDegenerate).unsqueeze(-1);
      dirs[size_t(k)] = torch::where(ok, dirs[size_t(k)], dirs[size_t(k + 1)]);
    }
    auto first = dirs.front(), last = dirs.back();
    nodes = torch::cat({(core.select(1, 0) - kExtension * first).unsqueeze(1), core,
                        (core.select(1, r) + kExtension * last).unsqueeze(1)},
                       1);  // (B, R+3, 2)
    lengths = torch::cat(
        {torch::full({b, 1}, -kExtension, route.options()), torch::zeros({b, 1}, route.options()),
         seg_len.cumsum(1), (seg_len.sum(1, true) + kExtension)},
        1);  // (B, R+3): the arc length at each node, 0 at the ego origin
    // Vertex tangents: each end's segment direction, inside the mean of the two neighbours'.
    std::vector<torch::Tensor> seg_dirs = {first};
    seg_dirs.insert(seg_dirs.end(), dirs.begin(), dirs.end());
    seg_dirs.push_back(last);  // R+2 segment directions
    std::vector<torch::Tensor> vt = {seg_dirs.front()};
    for (size_t k = 1; k < seg_dirs.size(); ++k) {
      auto mean = seg_dirs[k - 1] + seg_dirs[k];
      auto ok = (mean.pow(2).sum(-1, true) > 1e-6);
      vt.push_back(torch::where(ok, unit(mean), seg_dirs[k]));
    }
    vt.push_back(seg_dirs.back());
    tangents = torch::stack(vt, 1);  // (B, R+3, 2)
  }
  const auto s = flat.select(-1, 0).to(route.scalar_type());
  const auto d = flat.select(-1, 1).to(route.scalar_type());
  const int64_t n_seg = lengths.size(1) - 1;
  auto idx = (torch::searchsorted(lengths, s.detach().contiguous(), false, true) - 1)
                 .clamp(0, n_seg - 1);  // (B, N): the segment holding s
  auto take = [&](const torch::Tensor& t, const torch::Tensor& i) {
    return t.gather(1, i.unsqueeze(-1).expand({b, i.size(1), t.size(2)}));
  };
  auto l0 = lengths.gather(1, idx), l1 = lengths.gather(1, idx + 1);
  auto frac = (s - l0) / (l1 - l0).clamp_min(kDegenerate);  // in [0, 1] within kExtension
  auto p0 = take(nodes, idx), p1 = take(nodes, idx + 1);
  auto on_route = p0 + frac.unsqueeze(-1) * (p1 - p0);
  auto w = frac.detach().clamp(0, 1).unsqueeze(-1);
  auto tangent = unit((1 - w) * take(tangents, idx) + w * take(tangents, idx + 1));
  auto normal = torch::stack({-tangent.select(-1, 1), tangent.select(-1, 0)}, -1);
  auto out = on_route + d.unsqueeze(-1) * normal;
  return out.to(sd.scalar_type()).view(sd.sizes());
}

}  // namespace invd
