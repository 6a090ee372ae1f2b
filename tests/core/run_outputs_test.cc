#include "airspace_sim/results/run_outputs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/policy/baseline_policies.h"
#include "airspace_sim/util/atomic_file.h"
#include "test_sectors.h"

namespace atc {
namespace {

namespace fs = std::filesystem;

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// A result set replaces the previous one as a whole: a rerun without tracks
// leaves no tracks.csv of the run before, and no staging directory (its own,
// or one that a killed writer left) remains.
TEST(RunOutputs, ASetReplacesTheWholePreviousSet) {
  auto sector = testing::shipped("B", 4);
  HoldPolicy policy;
  EpisodeConfig config;
  config.record_tracks = true;
  const std::vector<SimulationResult> with_tracks{run_simulation(sector, 1, 0, policy, config)};
  config.record_tracks = false;
  const std::vector<SimulationResult> without{run_simulation(sector, 1, 0, policy, config)};
  const fs::path dir = fs::path(::testing::TempDir()) / "run_outputs_set";
  fs::remove_all(dir);
  const RunDescription run{"test", "hold", "", "perfect", 1, 1};

  EXPECT_EQ(write_run_outputs(dir.string(), *sector, run, with_tracks),
            "simulations.csv, aircraft.csv, separation_violations.log, tracks.csv, summary.txt, summary.json");
  EXPECT_TRUE(fs::exists(dir / "tracks.csv"));
  fs::create_directory(dir / ".results.staging.999999999");  // no such pid: a killed writer's
  write_file_atomically((dir / ".results.staging.999999999" / "aircraft.csv").string(), "partial");
  EXPECT_EQ(write_run_outputs(dir.string(), *sector, run, without),
            "simulations.csv, aircraft.csv, separation_violations.log, summary.txt, summary.json");
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"simulations.csv", "aircraft.csv", "separation_violations.log",
                                                   "summary.txt", "summary.json"}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace atc
