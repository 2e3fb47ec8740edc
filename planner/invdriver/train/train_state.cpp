#include "planner/invdriver/train/train_state.h"

#include <ATen/CPUGeneratorImpl.h>

#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "planner/invdriver/train/train.h"
#include "planner/invdriver/train/trainee.h"
#include "sim/world/atomic_file.h"

namespace invd {
using nlohmann::json;

namespace {

constexpr int kStateVersion = 1;

torch::Tensor rngState() {
  auto gen = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(gen.mutex());
  return gen.get_state();
}

void setRngState(const torch::Tensor& state) {
  auto gen = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(gen.mutex());
  gen.set_state(state);
}

json stateJson(const TrainRun& run, int step, double train_seconds) {
  const TrainOptions& o = run.opts;
  return json{{"version", kStateVersion},
              {"kind", run.trainee.kind()},
              {"step", step},
              {"steps", o.steps},
              {"seed", o.seed},
              {"batch_size", o.batch_size},
              {"train_samples", run.train_samples},
              {"epoch_size", run.epoch_size},
              {"lr", o.lr},
              {"stage1_steps", o.stage1_steps},
              {"train_seconds", train_seconds},
              {"config_path", o.config_path},
              {"init_from", o.init_from},
              {"prior_from", o.prior_from},
              {"config", run.trainee.config()}};
}

}  // namespace

void saveTrainState(const std::string& path, const TrainRun& run,
                    const torch::optim::Optimizer& optimizer, int step, double train_seconds) {
  replaceFileAtomically(path, [&](const std::string& p) {
    torch::serialize::OutputArchive top, m, opt;
    run.trainee.module().save(m);
    optimizer.save(opt);
    top.write("model", m);
    top.write("optimizer", opt);
    top.write("rng", rngState());
    top.write("state", c10::IValue(stateJson(run, step, train_seconds).dump()));
    top.save_to(p);
  });
}

std::string resumeTrainState(const std::string& path, const TrainRun& run,
                             torch::optim::Optimizer& optimizer, int* step, double* train_seconds) {
  const TrainOptions& o = run.opts;
  torch::serialize::InputArchive top, m, opt;
  top.load_from(path);
  c10::IValue v;
  top.read("state", v);
  const json st = json::parse(v.toStringRef());
  if (st.at("version") != kStateVersion || st.at("kind") != run.trainee.kind())
    return path + " is a " + st.value("kind", std::string("?")) +
           " state of another version or kind";
  const std::string why = run.trainee.incompatibility(st.at("config"));
  if (!why.empty()) return path + " was trained with another architecture:" + why;
  if (st.at("seed") != o.seed || st.at("batch_size") != o.batch_size ||
      st.at("train_samples") != run.train_samples ||
      st.value("epoch_size", run.train_samples) != run.epoch_size)
    return path + " was trained with another seed, batch size or training set (" + st.dump() +
           "); resuming would not continue the same run";
  if (st.at("steps") != o.steps)
    std::cerr << "train: warning: resuming a " << st.at("steps")
              << "-step run with steps = " << o.steps << " (the schedule changes)\n";
  top.read("model", m);
  run.trainee.module().load(m);
  top.read("optimizer", opt);
  optimizer.load(opt);
  top.read("rng", v);
  setRngState(v.toTensor());
  *step = st.at("step");
  *train_seconds = st.value("train_seconds", 0.0);
  return "";
}

}  // namespace invd
