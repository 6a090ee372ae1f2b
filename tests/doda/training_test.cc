// Training is deterministic for a seed and a thread count; the shipped model
// loads and flies case A far better than holding speed.
#include <gtest/gtest.h>

#include <filesystem>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/policy/baseline_policies.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "doda/catalog/policy_catalog.h"
#include "doda/nn/model_file.h"
#include "doda/train/trainer.h"

namespace atc {
namespace {

namespace fs = std::filesystem;

nn::Parameters<float> train_briefly(std::uint64_t seed, int threads, const std::string& name) {
  train::TrainConfig c;
  c.seed = seed;
  c.threads = threads;
  c.episodes = 2;
  c.episodes_per_update = 1;
  c.ppo.minibatch = 256;
  c.ppo.epochs = 2;
  c.scenario = "A";
  c.out_dir = (fs::path(::testing::TempDir()) / name).string();
  fs::remove_all(c.out_dir);
  train::train(c);
  nn::Parameters<float> p = nn::load_model(c.out_dir + "/last.model").parameters;
  fs::remove_all(c.out_dir);
  return p;
}

TEST(Training, SameSeedAndThreadsGiveTheSameWeights) {
  const auto a = train_briefly(3, 2, "t_a");
  const auto b = train_briefly(3, 2, "t_b");
  EXPECT_EQ(a.flat(), b.flat());
  const auto c = train_briefly(4, 2, "t_c");
  EXPECT_NE(a.flat(), c.flat());
  EXPECT_NE(a.flat(), nn::glorot_init(3).flat());  // it did learn something
}

TEST(ShippedModel, LoadsAndBeatsHoldOnCaseA) {
  const nn::Model m = nn::load_model(nn::default_model_path());
  EXPECT_EQ(m.info.training_case, "case_a");
  PolicyOptions options;
  options.name = "baseline";
  const PolicyBundle bundle = make_policy(options);
  const auto learned = bundle.factory();
  HoldPolicy hold;
  auto sector = std::make_shared<const Sector>(load_scenario("A"));
  EpisodeConfig config;
  config.observation = bundle.observation;
  double learned_total = 0, hold_total = 0;
  const int sims = 12;
  for (int i = 0; i < sims; ++i) {  // seeds 500.. are outside training (1000000..)
    learned_total += run_simulation(sector, 500 + i, i, *learned, config).score;
    hold_total += run_simulation(sector, 500 + i, i, hold, config).score;
  }
  EXPECT_GT(learned_total / sims, 27.5);
  EXPECT_GT(learned_total / sims, hold_total / sims + 3.0);
}

}  // namespace
}  // namespace atc
