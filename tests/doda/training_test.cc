// Training is deterministic for a seed and a thread count; the shipped model
// loads and flies case A far better than holding speed.
#include <gtest/gtest.h>

#include <filesystem>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/policy/baseline_policies.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "doda/catalog/policy_catalog.h"
#include "doda/nn/model_file.h"
#include "airspace_sim/util/atomic_file.h"
#include "doda/train/checkpoint.h"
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

train::TrainConfig tiny_config(const std::string& name) {
  train::TrainConfig c;
  c.seed = 5;
  c.episodes = 4;
  c.episodes_per_update = 1;
  c.rolling_window = 2;
  c.checkpoint_every = 1;
  c.ppo.minibatch = 128;
  c.ppo.epochs = 1;
  c.out_dir = (fs::path(::testing::TempDir()) / name).string();
  fs::remove_all(c.out_dir);
  return c;
}

TEST(Training, StoppedAndResumedEqualsUninterrupted) {
  const train::TrainConfig whole = tiny_config("t_whole");
  train::train(whole);

  train::TrainConfig part = tiny_config("t_part");
  int updates = 0;
  const train::TrainResult stopped = train::train(part, [&](const train::TrainProgress&) { ++updates; },
                                                  [&] { return updates >= 1; });  // stop after update 2
  EXPECT_EQ(stopped.episodes, 2);
  // A second start without --resume is refused rather than overwriting.
  EXPECT_THROW(train::train(part), std::invalid_argument);
  part.resume = true;
  const train::TrainResult resumed = train::train(part);
  EXPECT_EQ(resumed.episodes, 4);

  for (const char* f : {"learning_curve.csv", "train_config.json"})
    EXPECT_EQ(read_file(whole.out_dir + "/" + f), read_file(part.out_dir + "/" + f)) << f;
  for (const char* f : {"last.model", "best.model"})
    EXPECT_EQ(nn::load_model(whole.out_dir + "/" + f).parameters.flat(),
              nn::load_model(part.out_dir + "/" + f).parameters.flat())
        << f;

  // Another configuration cannot continue the run.
  train::TrainConfig other = part;
  other.ppo.epochs = 2;
  try {
    train::train(other);
    ADD_FAILURE() << "resumed under another configuration";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ppo"), std::string::npos) << e.what();
  }
  fs::remove_all(whole.out_dir);
  fs::remove_all(part.out_dir);
}

TEST(TrainCheckpoint, RefusesACorruptedFile) {
  const train::TrainConfig c = tiny_config("t_corrupt");
  train::train(c);
  const std::string path = c.out_dir + "/" + train::kCheckpointFile;
  std::string bytes = read_file(path);
  bytes[bytes.size() / 2] ^= 0x40;
  write_file_atomically(path, bytes);
  EXPECT_THROW(train::load_checkpoint(path), std::runtime_error);
  write_file_atomically(path, bytes.substr(0, 100));
  EXPECT_THROW(train::load_checkpoint(path), std::runtime_error);
  fs::remove_all(c.out_dir);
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
