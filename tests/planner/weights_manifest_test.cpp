// planner/weights/manifest.json: every checkpoint kept in the repository is listed with the size
// and sha256 of the file, and every checkpoint the README's tables, its planner/weights/ paths
// and tools/demo name is one of them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "tools/suite/provenance.h"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = INVD_SOURCE_DIR;
const fs::path kWeights = kSource / "planner" / "weights";

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json manifest() { return nlohmann::json::parse(readText(kWeights / "manifest.json")); }

std::set<std::string> listedPaths() {
  std::set<std::string> paths;
  for (const auto& entry : manifest()) paths.insert(entry.at("path").get<std::string>());
  return paths;
}

// Checkpoint names (relative to planner/weights) that `file` cites: every `planner/weights/X.pt`
// and, in Markdown table rows, every `X.pt` written in backquotes.
std::set<std::string> citedCheckpoints(const fs::path& file) {
  static const std::regex prefixed(R"(planner/weights/([A-Za-z0-9_./-]+\.pt)\b)");
  static const std::regex quoted(R"(`([A-Za-z0-9_./-]+\.pt)`)");
  std::set<std::string> cited;
  std::istringstream lines(readText(file));
  for (std::string line; std::getline(lines, line);) {
    for (std::sregex_iterator m(line.begin(), line.end(), prefixed), end; m != end; ++m)
      cited.insert((*m)[1]);
    if (line.rfind("|", 0) != 0) continue;
    for (std::sregex_iterator m(line.begin(), line.end(), quoted), end; m != end; ++m) {
      const std::string name = (*m)[1];
      cited.insert(name.rfind("planner/weights/", 0) == 0 ? name.substr(16) : name);
    }
  }
  return cited;
}

}  // namespace

TEST(WeightsManifest, EveryListedCheckpointIsThereWithItsSizeAndHash) {
  const auto entries = manifest();
  ASSERT_FALSE(entries.empty());
  for (const auto& entry : entries) {
    const fs::path file = kWeights / entry.at("path").get<std::string>();
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    EXPECT_EQ(fs::file_size(file), entry.at("bytes").get<std::uintmax_t>()) << file;
    EXPECT_EQ(invd::sha256File(file.string()), entry.at("sha256").get<std::string>())
        << file << ": run tools/weights-manifest after replacing a checkpoint";
    for (const char* key : {"role", "data", "recipe"})
      EXPECT_FALSE(entry.at(key).get<std::string>().empty()) << file << " " << key;
    if (!entry.at("config").is_null()) {
      EXPECT_TRUE(fs::is_regular_file(kSource / entry.at("config").get<std::string>())) << file;
    }
    if (!entry.at("curve").is_null()) {
      EXPECT_TRUE(fs::is_regular_file(kWeights / entry.at("curve").get<std::string>())) << file;
    }
  }
}

TEST(WeightsManifest, EveryCheckpointInTheFolderIsListed) {
  const auto listed = listedPaths();
  for (const auto& f : fs::recursive_directory_iterator(kWeights)) {
    const std::string name = f.path().filename().string();
    if (f.path().extension() != ".pt" || name.find(".train.pt") != std::string::npos) continue;
    EXPECT_TRUE(listed.count(fs::relative(f.path(), kWeights).generic_string()))
        << f.path() << " is not in planner/weights/manifest.json";
  }
}

TEST(WeightsManifest, EveryCheckpointTheReadmeAndTheDemoNameIsListed) {
  const auto listed = listedPaths();
  std::set<std::string> cited;
  for (const char* file : {"README.md", "tools/demo"})
    for (const auto& name : citedCheckpoints(kSource / file)) cited.insert(name);
  EXPECT_TRUE(cited.count("invdriver.pt")) << "the README names the default checkpoint";
  for (const auto& name : cited) EXPECT_TRUE(listed.count(name)) << name;
}
