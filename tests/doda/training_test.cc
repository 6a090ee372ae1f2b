// Training is deterministic for a seed and a thread count; the shipped model
// loads and flies case A far better than holding speed; PPO learns a tiny
// fixed problem.
#include <gtest/gtest.h>

#include <filesystem>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/policy/baseline_policies.h"
#include "airspace_sim/random/counter_rng.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "doda/catalog/policy_catalog.h"
#include "doda/nn/model_file.h"
#include "doda/nn/network.h"
#include "airspace_sim/util/atomic_file.h"
#include "doda/train/checkpoint.h"
#include "doda/train/ppo.h"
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

// What the network says on a fixed batch, dropout off: the mean probability
// of the better action in each of the two groups of states (below) and the
// mean Huber value loss.
struct BatchView {
  double better_prob[2] = {0.0, 0.0};
  double value_loss = 0.0;
};

// PPO on a tiny fixed problem learns what it is told. 24 states (0-2
// intruders, random features) in two groups: ownship feature 0 is 0.1 in
// the even ones, where speeding up has advantage +1 and the other actions
// -0.5, and 0.9 in the odd ones, where slowing down has +1; the return is
// +0.5 and -0.5 in the two groups. Each state has a transition for every
// action. Ten rounds of the real ppo_update (default settings: Adam 1e-4,
// 8 epochs, dropout 0.2, entropy 0.01, value 0.01; one minibatch), each
// taking log-probabilities and values under the current weights (a new
// rollout of the same situations).
TEST(Training, PpoRaisesTheBetterActionsProbabilityAndFitsTheValues) {
  CounterRng rng(21, RngPurpose::kTraining, 99);
  std::vector<Observation> states;
  std::vector<Action> better;
  std::vector<float> target;
  for (int i = 0; i < 24; ++i) {
    Observation o;
    for (int f = 0; f < kOwnshipFeatures; ++f) o.ownship(f) = static_cast<float>(rng.uniform01());
    const bool fast = i % 2 == 0;
    o.ownship(0) = fast ? 0.1f : 0.9f;
    o.intruders.resize(kIntruderFeatures, i % 3);
    for (Eigen::Index f = 0; f < o.intruders.size(); ++f) o.intruders.data()[f] = static_cast<float>(rng.uniform01());
    states.push_back(o);
    better.push_back(fast ? Action::kSpeedUp : Action::kSlowDown);
    target.push_back(fast ? 0.5f : -0.5f);
  }
  nn::StateBatch<float> batch;
  for (const Observation& o : states) batch.push_back(o);

  nn::Parameters<float> params = nn::glorot_init(3);
  train::PpoConfig cfg;
  cfg.minibatch = 72;  // all 24 x 3 transitions
  train::Adam adam(params.flat().size(), cfg.adam);

  nn::ForwardCache<float> cache;
  const auto view = [&] {
    nn::forward(params, batch, nullptr, nullptr, cache);
    BatchView v;
    for (int j = 0; j < batch.size(); ++j) {
      const auto sj = static_cast<std::size_t>(j);
      v.better_prob[j % 2] += cache.probs(index_of(better[sj]), j) / 12.0;
      const double err = std::abs(cache.value(0, j) - target[sj]);  // Huber, delta 1
      v.value_loss += (err <= 1.0 ? 0.5 * err * err : err - 0.5) / 24.0;
    }
    return v;
  };
  const BatchView before = view();
  for (int round = 0; round < 10; ++round) {
    nn::forward(params, batch, nullptr, nullptr, cache);  // the "rollout" policy, dropout off
    std::vector<train::Transition> transitions;
    for (int j = 0; j < batch.size(); ++j) {
      const auto sj = static_cast<std::size_t>(j);
      const auto l = cache.logits.col(j);
      const float m = l.maxCoeff();
      for (int a = 0; a < kActionCount; ++a) {
        train::Transition t;
        t.observation = states[sj];
        t.action = action_at(a);
        t.log_prob = l(a) - m - std::log((l.array() - m).exp().sum());  // log-softmax, as the rollout records it
        t.value = cache.value(0, j);
        t.advantage = t.action == better[sj] ? 1.0f : -0.5f;
        t.return_ = target[sj];
        transitions.push_back(std::move(t));
      }
    }
    train::ppo_update(cfg, transitions, params, adam, 5, round, 1);
  }
  const BatchView after = view();
  // Untrained: the policy is near uniform (1/3 each) and the value near 0,
  // so the loss is near 0.5 * 0.5^2 = 0.125.
  for (int g = 0; g < 2; ++g) EXPECT_NEAR(before.better_prob[g], 1.0 / 3.0, 0.1) << "group " << g;
  EXPECT_NEAR(before.value_loss, 0.125, 0.03);
  // Trained: each group's better action clearly up (measured 0.35 -> 0.61
  // and 0.30 -> 0.76 with these seeds), the value loss down by a third at
  // least (measured 0.130 -> 0.064).
  for (int g = 0; g < 2; ++g) {
    EXPECT_GT(after.better_prob[g], before.better_prob[g] + 0.15)
        << "group " << g << ": " << before.better_prob[g] << " -> " << after.better_prob[g];
  }
  EXPECT_LT(after.value_loss, 2.0 / 3.0 * before.value_loss) << before.value_loss << " -> " << after.value_loss;
}
}  // namespace
}  // namespace atc
