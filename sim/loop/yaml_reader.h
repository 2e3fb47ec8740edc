// What the config loaders (config.h) share: parsing a YAML file and reading one mapping with
// range checks, refusing unknown and repeated keys; every error names file:line:column: key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

#include "sim/loop/config.h"

namespace invd {

// The file's YAML; ConfigError if it is missing or malformed.
YAML::Node parseYamlFile(const std::string& path);

// Throws ConfigError "file:line:column: key: what" at the node's position.
[[noreturn]] void failAt(const std::string& file, const YAML::Node& at, const std::string& key,
                         const std::string& what);

// Reads one YAML mapping, remembering which keys were used so unknown ones can be refused.
class YamlReader {
 public:
  // prefix: the mapping's own key path ("" at the top level), put before every key named.
  YamlReader(const YAML::Node& node, std::string file, std::string prefix);
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const {
    failAt(file_, at, key, what);
  }
  std::string key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }
  bool has(const std::string& k) {
    used_.insert(k);
    return bool(node_[k]);
  }
  YAML::Node get(const std::string& k) {
    used_.insert(k);
    return node_[k];
  }
  template <typename T>
  T value(const std::string& k, const T& fallback, bool required = false) {
    const YAML::Node n = get(k);
    if (!n) {
      if (required) fail(node_, key(k), "is required");
      return fallback;
    }
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, key(k), "has the wrong type");
    }
  }
  // A number in [lo, hi] (NaN refused).
  double number(const std::string& k, double fallback, double lo, double hi, bool required = false);
  // Refuses every key of the mapping that was not read.
  void finish() const;
  const std::string& file() const { return file_; }

 private:
  YAML::Node node_;
  std::string file_, prefix_;
  std::set<std::string> used_;
};

// Whether `name` is one plain path component: [A-Za-z0-9][A-Za-z0-9._-]*.
bool isPlainName(const std::string& name);

// A scenario's or suite's `name`: it names files and folders under --out, so it is one plain
// path component, [A-Za-z0-9][A-Za-z0-9._-]* (required).
std::string plainName(YamlReader& r);

}  // namespace invd
