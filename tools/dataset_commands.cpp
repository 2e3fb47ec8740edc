// invdrive dataset / dataset-one: expert rollouts to shards, --inspect and --preview.
#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "planner/baselines.h"
#include "render/bev_canvas.h"
#include "render/video_writer.h"
#include "sim/loop/dataset_recorder.h"
#include "sim/loop/loop_stepper.h"
#include "sim/world/frames.h"
#include "tools/commands.h"
#include "tools/suite/provenance.h"
#include "tools/suite/stop_signals.h"

namespace invd {
namespace fs = std::filesystem;

namespace {

// The dataset-one arguments of a collection.
std::vector<std::string> childArgs(const DatasetArgs& a) {
  std::vector<std::string> args{"--width", std::to_string(a.width), "--height",
                                std::to_string(a.height)};
  if (a.no_images) args.push_back("--no-images");
  if (!a.drive.empty() || a.perturb > 0) {
    const std::string drive = a.drive.empty() ? a.teacher : a.drive;
    args.insert(args.end(),
                {"--drive", drive, "--teacher", a.teacher, "--beta", std::to_string(a.beta),
                 "--perturb", std::to_string(a.perturb), "--threads", std::to_string(a.threads)});
    if (!a.weights.empty()) args.insert(args.end(), {"--weights", a.weights});
  }
  return args;
}

// What makes a rollout (the child arguments without --threads, which changes the speed, not the
// data): resume and merge accept only rollouts of the same recipe.
std::string recipeOf(const DatasetArgs& a) {
  const auto args = childArgs(a);
  std::string recipe = "dataset";
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--threads") {
      ++i;
      continue;
    }
    recipe += " " + args[i];
  }
  return recipe;
}

}  // namespace

