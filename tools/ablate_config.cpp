#include "tools/ablate_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "sim/loop/config.h"
#include "sim/loop/yaml_reader.h"

namespace invd {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const std::string& file, const YAML::Node& at, const std::string& key,
                       const std::string& what) {
  if (!at) throw ConfigError(file + ": " + key + ": " + what);  // a missing section
  const auto m = at.Mark();
  throw ConfigError(file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
                    ": " + key + ": " + what);
}

// One mapping: typed values by key, unknown keys refused at finish().
class Map {
 public:
  Map(const YAML::Node& n, std::string file, std::string prefix)
      : n_(n), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (n && !n.IsMap()) fail(file_, n, prefix_.empty() ? "(top level)" : prefix_, "not a mapping");
  }
  std::string key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }
  YAML::Node get(const std::string& k) {
    used_.insert(k);
    return n_ ? n_[k] : YAML::Node();
  }
  template <typename T>
  T value(const std::string& k, T fallback, bool required = false) {
    const YAML::Node v = get(k);
    if (!v) {
      if (required) fail(file_, n_, key(k), "is required");
      return fallback;
    }
    try {
      return v.as<T>();
    } catch (const YAML::Exception&) {
      fail(file_, v, key(k), "has the wrong type");
    }
  }
  double number(const std::string& k, double fallback, double lo, double hi) {
    const double v = value<double>(k, fallback);
    if (!(v >= lo && v <= hi))
      fail(file_, get(k), key(k),
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  // A path relative to the file's folder; "" stays "". Data folders (`must_exist` false) may
  // be made after the file is written; cmdAblate checks them before it runs.
  std::string path(const std::string& k, bool required, bool directory, bool must_exist = true) {
    return resolve(k, value<std::string>(k, "", required), directory, must_exist);
  }
  // A list of existing files, each relative to the file's folder.
  std::vector<std::string> files(const std::string& k) {
    std::vector<std::string> out;
    for (const std::string& v : value<std::vector<std::string>>(k, {}))
      out.push_back(resolve(k, v, false, true));
    return out;
  }
  std::string resolve(const std::string& k, const std::string& v, bool directory, bool must_exist) {
    if (v.empty()) return v;
    const std::string p =
        fs::absolute(fs::path(file_).parent_path() / v).lexically_normal().string();
    if (must_exist && (directory ? !fs::is_directory(p) : !fs::is_regular_file(p)))
      fail(file_, get(k), key(k),
           std::string("no such ") + (directory ? "folder" : "file") + ": " + p);
    return p;
  }
  void finish() const {
    if (!n_) return;
    for (const auto& kv : n_)
      if (!used_.count(kv.first.Scalar()))
        fail(file_, kv.first, key(kv.first.Scalar()), "unknown key");
  }

 private:
  YAML::Node n_;
  std::string file_, prefix_;
  std::set<std::string> used_;
};

nlohmann::json scalarJson(const YAML::Node& n) {
  const std::string s = n.Scalar();
  if (n.Tag() == "!") return s;  // quoted
  if (s == "true" || s == "false") return s == "true";
  try {
    size_t used = 0;
    const long long i = std::stoll(s, &used);
    if (used == s.size()) return i;
    const double d = std::stod(s, &used);
    if (used == s.size()) return d;
  } catch (const std::exception&) {
  }
  return s;
}

nlohmann::json toJsonNode(const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : n) j[kv.first.Scalar()] = toJsonNode(kv.second);
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& v : n) j.push_back(toJsonNode(v));
    return j;
  }
  return n.IsScalar() ? scalarJson(n) : nlohmann::json();
}

}  // namespace

