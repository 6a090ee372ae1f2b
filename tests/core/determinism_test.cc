#include <gtest/gtest.h>

#include <filesystem>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/policy/baseline_policies.h"
#include "airspace_sim/results/run_outputs.h"
#include "airspace_sim/util/atomic_file.h"
#include "test_sectors.h"

namespace atc {
namespace {

namespace fs = std::filesystem;

std::vector<SimulationResult> fly(const std::shared_ptr<const Sector>& sector, Policy& policy, std::uint64_t seed) {
  std::vector<SimulationResult> out;
  EpisodeConfig config;
  config.record_tracks = true;
  for (int i = 0; i < 4; ++i) out.push_back(run_simulation(sector, seed + static_cast<std::uint64_t>(i), i, policy, config));
  return out;
}

std::map<std::string, std::string> write(const std::shared_ptr<const Sector>& sector,
                                         const std::vector<SimulationResult>& results, const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  write_run_outputs(dir.string(), *sector, RunDescription{"test", "random", "", "perfect", 1, 4}, results);
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files[e.path().filename().string()] = read_file(e.path().string());
  fs::remove_all(dir);
  return files;
}

// The same seed gives byte-identical output files, another seed different ones.
TEST(Determinism, SameSeedGivesByteIdenticalOutputs) {
  auto sector = testing::shipped("C");
  RandomPolicy p1, p2;
  const auto first = write(sector, fly(sector, p1, 1), "a");
  const auto second = write(sector, fly(sector, p2, 1), "b");
  ASSERT_EQ(first.size(), 6u);  // incl. tracks.csv
  EXPECT_EQ(first, second);
  MvpPolicy p3;
  const auto other = write(sector, fly(sector, p3, 2), "c");
  EXPECT_NE(first.at("simulations.csv"), other.at("simulations.csv"));
  EXPECT_NE(first.at("tracks.csv"), other.at("tracks.csv"));
}

TEST(Determinism, ResultsDoNotDependOnTheOrderSimulationsRun) {
  auto sector = testing::shipped("B");
  RandomPolicy p;
  const EpisodeConfig config;
  const SimulationResult late = [&] {
    run_simulation(sector, 5, 0, p, config);  // something else first
    return run_simulation(sector, 9, 1, p, config);
  }();
  RandomPolicy q;
  const SimulationResult alone = run_simulation(sector, 9, 1, q, config);
  EXPECT_EQ(late.score, alone.score);
  EXPECT_EQ(late.speed_changes, alone.speed_changes);
  EXPECT_EQ(late.end_t_s, alone.end_t_s);
}

}  // namespace
}  // namespace atc