int cmdDataset(const DatasetArgs& a, const std::string& program) {
  std::string suite;
  std::vector<SuiteJob> jobs;
  nlohmann::json provenance;  // of the collection recipe, computed once
  try {
    validateResolution(a.width, a.height);
    if (!a.drive.empty() || a.perturb > 0) {  // the planners load now, or the input is bad
      const CameraRig rig = CameraRig::nuscenes(a.width, a.height);
      makeMixture(a, rig, 0);
    }
    jobs = planJobs(a.target, -1, &suite);
    fs::create_directories(fs::path(a.out) / "shards");
    provenance = runProvenance(recipeOf(a), a.weights, "");
    jobs = selectShard(jobs, a.shard, suite, provenance, a.out);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  SuiteRunOptions o;
  o.program = program;
  o.child_command = "dataset-one";
  o.child_args = childArgs(a);
  o.out_dir = a.out;
  o.workers = a.workers;
  o.resume = a.resume;
  o.provenance = jobStamp(provenance);
  spdlog::info("dataset {}: {} rollouts on {} worker(s) -> {}", suite, jobs.size(), a.workers,
               a.out);
  std::vector<nlohmann::json> results;
  nlohmann::json interrupted = nlohmann::json::array();
  for (const auto& r : runSuiteJobs(jobs, o)) {
    if (isInterrupted(r))
      interrupted.push_back(r);
    else
      results.push_back(r);
  }
  long samples = 0;
  int errors = 0;
  for (const auto& r : results) {
    samples += r.value("samples", 0);
    errors += r.value("status", "") != "ok";
  }
  nlohmann::json index{{"suite", suite},        {"rollouts", results},
                       {"samples", samples},    {"shard_version", kShardVersion},
                       {"width", a.width},      {"height", a.height},
                       {"images", !a.no_images}};
  if (!a.drive.empty() || a.perturb > 0)
    index["on_policy"] = {{"drive", a.drive.empty() ? a.teacher : a.drive},
                          {"weights", a.weights},
                          {"teacher", a.teacher},
                          {"beta", a.beta},
                          {"perturb", a.perturb}};
  if (!interrupted.empty()) index["interrupted"] = interrupted;
  writeFileAtomically(a.out + "/index.json", index.dump(2) + "\n");
  spdlog::info("dataset {}: {} samples in {} shards ({} failed)", suite, samples,
               results.size() - errors, errors);
  if (interrupted.empty()) return 0;
  spdlog::warn("dataset {}: {} rollouts interrupted; --resume records them", suite,
               interrupted.size());
  return stoppedExitCode(interrupted[0].value("signal", 15));
}

std::unique_ptr<MixturePlanner> makeMixture(const DatasetArgs& a, const CameraRig& rig,
                                            uint64_t seed) {
  const std::string drive = a.drive.empty() ? a.teacher : a.drive;
  if (drive == "sumo-expert") throw ConfigError("--drive sumo-expert: SUMO's ego cannot be mixed");
  MixtureOptions mo;
  mo.beta = a.drive.empty() ? 1.0 : a.beta;
  mo.perturb_probability = a.perturb;
  mo.seed = seed;
  std::unique_ptr<Planner> teacher;
  try {
    teacher = makePlanner(a.teacher, "", rig, 1);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("--teacher: ") + e.what());
  }
  auto learner = makePlanner(drive, a.weights, rig, a.threads);
  try {
    return std::make_unique<MixturePlanner>(std::move(learner), std::move(teacher), mo);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
}

int cmdDatasetOne(const DatasetArgs& a) {
  ScenarioSpec spec;
  std::unique_ptr<RoadNetwork> net;
  std::unique_ptr<MixturePlanner> mixture;
  const bool on_policy = !a.drive.empty() || a.perturb > 0;
  const CameraRig rig = CameraRig::nuscenes(a.width, a.height);  // the learner's and the renderer's
  try {
    spec = loadScenario(a.target);
    net = std::make_unique<RoadNetwork>(RoadNetwork::load(spec.map_path));
    resolveAndCheck(spec, *net);
    if (on_policy) {  // seeded per rollout: its own mixture and perturbation draws
      const int s = a.seed >= 0 ? a.seed : spec.seed;
      const auto* name = reinterpret_cast<const uint8_t*>(spec.name.data());
      mixture = makeMixture(a, rig, (uint64_t(s) << 32) ^ crc32(name, spec.name.size()));
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  const int seed = a.seed >= 0 ? a.seed : spec.seed;
  const ScenarioSpec varied = varyScenario(spec, seed);
  const ExtractedMap map = extractMap(*net);
  const LoopConfig loop;
  const std::string stem = spec.name + "__s" + std::to_string(seed);
  const fs::path shard_path =
      fs::path(a.out).parent_path().parent_path() / "shards" / (stem + ".shard");
  nlohmann::json result{{"name", spec.name}, {"seed", seed}};
  try {
    SceneRenderer renderer(renderConfigFor(varied, rig));
    RunContext ctx{varied, *net, map, seed, loop, false};
    DatasetOptions options;
    options.images = !a.no_images;
    Shard shard;
    if (mixture) {
      if (a.no_images && mixture->needsImages())
        throw ConfigError("--no-images: the learner " + mixture->name() + " reads camera images");
      ctx.cameras = [&renderer, rig](const Scene& s) { return renderer.render(s, rig); };
      shard = recordMixtureRollout(ctx, *mixture, renderer, rig, options);
      result["teacher_calls"] = mixture->teacherCalls();
      result["perturbed_calls"] = mixture->perturbedCalls();
      result["calls"] = mixture->calls();
    } else {
      shard = recordExpertRollout(ctx, renderer, rig, options);
    }
    fs::create_directories(shard_path.parent_path());
    writeShard(shard, shard_path.string());
    result["status"] = "ok";
    result["samples"] = shard.samples.size();
    result["shard"] = shard_path.filename().string();
  } catch (const std::exception& e) {
    result["status"] = "error";
    result["error"] = e.what();
    spdlog::error("{}: {}", spec.name, e.what());
  }
  fs::create_directories(fs::path(a.out).parent_path());
  writeFileAtomically(a.out, result.dump(2) + "\n");
  return result["status"] == "ok" ? 0 : 1;
}

int cmdDatasetInspect(const std::string& dir) {
  const auto shards = listShards(dir);
  if (shards.empty()) {
    spdlog::error("{}: no shards (expected {}/shards/*.shard)", dir, dir);
    return 2;
  }
  long samples = 0, agents = 0, valid_future = 0;
  std::map<std::string, long> map_classes, agent_classes, commands;
  int bad = 0;
  for (const auto& path : shards) {
    Shard s;
    try {
      s = readShard(path);
    } catch (const ShardError& e) {
      std::printf("BAD SHARD %s\n", e.what());
      ++bad;
      continue;
    }
    for (const auto& smp : s.samples) {
      ++samples;
      agents += long(smp.agents.size());
      commands[toString(smp.command)]++;
      valid_future += smp.ego_future_valid.back();
      for (const auto& m : smp.map) map_classes[toString(m.cls)]++;
      for (const auto& g : smp.agents) agent_classes[toString(g.cls)]++;
    }
  }
  std::printf(
      "shards: %zu (%d failed their check)\nsamples: %ld (%ld with a full 3 s ego future)\n",
      shards.size(), bad, samples, valid_future);
  std::printf("agents per sample: %.2f\n", samples ? double(agents) / samples : 0.0);
  auto print = [](const char* title, const std::map<std::string, long>& m) {
    std::printf("%s:", title);
    for (const auto& [k, v] : m) std::printf(" %s=%ld", k.c_str(), v);
    std::printf("\n");
  };
  print("map elements", map_classes);
  print("agents", agent_classes);
  print("commands", commands);
  return bad ? 1 : 0;
}

namespace {

// Ground truth of a sample drawn over one camera image (ego-frame labels through the rig).
void drawOnCamera(cv::Mat& img, const ShardCamera& cam, const DatasetSample& s) {
  Eigen::Matrix3d K;
  Eigen::Matrix4d T;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K(r, c) = cam.K[size_t(r * 3 + c)];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T(r, c) = cam.camera_to_ego[size_t(r * 4 + c)];
  const Eigen::Matrix4d ego_to_cam = T.inverse();
  auto px = [&](const Eigen::Vector3d& p, cv::Point2d* out) {
    const Eigen::Vector4d q = ego_to_cam * p.homogeneous();
    if (q.z() < 0.3) return false;
    const Eigen::Vector3d uv = K * (q.head<3>() / q.z());
    *out = {uv.x(), uv.y()};
    return true;
  };
  auto line = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, cv::Scalar colour) {
    cv::Point2d pa, pb;
    if (px(a, &pa) && px(b, &pb)) cv::line(img, pa, pb, colour, 1, cv::LINE_AA);
  };
  const cv::Scalar map_colour[3] = {{0, 200, 255}, {255, 255, 0}, {0, 0, 255}};
  for (const auto& m : s.map) {
    const size_t n = m.points.size();
    for (size_t i = 0; i + (m.closed ? 0 : 1) < n; ++i)
      line({m.points[i].x(), m.points[i].y(), 0},
           {m.points[(i + 1) % n].x(), m.points[(i + 1) % n].y(), 0}, map_colour[int(m.cls)]);
  }
  for (const auto& a : s.agents) {
    const auto corners = a.box.corners();
    for (double z : {0.0, a.height})
      for (size_t i = 0; i < 4; ++i)
        line({corners[i].x(), corners[i].y(), z},
             {corners[(i + 1) % 4].x(), corners[(i + 1) % 4].y(), z}, {0, 255, 0});
    for (size_t i = 0; i < 4; ++i)
      line({corners[i].x(), corners[i].y(), 0}, {corners[i].x(), corners[i].y(), a.height},
           {0, 255, 0});
  }
  for (size_t i = 0; i + 1 < s.ego_future.size(); ++i)
    if (s.ego_future_valid[i + 1])
      line({s.ego_future[i].x(), s.ego_future[i].y(), 0},
           {s.ego_future[i + 1].x(), s.ego_future[i + 1].y(), 0}, {255, 0, 255});
}

}  // namespace

int cmdDatasetPreview(const std::string& dir, const std::string& out, int count) {
  const auto shards = listShards(dir);
  if (shards.empty()) {
    spdlog::error("{}: no shards", dir);
    return 2;
  }
  fs::create_directories(out);
  int written = 0;
  const size_t stride = std::max<size_t>(1, shards.size() / size_t(std::max(1, count)));
  for (size_t k = 0; k < shards.size() && written < count; k += stride) {
    const Shard shard = readShard(shards[k]);
    if (shard.samples.empty()) continue;
    const DatasetSample& s = shard.samples[shard.samples.size() / 2];
    std::vector<CameraImage> images = decodeImages(shard, s);
    for (size_t c = 0; c < images.size(); ++c) {
      // Upscale first so thin label lines stay visible.
      cv::Mat rgb(images[c].height, images[c].width, CV_8UC3, images[c].rgb.data());
      cv::Mat big;
      cv::resize(rgb, big, {}, 4, 4, cv::INTER_NEAREST);
      ShardCamera cam = shard.rig[c];
      for (size_t i : {0, 2, 4, 5}) cam.K[i] *= 4;
      cv::Mat bgr;
      cv::cvtColor(big, bgr, cv::COLOR_RGB2BGR);
      drawOnCamera(bgr, cam, s);
      cv::cvtColor(bgr, big, cv::COLOR_BGR2RGB);
      images[c].width = big.cols;
      images[c].height = big.rows;
      images[c].rgb.assign(big.data, big.data + big.total() * 3);
    }
    Scene scene;  // the labels in the ego frame, ego at the origin
    for (const auto& m : s.map) scene.map.push_back({m.cls, m.points, m.closed});
    for (const auto& g : s.agents) {
      Agent a;
      a.id = g.id;
      a.cls = g.cls;
      a.box = g.box;
      a.velocity = g.velocity;
      scene.agents.push_back(a);
    }
    scene.ego_box = egoBox(scene.ego.pose, scene.ego_geometry);
    Plan future;
    future.modes.push_back({s.ego_future, 1.0});
    const cv::Mat bev = drawBev(scene, &future);
    const std::string hud = shard.scenario + " seed " + std::to_string(shard.seed) +
                            " t=" + std::to_string(s.time).substr(0, 5) + " cmd " +
                            toString(s.command);
    VideoOptions vo;
    vo.camera_scale = 1;
    const cv::Mat frame = composeFrame(images, bev, hud, vo);
    const std::string path =
        out + "/" + shard.scenario + "__s" + std::to_string(shard.seed) + ".png";
    cv::imwrite(path, frame);
    spdlog::info("preview: {}", path);
    ++written;
  }
  return 0;
}

}  // namespace invd

namespace invd {

int cmdRender(const std::string& scenario, double at, int seed, int width, int height,
              const std::string& out) {
  ScenarioSpec spec;
  std::unique_ptr<RoadNetwork> net;
  try {
    validateResolution(width, height);
    spec = loadScenario(scenario);
    if (at < 0 || at > spec.duration)
      throw ConfigError(scenario + ": --at " + std::to_string(at) + " lies outside [0, duration]");
    net = std::make_unique<RoadNetwork>(RoadNetwork::load(spec.map_path));
    resolveAndCheck(spec, *net);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  const ExtractedMap map = extractMap(*net);
  const CameraRig rig = CameraRig::nuscenes(width, height);
  SceneRenderer renderer(renderConfigFor(spec, rig));
  renderer.setStaticMap(map.elements, map.drivable);
  ScenarioSpec until = spec;
  until.duration = std::max(0.1, at);
  const LoopConfig loop;
  bool done = false;
  fs::create_directories(out);
  const auto observe = [&](const TickView& v) {
    if (done || v.scene.time + 1e-9 < at) return;
    done = true;
    for (const CameraImage& im : renderer.render(v.scene, rig)) {
      cv::Mat rgb(im.height, im.width, CV_8UC3, const_cast<uint8_t*>(im.rgb.data())), bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      cv::imwrite(out + "/" + im.camera + ".png", bgr);
    }
    cv::imwrite(out + "/BEV.png", drawBev(v.scene, nullptr));
  };
  const RunContext ctx{until, *net, map, seed >= 0 ? seed : spec.seed, loop, true};
  if (at < 1e-9) {  // the scene before the first step (what a Simulator's reset() shows)
    RunRecord rec;
    LoopStepper start(ctx, true, rec);
    observe({start.scene(), nullptr, nullptr, 0.0, TickRecord{}});
  } else {
    SumoExpertPlanner expert;
    runClosedLoop(ctx, expert, observe);
  }
  if (!done) {
    spdlog::error("{}: the rollout ended before t = {}", scenario, at);
    return 1;
  }
  writeFileAtomically(out + "/rig.json", toJson(rig) + "\n");
  spdlog::info("render: six views, BEV.png and rig.json in {}", out);
  return 0;
}

}  // namespace invd