AblationConfig loadAblation(const std::string& path) {
  if (!fs::is_regular_file(path)) throw ConfigError(path + ": no such file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  AblationConfig c;
  c.file = path;
  Map top(root, path, "");
  c.name = top.value<std::string>("name", c.name);
  const YAML::Node rows = top.get("rows");
  if (!rows || !rows.IsSequence() || rows.size() < 2)
    fail(path, rows ? rows : root, "rows", "needs a list of at least two rows");
  std::set<std::string> names;
  for (size_t i = 0; i < rows.size(); ++i) {
    Map r(rows[i], path, "rows[" + std::to_string(i) + "]");
    AblationRow row;
    row.name = r.value<std::string>("name", "", true);
    if (!isPlainName(row.name))
      fail(path, r.get("name"), r.key("name"), "must match [A-Za-z0-9][A-Za-z0-9._-]*");
    if (!names.insert(row.name).second)
      fail(path, r.get("name"), r.key("name"), row.name + " is given twice");
    row.label = r.value<std::string>("label", row.name);
    row.config = r.path("config", true, false);
    r.finish();
    c.rows.push_back(row);
  }
  c.full = top.value<std::string>("full", c.rows.back().name);
  if (!names.count(c.full)) fail(path, top.get("full"), "full", c.full + " is not a row");
  c.seeds = top.value<std::vector<int>>("seeds", c.seeds);
  if (c.seeds.empty()) fail(path, top.get("seeds"), "seeds", "needs at least one seed");
  for (size_t i = 0; i < c.seeds.size(); ++i)
    if (c.seeds[i] < 0 || std::count(c.seeds.begin(), c.seeds.begin() + long(i), c.seeds[i]))
      fail(path, top.get("seeds"), "seeds", "seeds must be distinct and >= 0");

  Map rec(top.get("recipe"), path, "recipe");
  AblationRecipe& t = c.recipe;
  t.data = rec.path("data", true, true, false);
  t.validation = rec.path("validation", false, true, false);
  t.init = rec.path("init", false, false);
  t.prior_from = rec.path("prior_from", false, false);
  t.init_parts = rec.files("init_parts");
  if (!t.init.empty() && !t.init_parts.empty())
    fail(path, rec.get("init_parts"), "recipe.init_parts", "give init or init_parts, not both");
  t.bev_cache = rec.path("bev_cache", false, false, false);  // may be written after the file
  t.cache_weights = rec.path("cache_weights", false, false);
  if (!t.cache_weights.empty() && t.bev_cache.empty())
    fail(path, rec.get("cache_weights"), "recipe.cache_weights", "needs recipe.bev_cache");
  if (t.cache_weights.empty() && !t.bev_cache.empty() && !t.init_parts.empty())
    t.cache_weights = t.init_parts.front();
  t.steps = int(rec.number("steps", t.steps, 1, 1e7));
  t.batch = int(rec.number("batch", t.batch, 1, 256));
  t.warmup = int(rec.number("warmup", t.warmup, 0, 1e7));
  t.stage1_steps = int(rec.number("stage1_steps", t.stage1_steps, 0, 1e7));
  t.eval_every = int(rec.number("eval_every", t.eval_every, 0, 1e7));
  t.threads = int(rec.number("threads", t.threads, 1, 64));
  t.oversample_turns = int(rec.number("oversample_turns", t.oversample_turns, 1, 100));
  t.oversample_braking = int(rec.number("oversample_braking", t.oversample_braking, 1, 100));
  t.oversample_stopping = int(rec.number("oversample_stopping", t.oversample_stopping, 1, 100));
  t.lr = rec.number("lr", t.lr, 1e-9, 1);
  t.checkpoint_minutes = rec.number("checkpoint_minutes", t.checkpoint_minutes, 0.01, 1e4);
  const YAML::Node ov = rec.get("overrides");
  if (ov && !ov.IsNull()) {
    if (!ov.IsMap()) fail(path, ov, "recipe.overrides", "must be a mapping of model config keys");
    t.overrides = toJsonNode(ov);
  }
  rec.finish();

  Map ol(top.get("open_loop"), path, "open_loop");
  c.open_loop.data = ol.path("data", true, true, false);
  c.open_loop.max_samples = int(ol.number("max_samples", c.open_loop.max_samples, -1, 1e9));
  c.open_loop.threads = int(ol.number("threads", c.open_loop.threads, 1, 64));
  ol.finish();

  Map cl(top.get("closed_loop"), path, "closed_loop");
  AblationClosedLoop& k = c.closed_loop;
  k.suite = cl.path("suite", true, false);
  k.loop_config = cl.path("loop_config", false, false);
  k.workers = int(cl.number("workers", k.workers, 1, 64));
  k.threads = int(cl.number("threads", k.threads, 1, 64));
  k.width = int(cl.number("width", k.width, 16, 4096));
  k.height = int(cl.number("height", k.height, 16, 4096));
  k.min_seeds = int(cl.number("min_seeds", k.min_seeds, 1, 1000));
  cl.finish();

  Map bs(top.get("bootstrap"), path, "bootstrap");
  c.bootstrap.resamples = int(bs.number("resamples", c.bootstrap.resamples, 1, 1e7));
  c.bootstrap.seed = bs.value<long long>("seed", c.bootstrap.seed);
  c.bootstrap.confidence = bs.number("confidence", c.bootstrap.confidence, 0.5, 0.999);
  bs.finish();
  top.finish();
  return c;
}

nlohmann::json toJson(const AblationConfig& c) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : c.rows)
    rows.push_back({{"name", r.name}, {"label", r.label}, {"config", r.config}});
  const AblationRecipe& t = c.recipe;
  return {{"file", c.file},
          {"name", c.name},
          {"rows", rows},
          {"full", c.full},
          {"seeds", c.seeds},
          {"recipe",
           {{"data", t.data},
            {"validation", t.validation},
            {"init", t.init},
            {"prior_from", t.prior_from},
            {"init_parts", t.init_parts},
            {"bev_cache", t.bev_cache},
            {"cache_weights", t.cache_weights},
            {"steps", t.steps},
            {"batch", t.batch},
            {"warmup", t.warmup},
            {"stage1_steps", t.stage1_steps},
            {"eval_every", t.eval_every},
            {"threads", t.threads},
            {"oversample_turns", t.oversample_turns},
            {"oversample_braking", t.oversample_braking},
            {"oversample_stopping", t.oversample_stopping},
            {"lr", t.lr},
            {"checkpoint_minutes", t.checkpoint_minutes},
            {"overrides", t.overrides}}},
          {"open_loop",
           {{"data", c.open_loop.data},
            {"max_samples", c.open_loop.max_samples},
            {"threads", c.open_loop.threads}}},
          {"closed_loop",
           {{"suite", c.closed_loop.suite},
            {"loop_config", c.closed_loop.loop_config},
            {"workers", c.closed_loop.workers},
            {"threads", c.closed_loop.threads},
            {"width", c.closed_loop.width},
            {"height", c.closed_loop.height},
            {"min_seeds", c.closed_loop.min_seeds}}},
          {"bootstrap",
           {{"resamples", c.bootstrap.resamples},
            {"seed", c.bootstrap.seed},
            {"confidence", c.bootstrap.confidence}}}};
}

}  // namespace invd
