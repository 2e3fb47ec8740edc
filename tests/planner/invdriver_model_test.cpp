// InVDriver model: output shapes at the cpu profile, per-module intra switches remove layers,
// the planning head's intra attention keeps modes apart, BEV projection, checkpoints.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <utility>

#include "invdriver_synthetic.h"
#include "planner/invdriver/ego_mlp.h"
#include "planner/invdriver/model/model.h"
#include "sim/world/camera_rig.h"

namespace invd {
namespace {

std::vector<int64_t> shape(const torch::Tensor& t) { return t.sizes().vec(); }

TEST(InvDriverModel, CpuProfileOutputShapes) {
  torch::set_num_threads(1);
  torch::manual_seed(0);
  const InvDriverConfig c = cpuProfile();
  InvDriverModel model(c);
  model->eval();
  torch::NoGradGuard no_grad;
  auto in = randomInput(c, 2);
  in.command = torch::tensor({0, 1}, torch::kLong);
  auto out = model(in);
  const int64_t d = c.embed_dim;
  EXPECT_EQ(shape(out.bev), (std::vector<int64_t>{2, d, 25, 50}));
  EXPECT_EQ(shape(out.map_points), (std::vector<int64_t>{2, 100, 20, 2}));
  EXPECT_EQ(shape(out.map_logits), (std::vector<int64_t>{2, 100, 3}));
  EXPECT_EQ(shape(out.agent_logits), (std::vector<int64_t>{2, 50, 6}));
  EXPECT_EQ(shape(out.agent_boxes), (std::vector<int64_t>{2, 50, 8}));
  EXPECT_EQ(shape(out.motion), (std::vector<int64_t>{2, 50, 5, 6, 2}));
  EXPECT_EQ(shape(out.motion_logits), (std::vector<int64_t>{2, 50, 5}));
  EXPECT_EQ(shape(out.plan), (std::vector<int64_t>{2, 3, 6, 2}));
  EXPECT_EQ(shape(out.plan_chosen), (std::vector<int64_t>{2, 6, 2}));
  EXPECT_EQ(out.map.layer_points.size(), size_t(c.map_layers));
  EXPECT_FALSE(torch::isnan(out.plan).any().item<bool>());
  EXPECT_FALSE(torch::isnan(out.map_points).any().item<bool>());
  // The command selects the mode.
  EXPECT_TRUE(torch::equal(out.plan_chosen[0], out.plan[0][0]));
  EXPECT_TRUE(torch::equal(out.plan_chosen[1], out.plan[1][1]));
  // Normalised map points stay in [0, 1].
  EXPECT_GE(out.map_points.min().item<float>(), 0.f);
  EXPECT_LE(out.map_points.max().item<float>(), 1.f);
}

InvDriverConfig tiny() { return synthetic::tinyConfig(); }

TEST(InvDriverModel, IntraSwitchesRemoveTheAddedLayers) {
  const InvDriverConfig full = tiny();
  const int64_t n = parameterCount(*InvDriverModel(full));
  int64_t intra_params = 0;
  {
    InvDriverModel m(full);
    for (const auto& item : m->named_parameters())
      if (item.key().find("intra") != std::string::npos ||
          item.key().find("query_init") != std::string::npos)
        intra_params += item.value().numel();
  }
  EXPECT_GT(intra_params, 0);
  int64_t removed = 0;
  for (int which = 0; which < 3; ++which) {
    InvDriverConfig c = full;
    (which == 0 ? c.perception_intra : which == 1 ? c.prediction_intra : c.planning_intra) = false;
    const int64_t m = parameterCount(*InvDriverModel(c));
    EXPECT_LT(m, n) << "switch " << which;
    removed += n - m;
    // The forward still runs.
    InvDriverModel model(c);
    torch::NoGradGuard no_grad;
    auto out = model(randomInput(c, 1));
    EXPECT_EQ(out.plan.size(1), 3);
  }
  EXPECT_EQ(removed, intra_params);
  // The attention mode does not change the parameter set.
  InvDriverConfig f = full;
  f.attention_mode = AttentionMode::full;
  EXPECT_EQ(parameterCount(*InvDriverModel(f)), n);
}

TEST(InvDriverModel, PlanningIntraAttentionKeepsModesApart) {
  InvDriverConfig c = tiny();
  c.plan_layers = 2;
  torch::manual_seed(1);
  PlanningHead head(c);
  head->eval();
  torch::NoGradGuard no_grad;
  const int64_t d = c.embed_dim, kp = c.plan_points;
  auto agents = torch::randn({1, 8, d}), acent = torch::rand({1, 8, 2});
  auto map = torch::randn({1, 10, d}), mcent = torch::rand({1, 10, 2});
  auto q = head->queries(torch::tensor({{5.0, 0.5, 0.1}}), torch::Tensor());
  auto q2 = q.clone();
  q2.slice(1, 0, kp) += torch::randn({1, kp, d});  // change mode 0's queries only
  auto a = head->decode(q, agents, acent, map, mcent),
       b = head->decode(q2, agents, acent, map, mcent);
  EXPECT_EQ((a[0][1] - b[0][1]).abs().max().item<float>(), 0.f);  // mode 1 untouched
  EXPECT_GT((a[0][0] - b[0][0]).abs().max().item<float>(), 0.f);  // mode 0 moved
  // With the unmasked ablation the modes interact.
  for (auto& m : head->modules())
    if (auto* ia = m->as<IntraAttention>()) ia->setMode(AttentionMode::full);
  a = head->decode(q, agents, acent, map, mcent);
  b = head->decode(q2, agents, acent, map, mcent);
  EXPECT_GT((a[0][1] - b[0][1]).abs().max().item<float>(), 0.f);
}

TEST(InvDriverModel, BevProjectionFindsTheFrontCamera) {
  InvDriverConfig c = tiny();
  BevEncoder bev(c);
  auto in = randomInput(c, 1);
  auto [grid, valid] = bev->project(in.intrinsics, in.extrinsics);
  // A cell straight ahead at ~10 m projects into CAM_FRONT (index 1) near the image centre
  // column, and no cell projects into the front camera from behind the ego.
  auto centres = bev->cellCentres();
  int64_t ahead = -1, behind = -1;
  for (int64_t i = 0; i < centres.size(0); ++i) {
    const float x = centres[i][0].item<float>(), y = centres[i][1].item<float>();
    if (x > 9 && x < 13 && (ahead < 0 || std::abs(y) < std::abs(centres[ahead][1].item<float>())))
      ahead = i;  // the cell nearest the centre line
    if (behind < 0 && x < -9 && std::abs(y) < 2) behind = i;
  }
  ASSERT_GE(ahead, 0);
  ASSERT_GE(behind, 0);
  EXPECT_TRUE(valid[0][1][ahead][0].item<bool>());
  // tiny(): the cell is 1.5 m off the centre line, 8 px at 10 m, of 64 px.
  EXPECT_LT(std::abs(grid[1][ahead][0][0].item<float>()), 0.6);
  EXPECT_FALSE(valid[0][1][behind][0].item<bool>());
  EXPECT_TRUE(valid[0][4][behind][0].item<bool>());  // CAM_BACK sees it
}

// The image point (u, v), continuous pixels, that feature (i, j) of the backbone's stride-2
// stages is centred on: the centroid of its receptive field, from autograd through as many 3x3,
// stride-2, padding-1 convolutions of ones as the backbone has stages.
std::pair<double, double> featureCentre(const InvDriverConfig& c, int64_t i, int64_t j) {
  auto image = torch::zeros({1, 1, c.image_height, c.image_width}, torch::requires_grad());
  auto x = image;
  for (size_t k = 0; k < c.backbone_channels.size(); ++k)
    x = torch::conv2d(x, torch::ones({1, 1, 3, 3}), {}, 2, 1);
  x[0][0][i][j].backward();
  auto w = image.grad()[0][0];
  auto us = torch::arange(c.image_width, torch::kFloat) + 0.5;
  auto vs = torch::arange(c.image_height, torch::kFloat) + 0.5;
  const double total = w.sum().item<double>();
  return {(w.sum(0) * us).sum().item<double>() / total,
          (w.sum(1) * vs).sum().item<double>() / total};
}

// For one camera: lift two synthetic feature maps, ramps whose value is each cell's column and
// row index, at every pillar point the camera sees, and return the largest distance, in feature
// cells, between where the lift sampled and where the point's pixel lies on the feature grid
// by the receptive fields' centres (two interior cells' centroids fix the linear map).
double liftMisregistration(const InvDriverConfig& c, int64_t cam) {
  BevEncoder bev(c);
  auto in = randomInput(c, 1);
  auto [grid, valid] = bev->project(in.intrinsics, in.extrinsics);
  int64_t hf = c.image_height, wf = c.image_width;
  for (size_t k = 0; k < c.backbone_channels.size(); ++k) hf = (hf + 1) / 2, wf = (wf + 1) / 2;
  const auto [u0, v0] = featureCentre(c, 2, 2);
  const auto [u1, v1] = featureCentre(c, 3, 3);
  auto ramps = torch::stack({torch::arange(wf, torch::kFloat).view({1, wf}).expand({hf, wf}),
                             torch::arange(hf, torch::kFloat).view({hf, 1}).expand({hf, wf})})
                   .unsqueeze(0);  // (1, 2, Hf, Wf)
  auto lifted = torch::grid_sampler(ramps, grid.narrow(0, cam, 1), 0, 0, false)
                    .view({2, -1})
                    .to(torch::kDouble);  // (2, N*Z): the feature column and row sampled
  // Every pillar point's pixel, by the rig's pinhole.
  auto pts = bev->pillars.to(torch::kDouble).t();  // (4, N*Z)
  auto p_cam = torch::matmul(in.extrinsics[0][cam].to(torch::kDouble), pts).narrow(0, 0, 3);
  auto uvw = torch::matmul(in.intrinsics[0][cam].to(torch::kDouble), p_cam);
  auto fu = 2 + (uvw[0] / uvw[2] - u0) / (u1 - u0);
  auto fv = 2 + (uvw[1] / uvw[2] - v0) / (v1 - v0);
  // Inside the image and half a cell clear of the feature map's zero-padded border.
  auto inside = valid[0][cam]
                    .flatten()
                    .logical_and(fu >= 0)
                    .logical_and(fu <= wf - 1)
                    .logical_and(fv >= 0)
                    .logical_and(fv <= hf - 1);
  EXPECT_GT(inside.sum().item<int64_t>(), 50) << "camera " << cam;
  auto err = torch::stack({lifted[0] - fu, lifted[1] - fv}).abs().amax(0).masked_select(inside);
  return err.max().item<double>();
}

TEST(InvDriverModel, TheLiftSamplesEachCameraWhereItsFeatureCellsAreCentred) {
  torch::set_num_threads(1);
  InvDriverConfig c = cpuProfile();  // 176 x 99: 7 feature rows cover 112 px
  double worst_edges = 0;
  for (int64_t cam = 0; cam < c.num_cameras; ++cam) {
    c.lift_registration = "centres";
    EXPECT_LT(liftMisregistration(c, cam), 0.02) << "camera " << cam;  // feature cells
    c.lift_registration = "edges";
    worst_edges = std::max(worst_edges, liftMisregistration(c, cam));
  }
  EXPECT_GT(worst_edges, 0.4);  // the old registration is off by about half a cell
}

TEST(InvDriverModel, CheckpointsFromBeforeTheRegistrationKeyKeepTheEdges) {
  InvDriverConfig c = tiny();
  InvDriverModel a(c);
  const std::string path = std::string(INVD_BINARY_DIR) + "/invdriver_model_test_old.ckpt";
  {
    torch::serialize::OutputArchive archive;
    a->save(archive);
    auto j = toJson(c);
    j.erase("lift_registration");
    archive.write("invd_config", c10::IValue(j.dump()));
    archive.save_to(path);
  }
  EXPECT_EQ(readCheckpointConfig(path).lift_registration, "edges");
  saveCheckpoint(path, a);
  EXPECT_EQ(readCheckpointConfig(path).lift_registration, "centres");
  std::remove(path.c_str());
}

TEST(InvDriverModel, CheckpointRoundTripAndArchitectureCheck) {
  const InvDriverConfig c = tiny();
  torch::manual_seed(2);
  InvDriverModel a(c);
  const std::string path = std::string(INVD_BINARY_DIR) + "/invdriver_model_test.ckpt";
  saveCheckpoint(path, a);
  EXPECT_EQ(readCheckpointConfig(path).map_instances, c.map_instances);
  torch::manual_seed(3);
  InvDriverModel b(c);
  loadCheckpoint(path, b);
  auto pa = a->parameters(), pb = b->parameters();
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i]));
  InvDriverConfig other = c;
  other.planning_intra = false;
  InvDriverModel m(other);
  try {
    loadCheckpoint(path, m);
    FAIL() << "expected an architecture error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("planning_intra"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(InvDriverModel, ACheckpointsDecodingIsRewrittenAndItsArchitectureIsNot) {
  const InvDriverConfig c = tiny();
  torch::manual_seed(5);
  InvDriverModel a(c);
  const std::string path = std::string(INVD_BINARY_DIR) + "/invdriver_model_test_rewrite.ckpt";
  saveCheckpoint(path, a);
  InvDriverConfig decoding = c;
  decoding.plan_stop_speed = 0.4;
  rewriteCheckpointConfig(path, decoding, path);
  EXPECT_EQ(readCheckpointConfig(path).plan_stop_speed, 0.4);
  InvDriverModel b(decoding);
  loadCheckpoint(path, b);
  auto pa = a->parameters(), pb = b->parameters();
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i]));
  InvDriverConfig wider = c;
  wider.embed_dim *= 2;
  EXPECT_THROW(rewriteCheckpointConfig(path, wider, path), std::invalid_argument);
  EXPECT_EQ(readCheckpointConfig(path).embed_dim, c.embed_dim);  // left as it was
  std::remove(path.c_str());
}

