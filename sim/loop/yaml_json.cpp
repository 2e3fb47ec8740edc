// loadYamlAsJson (config.h): any YAML file as JSON, for configs read by torch-free libraries.
#include <cmath>

#include "sim/loop/config.h"
#include "sim/loop/yaml_reader.h"

namespace invd {
namespace {

// YAML -> JSON with yaml-cpp's own scalar typing (YAML 1.2 core schema: true/false, ints incl.
// 0x.., floats incl. .inf/.nan, ~ and null as null; quoted scalars stay strings). Refuses keys
// given twice and numbers that are not finite, naming file:line: key.
nlohmann::json yamlToJson(const YAML::Node& n, const std::string& file, const std::string& key) {
  const std::string here = key.empty() ? "(top level)" : key;
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) failAt(file, kv.first, here, "keys must be plain names");
      const std::string k = kv.first.Scalar(), sub = key.empty() ? k : key + "." + k;
      if (j.contains(k)) failAt(file, kv.first, sub, "is given twice");
      j[k] = yamlToJson(kv.second, file, sub);
    }
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (size_t i = 0; i < n.size(); ++i)
      j.push_back(yamlToJson(n[i], file, here + "[" + std::to_string(i) + "]"));
    return j;
  }
  if (!n.IsScalar()) return nullptr;  // ~, null, empty
  const std::string s = n.Scalar();
  if (n.Tag() == "!") return s;  // quoted
  if (s == "true" || s == "false") return s == "true";
  long long i = 0;
  if (YAML::convert<long long>::decode(n, i)) return i;
  double d = 0;
  if (YAML::convert<double>::decode(n, d)) {
    if (!std::isfinite(d)) failAt(file, n, here, "must be a finite number, got " + s);
    return d;
  }
  return s;
}

}  // namespace

nlohmann::json loadYamlAsJson(const std::string& path) {
  return yamlToJson(parseYamlFile(path), path, "");
}

}  // namespace invd
