#include "sim/loop/yaml_reader.h"

#include <algorithm>
#include <filesystem>

namespace invd {
namespace fs = std::filesystem;

YAML::Node parseYamlFile(const std::string& path) {
  if (!fs::exists(path)) throw ConfigError(path + ": no such file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  }
}

void failAt(const std::string& file, const YAML::Node& at, const std::string& key,
            const std::string& what) {
  const auto m = at.Mark();
  throw ConfigError(file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
                    ": " + key + ": " + what);
}

YamlReader::YamlReader(const YAML::Node& node, std::string file, std::string prefix)
    : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
  if (!node.IsMap()) fail(node, prefix_.empty() ? "(top level)" : prefix_, "must be a mapping");
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar())
      fail(kv.first, prefix_.empty() ? "(key)" : prefix_, "keys must be plain names");
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) fail(kv.first, key(k), "is given twice");
  }
}

double YamlReader::number(const std::string& k, double fallback, double lo, double hi,
                          bool required) {
  const double v = value<double>(k, fallback, required);
  if (!(v >= lo && v <= hi))  // also refuses NaN
    fail(node_[k], key(k),
         "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
             std::to_string(v));
  return v;
}

void YamlReader::finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!used_.count(k)) fail(kv.first, key(k), "unknown key");
  }
}

bool isPlainName(const std::string& name) {
  const auto alnum = [](char ch) {
    return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9');
  };
  if (name.empty() || !alnum(name[0])) return false;
  return std::all_of(name.begin(), name.end(),
                     [&](char ch) { return alnum(ch) || ch == '.' || ch == '_' || ch == '-'; });
}

std::string plainName(YamlReader& r) {
  const std::string n = r.value<std::string>("name", "", true);
  if (!isPlainName(n))
    r.fail(r.get("name"), "name", "'" + n + "' must match [A-Za-z0-9][A-Za-z0-9._-]*");
  return n;
}

}  // namespace invd
