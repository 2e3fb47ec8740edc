// loadDaggerConfig (config.h): the `invdrive dagger` recipe YAML -> DaggerConfig, paths resolved
// against the file's folder.
#include <filesystem>

#include "sim/loop/config.h"
#include "sim/loop/yaml_reader.h"

namespace invd {
namespace fs = std::filesystem;

DaggerConfig loadDaggerConfig(const std::string& path) {
  const YAML::Node root = parseYamlFile(path);
  YamlReader r(root, path, "");
  DaggerConfig c;
  c.file = path;
  const fs::path dir = fs::path(path).parent_path();
  auto file = [&](const std::string& key, bool required, bool directory) {
    const std::string v = r.value<std::string>(key, "", required);
    if (v.empty()) return v;
    const std::string p = (dir / v).lexically_normal().string();
    if (directory ? !fs::is_directory(p) : !fs::is_regular_file(p))
      r.fail(r.get(key), key, "no such " + std::string(directory ? "folder" : "file") + ": " + p);
    return p;
  };
  c.model_config = file("model_config", true, false);
  c.initial_weights = file("initial_weights", true, false);
  c.expert_data = file("expert_data", false, true);
  c.validation_data = file("validation_data", false, true);
  c.collect_suite = file("collect_suite", true, false);
  c.eval_suite = file("eval_suite", true, false);
  c.teacher = r.value<std::string>("teacher", c.teacher);
  c.beta = r.number("beta", c.beta, 0, 1);
  c.beta_decay = r.number("beta_decay", c.beta_decay, 0, 1);
  c.perturb = r.number("perturb", c.perturb, 0, 1);
  c.steps = int(r.number("steps", c.steps, 1, 1e7));
  c.batch = int(r.number("batch", c.batch, 1, 256));
  c.lr = r.number("lr", c.lr, 1e-7, 1);
  c.warmup = int(r.number("warmup", c.warmup, 0, 1e6));
  c.workers = int(r.number("workers", c.workers, 1, 64));
  c.threads = int(r.number("threads", c.threads, 1, 64));
  c.oversample_turns = int(r.number("oversample_turns", c.oversample_turns, 1, 100));
  c.oversample_braking = int(r.number("oversample_braking", c.oversample_braking, 1, 100));
  c.oversample_stopping = int(r.number("oversample_stopping", c.oversample_stopping, 1, 100));
  c.bev_cache = r.value<bool>("bev_cache", c.bev_cache);
  r.finish();
  return c;
}

}  // namespace invd