// Saves `base` at `path` and starts `variant` from it: the parameters left at their initial
// values must all belong to the variant's new input module `new_module`. Both end in eval mode.
void expectOnlyTheNewInputStartsFresh(InvDriverModel& base, InvDriverModel& variant,
                                      const std::string& path, const std::string& new_module) {
  saveCheckpoint(path, base);
  const auto fresh = initFromCheckpoint(path, variant);
  ASSERT_FALSE(fresh.empty());
  for (const auto& name : fresh) EXPECT_NE(name.find(new_module), std::string::npos) << name;
  base->eval();
  variant->eval();
}

// The navigation inputs: a target-point model fine-tuned from a command model starts as that
// model (the target enters at zero), reads the target once trained, and with the target alone
// ignores the command; ego_status off makes the plan independent of the ego status.
TEST(InvDriverModel, NavigationAndEgoStatusInputs) {
  const InvDriverConfig c = tiny();
  torch::manual_seed(4);
  InvDriverModel base(c);
  const std::string path = std::string(INVD_BINARY_DIR) + "/invdriver_nav_test.ckpt";
  InvDriverConfig both = c;
  both.navigation = "both";
  torch::manual_seed(5);
  InvDriverModel nav(both);
  expectOnlyTheNewInputStartsFresh(base, nav, path, "target_mlp");
  torch::NoGradGuard no_grad;
  torch::manual_seed(6);
  ModelInput in = randomInput(c, 2);
  in.command = torch::tensor({0, 1}, torch::kLong);
  in.target = torch::tensor({{30.0f, 0.0f}, {10.0f, 25.0f}});
  EXPECT_TRUE(torch::allclose(base(in).plan, nav(in).plan, 1e-5, 1e-5));
  for (auto& p : nav->planning_head->target_mlp->fc2->parameters()) p.normal_(0, 0.5);
  ModelInput moved = in;
  moved.target = torch::tensor({{0.0f, -30.0f}, {30.0f, 0.0f}});
  EXPECT_GT((nav(in).plan - nav(moved).plan).abs().max().item<float>(), 1e-4);
  // The command picks the mode under "both" and nothing under "target".
  auto out = nav(in);
  EXPECT_TRUE(torch::equal(out.plan_chosen[1], out.plan[1][1]));
  InvDriverConfig target_only = c;
  target_only.navigation = "target";
  InvDriverModel t(target_only);
  t->eval();
  auto a = t(in);
  ModelInput other_cmd = in;
  other_cmd.command = torch::tensor({2, 2}, torch::kLong);
  EXPECT_TRUE(torch::equal(a.plan_chosen, t(other_cmd).plan_chosen));
  EXPECT_TRUE(torch::equal(a.plan_chosen[1], a.plan[1][0]));
  // No ego status: none of its parameters, and the plan ignores it.
  InvDriverConfig blind = c;
  blind.ego_status = false;
  InvDriverModel nb(blind);
  nb->eval();
  EXPECT_TRUE(nb->planning_head->status_mlp.is_empty());
  ModelInput fast = in;
  fast.ego_status = torch::tensor({{12.0f, 1.0f, 0.2f}, {3.0f, -2.0f, 0.0f}});
  EXPECT_TRUE(torch::equal(nb(in).plan, nb(fast).plan));
  // Without the acceleration: the speed still moves the plan, the acceleration does not.
  InvDriverConfig no_accel = c;
  no_accel.ego_accel = false;
  InvDriverModel na(no_accel);
  na->eval();
  ModelInput braking = fast;
  braking.ego_status = torch::tensor({{12.0f, -4.0f, 0.2f}, {3.0f, 3.0f, 0.0f}});
  EXPECT_TRUE(torch::equal(na(fast).plan, na(braking).plan));
  EXPECT_GT((na(in).plan - na(fast).plan).abs().max().item<float>(), 1e-4);
  EXPECT_GT((base(fast).plan - base(braking).plan).abs().max().item<float>(), 1e-5);
  // Another architecture beyond the inputs is refused.
  InvDriverConfig wider = both;
  wider.embed_dim = c.embed_dim * 2;
  InvDriverModel w(wider);
  EXPECT_THROW(initFromCheckpoint(path, w), std::runtime_error);
  std::remove(path.c_str());
}

