// Provenance: SHA-256 against the FIPS 180-4 examples, stamps that differ by key, and the
// warnings compare prints for two results files that ran different code or scenario files.
#include "tools/suite/provenance.h"

#include <gtest/gtest.h>

#include <fstream>

namespace invd {
namespace {

TEST(Provenance, Sha256MatchesTheStandardsExamples) {
  EXPECT_EQ(sha256(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  const std::string file = testing::TempDir() + "/provenance_abc.txt";
  std::ofstream(file) << "abc";
  EXPECT_EQ(sha256File(file), sha256("abc"));
  EXPECT_THROW(sha256File(testing::TempDir() + "/no/such/file"), std::runtime_error);
}

TEST(Provenance, AStampMatchesOnlyItself) {
  const std::string a = testing::TempDir() + "/prov_a.pt", b = testing::TempDir() + "/prov_b.pt";
  std::ofstream(a) << "weights A";
  std::ofstream(b) << "weights B";
  const auto pa = runProvenance("invdriver", a, ""), pb = runProvenance("invdriver", b, "");
  EXPECT_EQ(provenanceMismatch(pa, pa), "");
  EXPECT_EQ(provenanceMismatch(pa, pb), "weights_sha256 differs");
  EXPECT_EQ(provenanceMismatch(nullptr, pa), "no provenance");
  EXPECT_EQ(provenanceMismatch(runProvenance("idm", "", ""), pa), "planner differs");
  EXPECT_EQ(pa["version"], invdriveVersion());
  EXPECT_TRUE(pa["loop_config_sha256"].is_null());
}

TEST(Provenance, CompareWarnsAboutOtherCodeAndOtherScenarioFiles) {
  auto results = [](const std::string& version, const std::string& scenario_hash) {
    nlohmann::json p{
        {"version", version}, {"scenario_sha256", scenario_hash}, {"network_sha256", "n"}};
    return nlohmann::json{{"provenance", {{"version", version}}},
                          {"scenarios", {{{"name", "s1"}, {"provenance", p}}}}};
  };
  EXPECT_TRUE(provenanceWarnings(results("v1", "x"), results("v1", "x")).empty());
  const auto code = provenanceWarnings(results("v1", "x"), results("v2", "x"));
  ASSERT_EQ(code.size(), 1u);
  EXPECT_NE(code[0].find("different code"), std::string::npos);
  const auto files = provenanceWarnings(results("v1", "x"), results("v1", "y"));
  ASSERT_EQ(files.size(), 1u);
  EXPECT_NE(files[0].find("s1: the two sides ran different scenario files"), std::string::npos);
  const auto old = provenanceWarnings(nlohmann::json{{"scenarios", nlohmann::json::array()}},
                                      results("v1", "x"));
  ASSERT_EQ(old.size(), 1u);  // one line, not one per scenario
  EXPECT_NE(old[0].find("the first side carries no provenance"), std::string::npos);
}

}  // namespace
}  // namespace invd
