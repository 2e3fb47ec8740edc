// invdrive dagger end to end on tiny recipes: with --dist two ranks on this machine meet through
// a FileStore, rank 0 collects, aggregates and scores, both fine-tune the round; a camera model
// fine-tunes on the aggregate's cached BEV features.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const std::string kInvdrive = std::string(INVD_BINARY_DIR) + "/tools/invdrive";
const std::string kSource = INVD_SOURCE_DIR;

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// DIR with a one-scenario suite of 4 s on the arterial map.
fs::path tinySuite(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "fine.yaml")
      << "name: fine\nmap: " << kSource << "/maps/arterial.net.xml\nduration: 4\n"
      << "ego: {route: [eb1], depart_pos: 20}\n";
  std::ofstream(dir / "suite.yaml") << "name: tiny\nscenarios: [fine.yaml]\nseeds: [0]\n";
  return dir;
}

TEST(DaggerCommand, TwoRanksFineTuneWhatRankZeroCollected) {
  const fs::path dir = tinySuite("invd_dagger_dist");
  ASSERT_EQ(sh(kInvdrive + " dataset " + (dir / "suite.yaml").string() + " --no-images --out " +
               (dir / "expert").string() + " > " + (dir / "expert.log").string() + " 2>&1"),
            0)
      << readText(dir / "expert.log");
  std::ofstream(dir / "dagger.yaml")
      << "model_config: " << kSource << "/planner/configs/cpu-gt.yaml\n"
      << "initial_weights: " << kSource << "/planner/weights/gt/invdriver-gt-bc.pt\n"
      << "expert_data: expert\ncollect_suite: suite.yaml\neval_suite: suite.yaml\n"
      << "steps: 3\nbatch: 2\nwarmup: 0\nworkers: 1\nthreads: 1\n";
  auto rank = [&](int r) {
    return "RANK=" + std::to_string(r) + " WORLD_SIZE=2 INVD_DIST_TIMEOUT=120 timeout 600 " +
           kInvdrive + " dagger --config " + (dir / "dagger.yaml").string() +
           " --rounds 1 --dist --dist-store " + (dir / "store").string() + " --out " +
           (dir / "out").string() + " > " + (dir / ("rank" + std::to_string(r) + ".log")).string() +
           " 2>&1; echo $? > " + (dir / ("rank" + std::to_string(r) + ".rc")).string();
  };
  ASSERT_EQ(sh("(" + rank(1) + ") & (" + rank(0) + "); wait"), 0);
  EXPECT_EQ(readText(dir / "rank0.rc"), "0\n") << readText(dir / "rank0.log");
  EXPECT_EQ(readText(dir / "rank1.rc"), "0\n") << readText(dir / "rank1.log");
  EXPECT_NE(readText(dir / "rank1.log").find("fine-tuning as rank 1 of 2"), std::string::npos)
      << readText(dir / "rank1.log");
  const fs::path round = dir / "out/round-0";
  ASSERT_TRUE(fs::exists(round / "invdriver.pt"));
  const auto trained = nlohmann::json::parse(readText(round / "trained.json"));
  EXPECT_EQ(trained["steps"], 3);
  const auto rows = nlohmann::json::parse(readText(dir / "out/dagger.json"));
  ASSERT_EQ(rows.size(), 2u);  // the initial weights and round 0, scored by rank 0
  EXPECT_TRUE(rows[1]["driving_score"].is_number());
  // Rank 1 alone has no rank 0 to follow: it fails with a message, not a hang.
  EXPECT_NE(sh("RANK=1 WORLD_SIZE=2 INVD_DIST_TIMEOUT=5 timeout 120 " + kInvdrive +
               " dagger --config " + (dir / "dagger.yaml").string() +
               " --rounds 1 --dist --dist-store " + (dir / "store2").string() + " --out " +
               (dir / "out").string() + " > " + (dir / "alone.log").string() + " 2>&1"),
            0);
  EXPECT_NE(readText(dir / "alone.log").find("rank 1 of 2"), std::string::npos)
      << readText(dir / "alone.log");
}

// bev_cache: the round caches its aggregate's features with the weights it starts from, trains
// on them, and deletes the cache once the round is trained.
TEST(DaggerCommand, CameraRoundsTrainOnTheAggregatesCachedFeatures) {
  const fs::path dir = tinySuite("invd_dagger_camera");
  ASSERT_EQ(sh(kInvdrive + " dataset " + (dir / "suite.yaml").string() + " --out " +
               (dir / "expert").string() + " > " + (dir / "expert.log").string() + " 2>&1"),
            0)
      << readText(dir / "expert.log");
  std::ofstream(dir / "dagger.yaml")
      << "model_config: " << kSource << "/planner/configs/camera.yaml\n"
      << "initial_weights: " << kSource << "/planner/weights/camera/decoders.pt\n"
      << "expert_data: expert\ncollect_suite: suite.yaml\neval_suite: suite.yaml\n"
      << "steps: 2\nbatch: 2\nwarmup: 0\nworkers: 1\nthreads: 1\nbev_cache: true\n";
  const std::string log = (dir / "dagger.log").string();
  ASSERT_EQ(sh("timeout 600 " + kInvdrive + " dagger --config " + (dir / "dagger.yaml").string() +
               " --rounds 1 --out " + (dir / "out").string() + " > " + log + " 2>&1"),
            0)
      << readText(log);
  const std::string text = readText(log);
  EXPECT_NE(text.find("caching the aggregate's BEV features"), std::string::npos) << text;
  EXPECT_NE(text.find("the BEV features come from"), std::string::npos) << text;
  const fs::path round = dir / "out/round-0";
  EXPECT_FALSE(fs::exists(round / "train.bevcache"));
  EXPECT_EQ(nlohmann::json::parse(readText(round / "trained.json"))["steps"], 2);
  const auto rows = nlohmann::json::parse(readText(dir / "out/dagger.json"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[1]["driving_score"].is_number());
  // A ground-truth model has no BEV features to cache: refused before anything runs.
  std::ofstream(dir / "gt.yaml") << "model_config: " << kSource << "/planner/configs/cpu-gt.yaml\n"
                                 << "initial_weights: " << kSource
                                 << "/planner/weights/gt/invdriver-gt-bc.pt\n"
                                 << "expert_data: expert\ncollect_suite: suite.yaml\n"
                                 << "eval_suite: suite.yaml\nbev_cache: true\n";
  EXPECT_EQ(sh(kInvdrive + " dagger --config " + (dir / "gt.yaml").string() + " --rounds 1 --out " +
               (dir / "gt-out").string() + " > " + log + " 2>&1"),
            2);
  EXPECT_NE(readText(log).find("bev_cache"), std::string::npos) << readText(log);
  EXPECT_FALSE(fs::exists(dir / "gt-out/initial"));
}

}  // namespace