// The route ahead: a route_points model started from a checkpoint without it plans as that
// checkpoint (the route enters at zero), and once its route input is trained the plan follows
// where the route bends; a model without route_points needs no route input.
TEST(InvDriverModel, RoutePointsEnterAtZeroAndThenMoveThePlan) {
  const InvDriverConfig c = tiny();
  torch::manual_seed(4);
  InvDriverModel base(c);
  const std::string path = std::string(INVD_BINARY_DIR) + "/invdriver_route_test.ckpt";
  InvDriverConfig with_route = c;
  with_route.route_points = true;
  InvDriverModel routed(with_route);
  expectOnlyTheNewInputStartsFresh(base, routed, path, "route_mlp");
  torch::NoGradGuard no_grad;
  torch::manual_seed(6);
  ModelInput straight = randomInput(c, 1);
  straight.route = torch::Tensor();
  EXPECT_FALSE(base(straight).plan.isnan().any().item<bool>());  // no route input needed
  straight.route =
      torch::tensor({5.0f, 0.0f, 10.0f, 0.0f, 15.0f, 0.0f, 20.0f, 0.0f, 25.0f, 0.0f, 30.0f, 0.0f})
          .view({1, 6, 2});
  EXPECT_TRUE(torch::allclose(base(straight).plan, routed(straight).plan, 1e-5, 1e-5));
  for (auto& p : routed->planning_head->route_mlp->fc2->parameters()) p.normal_(0, 0.5);
  ModelInput bend = straight;
  bend.route = torch::tensor(
                   {5.0f, 0.0f, 10.0f, 1.0f, 13.0f, 5.0f, 14.0f, 10.0f, 14.0f, 15.0f, 14.0f, 20.0f})
                   .view({1, 6, 2});
  EXPECT_GT((routed(straight).plan - routed(bend).plan).abs().max().item<float>(), 1e-4);
  ModelInput missing = straight;
  missing.route = torch::Tensor();
  EXPECT_THROW(routed(missing), c10::Error);
  std::remove(path.c_str());
}

