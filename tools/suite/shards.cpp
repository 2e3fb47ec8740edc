#include "tools/suite/shards.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <numeric>

#include "sim/loop/config.h"

namespace invd {

ShardSpec parseShard(const std::string& text) {
  // I/N, each 1-5 decimal digits.
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 5 &&
           std::all_of(t.begin(), t.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  };
  const size_t slash = text.find('/');
  const std::string index = text.substr(0, slash);
  const std::string count = slash == std::string::npos ? "" : text.substr(slash + 1);
  if (!digits(index) || !digits(count))
    throw ConfigError("--shard: '" + text + "' must be I/N, e.g. 0/4");
  ShardSpec s{std::stoi(index), std::stoi(count)};
  if (s.count < 1 || s.count > 10000 || s.index >= s.count)
    throw ConfigError("--shard: '" + text + "' needs 0 <= I < N <= 10000");
  return s;
}

std::vector<size_t> shardJobs(const std::vector<SuiteJob>& jobs, const ShardSpec& s) {
  std::vector<size_t> order(jobs.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return jobs[a].duration > jobs[b].duration; });
  std::vector<double> load(size_t(s.count), 0.0);
  std::vector<size_t> mine;
  for (size_t j : order) {
    const size_t bin = size_t(std::min_element(load.begin(), load.end()) - load.begin());
    load[bin] += jobs[j].duration;
    if (int(bin) == s.index) mine.push_back(j);
  }
  std::sort(mine.begin(), mine.end());
  return mine;
}

nlohmann::json shardManifest(const std::string& suite, const ShardSpec& s,
                             const std::vector<SuiteJob>& all_jobs,
                             const nlohmann::json& provenance) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& j : all_jobs) runs.push_back({{"name", j.name}, {"seed", j.seed}});
  return {{"suite", suite},
          {"shard", std::to_string(s.index) + "/" + std::to_string(s.count)},
          {"runs", runs},
          {"provenance", provenance}};
}

namespace {

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": no such file (not a shard output folder?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw ConfigError(path + ": not JSON: " + e.what());
  }
}

std::string runName(const nlohmann::json& r) {
  return r.value("name", std::string("?")) + " (seed " + std::to_string(r.value("seed", -1)) + ")";
}

}  // namespace

MergedShards mergeShards(const std::vector<std::string>& dirs, const std::string& results_file,
                         const std::string& list_key) {
  if (dirs.empty()) throw ConfigError("merge: no shard folders given");
  MergedShards merged;
  nlohmann::json first;
  std::map<std::string, std::pair<nlohmann::json, std::string>> found;  // run -> result, folder
  std::vector<std::string> duplicated;
  for (const auto& dir : dirs) {
    const nlohmann::json manifest = readJson(dir + "/shard.json");
    const nlohmann::json results = readJson(dir + "/" + results_file);
    if (first.is_null()) {
      first = manifest;
      merged.first = results;
    }
    for (const char* key : {"suite", "runs"})
      if (manifest.value(key, nlohmann::json()) != first.value(key, nlohmann::json()))
        throw ConfigError(dir + ": a shard of another suite (its " + key + " differ from " +
                          dirs.front() + "'s)");
    const auto pa = manifest.value("provenance", nlohmann::json::object());
    const auto pb = first.value("provenance", nlohmann::json::object());
    for (const char* key : {"planner", "weights_sha256", "loop_config_sha256", "version"})
      if (pa.value(key, nlohmann::json()) != pb.value(key, nlohmann::json()))
        throw ConfigError(dir + ": its " + key + " differs from " + dirs.front() + "'s (" +
                          pa.value(key, nlohmann::json()).dump() + " vs " +
                          pb.value(key, nlohmann::json()).dump() + ")");
    if (!results.contains(list_key) || !results[list_key].is_array())
      throw ConfigError(dir + "/" + results_file + ": no " + list_key + " list");
    for (const auto& r : results.at(list_key)) {
      const std::string name = runName(r);
      if (found.count(name))
        duplicated.push_back(name + " in " + found[name].second + " and " + dir);
      else
        found[name] = {r, dir};
    }
  }
  std::vector<std::string> missing;
  for (const auto& run : first.at("runs")) {
    const std::string name = runName(run);
    const auto it = found.find(name);
    if (it == found.end())
      missing.push_back(name);
    else
      merged.runs.push_back(it->second.first);
  }
  if (!missing.empty() || !duplicated.empty()) {
    std::string msg = "merge: ";
    if (!missing.empty()) {
      msg += std::to_string(missing.size()) + " missing run(s):";
      for (const auto& m : missing) msg += " " + m + ";";
    }
    if (!duplicated.empty()) {
      msg += (missing.empty() ? "" : " ") + std::to_string(duplicated.size()) + " duplicated:";
      for (const auto& d : duplicated) msg += " " + d + ";";
    }
    throw ConfigError(msg);
  }
  return merged;
}

}  // namespace invd