// The plan prior: started from a command-only checkpoint and a trained ego-MLP, the plan of every
// mode is the ego-MLP's for that mode's command (the decoder's head starts at zero); an ego-MLP
// with other inputs, or a model without the prior, is refused.
TEST(InvDriverModel, PlanPriorStartsAsTheEgoMlp) {
  const InvDriverConfig c = tiny();
  torch::manual_seed(7);
  InvDriverModel base(c);
  const std::string ckpt = std::string(INVD_BINARY_DIR) + "/invdriver_prior_test.ckpt";
  const std::string mlp_path = std::string(INVD_BINARY_DIR) + "/invdriver_prior_test.mlp";
  saveCheckpoint(ckpt, base);
  InvDriverConfig pc = c;
  pc.navigation = "both";
  pc.plan_prior = true;
  InvDriverModel m(pc);
  const auto fresh = initFromCheckpoint(ckpt, m);
  EXPECT_TRUE(std::any_of(fresh.begin(), fresh.end(),
                          [](const std::string& n) { return n.find("prior") != n.npos; }));
  EgoMlp mlp(planPriorConfig(pc));
  saveEgoMlp(mlp_path, mlp);
  initPlanPrior(mlp_path, m);
  m->eval();
  mlp->eval();
  torch::NoGradGuard no_grad;
  torch::manual_seed(8);
  ModelInput in = randomInput(c, 2);
  in.ego_status = torch::tensor({{8.0f, 0.5f, 0.1f}, {2.0f, -1.0f, -0.2f}});
  in.target = torch::tensor({{30.0f, 0.0f}, {12.0f, 20.0f}});
  const auto plan = m(in).plan;
  for (int64_t k = 0; k < 3; ++k) {
    const auto want = mlp->forward(in.ego_status, torch::full({2}, k, torch::kLong), in.target);
    EXPECT_TRUE(torch::allclose(plan.select(1, k), want, 1e-5, 1e-5)) << "mode " << k;
  }
  // Once the decoder's head is non-zero the scene changes the plan around the prior.
  for (auto& p : m->planning_head->head->fc2->parameters()) p.normal_(0, 0.5);
  EXPECT_FALSE(torch::allclose(
      m(in).plan.select(1, 0),
      mlp->forward(in.ego_status, torch::zeros({2}, torch::kLong), in.target), 1e-3, 1e-3));
  EgoMlp no_target;  // reads no target point: not this model's prior
  saveEgoMlp(mlp_path, no_target);
  EXPECT_THROW(initPlanPrior(mlp_path, m), std::runtime_error);
  EXPECT_THROW(initPlanPrior(mlp_path, base), std::runtime_error);
  std::remove(ckpt.c_str());
  std::remove(mlp_path.c_str());
}

// plan_prior_frozen: the plan loss reaches the decoder but not the prior. plan_prior_anchor: the
// correction (plan minus prior) depends on where the prior puts each point; without it, it does
// not.
TEST(InvDriverModel, PlanPriorAnchorAndFreeze) {
  InvDriverConfig c = tiny();
  c.navigation = "both";
  c.plan_prior = true;
  c.ego_status = false;
  const int64_t d = c.embed_dim;
  torch::manual_seed(3);
  auto status = torch::tensor({{6.0f, 0.0f, 0.0f}}), target = torch::tensor({{25.0f, 4.0f}});
  auto agents = torch::randn({1, 8, d}), acent = torch::rand({1, 8, 2});
  auto map = torch::randn({1, 10, d}), mcent = torch::rand({1, 10, 2});
  auto priorGradNorm = [&](bool frozen) {
    InvDriverConfig fc = c;
    fc.plan_prior_frozen = frozen;
    torch::manual_seed(4);
    PlanningHead head(fc);
    head->forward(status, target, {}, agents, acent, map, mcent).abs().sum().backward();
    double prior_grad = 0, head_grad = 0;
    for (const auto& p : head->prior->parameters())
      if (p.grad().defined()) prior_grad += p.grad().norm().item<double>();
    for (const auto& p : head->head->parameters())
      if (p.grad().defined()) head_grad += p.grad().norm().item<double>();
    EXPECT_GT(head_grad, 0.0) << "frozen " << frozen;
    return prior_grad;
  };
  EXPECT_EQ(priorGradNorm(true), 0.0);
  EXPECT_GT(priorGradNorm(false), 0.0);

  torch::NoGradGuard no_grad;
  auto correctionMoves = [&](bool anchor) {
    InvDriverConfig ac = c;
    ac.plan_prior_anchor = anchor;
    torch::manual_seed(5);
    PlanningHead head(ac);
    head->eval();
    auto correction = [&] {
      return head->forward(status, target, {}, agents, acent, map, mcent) -
             head->priorPlan(status, target);
    };
    const auto before = correction();
    for (auto& p : head->prior->parameters()) p.add_(torch::randn_like(p) * 0.5);
    return (correction() - before).abs().max().item<double>();
  };
  EXPECT_GT(correctionMoves(true), 1e-2);
  EXPECT_LT(correctionMoves(false), 1e-4);
  InvDriverConfig bad = tiny();
  bad.plan_prior_anchor = true;  // without plan_prior
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

}  // namespace
}  // namespace invd

namespace invd {
namespace {

// The sparse spatial cross-attention (visible points only) equals sampling everything densely
// and masking.
TEST(InvDriverModel, SparseSpatialCrossAttentionEqualsDenseReference) {
  InvDriverConfig c = tiny();
  c.bev_conv_blocks = 0;
  torch::manual_seed(4);
  BevEncoder bev(c);
  auto layer = bev->layers[0]->as<BevLayer>();
  {
    torch::NoGradGuard no_grad;  // non-trivial per-camera/per-height weights
    layer->weights->weight.normal_(0, 0.3);
  }
  auto in = randomInput(c, 2);
  const int64_t cams = c.num_cameras, d = c.embed_dim, z = int64_t(c.pillar_heights.size());
  auto feats = torch::randn({2, cams, d, 3, 4});
  auto value = feats.flatten(0, 1);
  const int64_t n = int64_t(c.bev_size_x) * c.bev_size_y;
  auto q = torch::randn({2, n, d}), pos = torch::randn({1, n, d});
  auto vis = bev->visibility(in.intrinsics, in.extrinsics);
  auto sparse = layer->forward(q, pos, value, vis);
  // Dense reference.
  auto [grid, valid] = bev->project(in.intrinsics, in.extrinsics);
  auto v = layer->value_proj(value.permute({0, 2, 3, 1})).permute({0, 3, 1, 2});
  auto sampled = torch::grid_sampler(v, grid, 0, 0, false).view({2, cams, d, n, z});
  auto vnc = valid.permute({0, 2, 1, 3});
  auto logits = layer->weights(q + pos).view({2, n, cams, z}).masked_fill(vnc.logical_not(), -1e4);
  auto w = torch::softmax(logits.flatten(2), -1).view({2, n, cams, z}) * vnc.to(torch::kFloat);
  auto agg = torch::einsum("bcdnz,bncz->bnd", {sampled, w});
  auto dense = layer->ffn(layer->norm(q + layer->out_proj(agg)));
  EXPECT_LT((sparse - dense).abs().max().item<float>(), 1e-4);
  EXPECT_GT(vis.cell[1].numel(), 0);
}

}  // namespace
}  // namespace invd
