#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "airspace_sim/random/counter_rng.h"
#include "doda/nn/dropout.h"
#include "doda/nn/model_file.h"
#include "doda/voting/doda_policy.h"
#include "doda/voting/state_augmentation.h"
#include "doda/voting/vote.h"
#include "../core/test_sectors.h"

namespace atc::doda {
namespace {

TEST(Vote, MajorityWins) {
  EXPECT_EQ(majority_vote({3, 1, 1}, {0, 0, 0}), Action::kSlowDown);
  EXPECT_EQ(majority_vote({0, 1, 4}, {0, 0, 0}), Action::kSpeedUp);
  EXPECT_EQ(majority_vote({1, 3, 1}, {0, 0, 0}), Action::kHold);
}

TEST(Vote, TiesGoToTheLargerProbabilityMassThenHold) {
  EXPECT_EQ(majority_vote({2, 1, 2}, {1.1f, 0.8f, 3.1f}), Action::kSpeedUp);
  EXPECT_EQ(majority_vote({2, 1, 2}, {3.1f, 0.8f, 1.1f}), Action::kSlowDown);
  EXPECT_EQ(majority_vote({2, 2, 1}, {1.0f, 1.0f, 3.0f}), Action::kHold);      // dead heat: hold
  EXPECT_EQ(majority_vote({2, 0, 2}, {1.0f, 3.0f, 1.0f}), Action::kSlowDown);  // hold not tied: slow before speed
}

TEST(Vote, DrawFollowsTheShares) {
  const Shares p{0.2f, 0.5f, 0.3f};
  EXPECT_EQ(draw(p, 0.0), Action::kSlowDown);
  EXPECT_EQ(draw(p, 0.19), Action::kSlowDown);
  EXPECT_EQ(draw(p, 0.21), Action::kHold);
  EXPECT_EQ(draw(p, 0.69), Action::kHold);
  EXPECT_EQ(draw(p, 0.71), Action::kSpeedUp);
  EXPECT_EQ(draw(p, 0.9999999), Action::kSpeedUp);
  EXPECT_EQ(draw({0.5f, 0.5f, 0.0f}, 0.9999999), Action::kHold);  // never a zero-share action
  EXPECT_EQ(shares_of({1, 3, 1}), (Shares{0.2f, 0.6f, 0.2f}));
}

Observation sample_observation(int intruders) {
  Observation o;
  o.ownship << 0.0f, 1.0f, 0.5f, 0.05f, 0.97f;  // edges and interior
  o.intruders.resize(kIntruderFeatures, intruders);
  CounterRng rng(1, RngPurpose::kTraining, 99);
  for (Eigen::Index i = 0; i < o.intruders.size(); ++i) o.intruders.data()[i] = static_cast<float>(rng.uniform01());
  o.intruder_ids.resize(static_cast<std::size_t>(intruders));
  return o;
}

TEST(StateAugmentation, NoiseIsBoundedClippedAndUniform) {
  const Observation obs = sample_observation(4);
  CounterRng rng(3, RngPurpose::kDodaNoise, 1, 1);
  nn::StateBatch<float> batch;
  const double a = 0.1;
  double sum = 0, ss = 0;
  long interior = 0, at_zero = 0;
  for (int rep = 0; rep < 2000; ++rep) {
    make_disturbed_states(obs, 5, a, rng, batch);
    for (int j = 0; j < 5; ++j) {
      for (int f = 0; f < kOwnshipFeatures; ++f) {
        const float v = batch.own(f, j), x = obs.ownship(f);
        ASSERT_GE(v, 0.0f);
        ASSERT_LE(v, 1.0f);
        ASSERT_LE(std::abs(v - x), a + 1e-6);
        if (x == 0.0f) at_zero += v == 0.0f;  // half the draws clip to 0
        if (f == 2) {  // 0.5: never clipped
          sum += v - x;
          ss += (v - x) * (v - x);
          ++interior;
        }
      }
      for (int i = 0; i < 4; ++i) {
        for (int f = 0; f < kIntruderFeatures; ++f) {
          const float v = batch.intruders(f, j * 4 + i);
          ASSERT_GE(v, 0.0f);
          ASSERT_LE(v, 1.0f);
          ASSERT_LE(std::abs(v - obs.intruders(f, i)), a + 1e-6);
        }
      }
    }
  }
  EXPECT_NEAR(sum / interior, 0.0, 4 * a / std::sqrt(3.0 * interior));
  EXPECT_NEAR(ss / interior, a * a / 3.0, 0.05 * a * a / 3.0);  // variance of U(-a, a)
  EXPECT_NEAR(static_cast<double>(at_zero) / 10000.0, 0.5, 0.03);
  make_disturbed_states(obs, 3, 0.0, rng, batch);  // a = 0: exact copies
  for (int j = 0; j < 3; ++j) EXPECT_EQ(batch.own.col(j), obs.ownship);
}

TEST(Dropout, ShareOfZerosIsPAndKeptUnitsAreScaled) {
  for (double p : {0.2, 0.5}) {
    CounterRng rng(7, RngPurpose::kDodaDropout, 1, 2);
    nn::Matrix<float> mask(256, 400);
    nn::fill_dropout_mask(rng, p, mask);
    const long zeros = (mask.array() == 0.0f).count();
    const long kept = (mask.array() == static_cast<float>(1.0 / (1.0 - p))).count();
    EXPECT_EQ(zeros + kept, mask.size());
    const double share = static_cast<double>(zeros) / static_cast<double>(mask.size());
    EXPECT_NEAR(share, p, 4 * std::sqrt(p * (1 - p) / static_cast<double>(mask.size())));
    EXPECT_NEAR(mask.mean(), 1.0, 0.01);  // inverted dropout keeps the expected activation
  }
}

std::shared_ptr<const nn::Model> random_model() {
  auto m = std::make_shared<nn::Model>();
  m->parameters = nn::glorot_init(42);
  return m;
}

TEST(DodaPolicy, DecisionsDependOnlyOnSeedAircraftAndStep) {
  auto sector = testing::shipped("B");
  const auto model = random_model();
  const Observation obs = sample_observation(3);
  TrackReport own;
  own.id = 4;
  for (Mode mode : {Mode::kBaseline, Mode::kDropout, Mode::kAugment, Mode::kBoth}) {
    DodaConfig cfg;
    cfg.mode = mode;
    DodaPolicy a(model, cfg), b(model, cfg);
    std::vector<Decision> first;
    for (std::int64_t step = 0; step < 40; ++step) first.push_back(a.decide({*sector, 9, 4, step, own, {}, obs}));
    bool varies = false;
    for (std::int64_t step = 39; step >= 0; --step) {  // other instance, reverse order
      const Decision d = b.decide({*sector, 9, 4, step, own, {}, obs});
      EXPECT_EQ(d.action, first[static_cast<std::size_t>(step)].action) << mode_name(mode);
      EXPECT_EQ(d.shares, first[static_cast<std::size_t>(step)].shares) << mode_name(mode);
      varies = varies || d.action != first[0].action;
    }
    EXPECT_TRUE(varies) << mode_name(mode) << ": decisions should be random across steps";
  }
}

TEST(DodaPolicy, SharesAreVoteCountsOfTheConfiguredSizes) {
  auto sector = testing::shipped("B");
  const Observation obs = sample_observation(2);
  TrackReport own;
  DodaConfig cfg;
  cfg.mode = Mode::kBoth;
  cfg.disturbed_states = 7;
  DodaPolicy p(random_model(), cfg);
  for (std::int64_t step = 0; step < 20; ++step) {
    const Decision d = p.decide({*sector, 1, 0, step, own, {}, obs});
    float total = 0.0f;
    for (float s : d.shares) {
      EXPECT_NEAR(s * 7.0f, std::round(s * 7.0f), 1e-5);  // multiples of 1/m
      total += s;
    }
    EXPECT_NEAR(total, 1.0f, 1e-6);
    EXPECT_GT(d.shares[static_cast<std::size_t>(index_of(d.action))], 0.0f);
  }
}

// The two readings (--doda-action, --doda-vote), each checked against the
// network's own probabilities computed here, on one fixed state.
namespace {
struct Reference {
  std::vector<Shares> per_state;  // forward pass of each disturbed state, dropout off
};
Reference reference_probs(const nn::Model& m, const Observation& obs, int states, double a, std::uint64_t seed,
                          AircraftId aircraft, std::int64_t step) {
  CounterRng rng(seed, RngPurpose::kDodaNoise, aircraft, static_cast<std::uint64_t>(step));
  nn::StateBatch<float> batch;
  make_disturbed_states(obs, states, a, rng, batch);
  nn::ForwardCache<float> cache;
  nn::forward(m.parameters, batch, nullptr, nullptr, cache);
  Reference r;
  for (int j = 0; j < states; ++j) r.per_state.push_back({cache.probs(0, j), cache.probs(1, j), cache.probs(2, j)});
  return r;
}

// One state, one aircraft, one random network for every reading.
class DodaReadings : public ::testing::Test {
 protected:
  std::shared_ptr<const Sector> sector = testing::shipped("B");
  std::shared_ptr<const nn::Model> model = random_model();
  Observation obs = sample_observation(3);
  TrackReport own = [] {
    TrackReport r;
    r.id = 4;
    return r;
  }();
};
}  // namespace

TEST_F(DodaReadings, ArgmaxPlainAgentTakesTheMostProbableActionEveryTime) {
  DodaConfig cfg;
  cfg.mode = Mode::kBaseline;
  cfg.action = ActionRule::kArgmax;
  DodaPolicy p(model, cfg);
  const Shares probs = reference_probs(*model, obs, 1, 0.0, 9, 4, 0).per_state[0];
  for (std::int64_t step = 0; step < 30; ++step) {
    const Decision d = p.decide({*sector, 9, 4, step, own, {}, obs});
    EXPECT_EQ(d.action, most_probable(probs)) << "step " << step;
    EXPECT_EQ(d.shares, probs);
  }
  // The paper's reading on the same state draws: not always that action.
  cfg.action = ActionRule::kSample;
  DodaPolicy sampled(model, cfg);
  bool other = false;
  for (std::int64_t step = 0; step < 60 && !other; ++step) {
    other = sampled.decide({*sector, 9, 4, step, own, {}, obs}).action != most_probable(probs);
  }
  EXPECT_TRUE(other) << "probabilities " << probs[0] << " " << probs[1] << " " << probs[2];
}

TEST_F(DodaReadings, SoftVoteOfDaIsTheMeanOfTheDisturbedStatesProbabilities) {
  for (ActionRule rule : {ActionRule::kSample, ActionRule::kArgmax}) {
    DodaConfig cfg;
    cfg.mode = Mode::kAugment;
    cfg.vote = VoteRule::kSoft;
    cfg.action = rule;
    DodaPolicy p(model, cfg);
    for (std::int64_t step = 0; step < 10; ++step) {
      const Reference r = reference_probs(*model, obs, cfg.disturbed_states, cfg.noise_amplitude, 9, 4, step);
      Shares mean{};
      for (const Shares& s : r.per_state)
        for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += s[i] / static_cast<float>(r.per_state.size());
      const Decision d = p.decide({*sector, 9, 4, step, own, {}, obs});
      for (std::size_t i = 0; i < mean.size(); ++i) EXPECT_NEAR(d.shares[i], mean[i], 1e-6) << rule_name(rule);
      if (rule == ActionRule::kArgmax) {
        EXPECT_EQ(d.action, most_probable(d.shares));
      }
    }
  }
}

TEST_F(DodaReadings, HardArgmaxDaIsTheMajorityOfEachStatesMostProbableAction) {
  DodaConfig cfg;
  cfg.mode = Mode::kAugment;
  cfg.action = ActionRule::kArgmax;
  cfg.noise_amplitude = 0.5;  // large, so that the states disagree now and then
  DodaPolicy p(model, cfg);
  for (std::int64_t step = 0; step < 20; ++step) {
    const Reference r = reference_probs(*model, obs, cfg.disturbed_states, cfg.noise_amplitude, 9, 4, step);
    Counts votes{};
    Shares mass{};
    for (const Shares& s : r.per_state) {
      ++votes[static_cast<std::size_t>(index_of(most_probable(s)))];
      for (std::size_t i = 0; i < mass.size(); ++i) mass[i] += s[i];
    }
    const Decision d = p.decide({*sector, 9, 4, step, own, {}, obs});
    EXPECT_EQ(d.action, majority_vote(votes, mass)) << "step " << step;
    EXPECT_EQ(d.shares, shares_of(votes));
  }
}

TEST_F(DodaReadings, EveryCombinationGivesAValidRepeatableDecision) {
  for (Mode mode : {Mode::kBaseline, Mode::kDropout, Mode::kAugment, Mode::kBoth}) {
    for (ActionRule action : {ActionRule::kSample, ActionRule::kArgmax}) {
      for (VoteRule vote : {VoteRule::kHard, VoteRule::kSoft}) {
        DodaConfig cfg;
        cfg.mode = mode;
        cfg.action = action;
        cfg.vote = vote;
        DodaPolicy a(model, cfg), b(model, cfg);
        const std::string what = mode_name(mode) + " " + rule_name(action) + " " + rule_name(vote);
        bool fractional = false;
        for (std::int64_t step = 0; step < 10; ++step) {
          const Decision d = a.decide({*sector, 9, 4, step, own, {}, obs});
          const Decision e = b.decide({*sector, 9, 4, step, own, {}, obs});
          EXPECT_EQ(d.action, e.action) << what;
          EXPECT_EQ(d.shares, e.shares) << what;
          EXPECT_NEAR(d.shares[0] + d.shares[1] + d.shares[2], 1.0f, 1e-5) << what;
          if (action == ActionRule::kArgmax && (vote == VoteRule::kSoft || mode == Mode::kDropout || mode == Mode::kBaseline)) {
            EXPECT_EQ(d.action, most_probable(d.shares)) << what;
          }
          const int n = mode == Mode::kDropout ? cfg.dropout_passes : cfg.disturbed_states;
          for (float s : d.shares) fractional = fractional || std::abs(s * n - std::round(s * n)) > 1e-4;
        }
        // A soft vote gives mean probabilities, a hard one shares of votes (multiples of 1/n or 1/m).
        if (mode != Mode::kBaseline) {
          EXPECT_EQ(fractional, vote == VoteRule::kSoft) << what;
        }
      }
    }
  }
  DodaConfig c;
  c.mode = Mode::kBoth;
  EXPECT_EQ(describe(c), "DA+DO n=5 m=5 p=0.2 a=0.1");  // the paper's reading reads as before
  c.action = ActionRule::kArgmax;
  c.vote = VoteRule::kSoft;
  EXPECT_EQ(describe(c), "DA+DO n=5 m=5 p=0.2 a=0.1 action=argmax vote=soft");
}

TEST(DodaConfig, BadParametersAreNamed) {
  DodaConfig c;
  c.dropout_passes = 0;
  EXPECT_THROW(c.check(), std::invalid_argument);
  c = {};
  c.noise_amplitude = -0.1;
  try {
    c.check();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--doda-a"), std::string::npos);
  }
}

class ModelFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One file per test process: ctest -j2 runs this fixture's tests at once
    // (a shared /tmp/m.model made one read the other's half-written file).
    path_ = (std::filesystem::path(::testing::TempDir()) /
             ("atc_model_test_" + std::to_string(::getpid()) + ".model")).string();
    nn::Model m;
    m.parameters = nn::glorot_init(5);
    m.info.training_case = "case_a";
    m.info.training_seed = 5;
    nn::save_model(path_, m);
    bytes_ = read(path_);
  }
  void TearDown() override { std::filesystem::remove(path_); }
  static std::string read(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void write(const std::string& content) { std::ofstream(path_, std::ios::binary) << content; }
  std::string error() {
    try {
      nn::load_model(path_);
    } catch (const nn::ModelError& e) {
      return e.what();
    }
    return "";
  }
  std::string path_, bytes_;
};

TEST_F(ModelFileTest, RoundTripsExactly) {
  const nn::Model m = nn::load_model(path_);
  EXPECT_EQ(m.parameters.flat(), nn::glorot_init(5).flat());
  EXPECT_EQ(m.info.training_case, "case_a");
  EXPECT_EQ(m.info.training_seed, 5u);
  // The loaded model names itself as its file does, without reading it again.
  EXPECT_EQ(nn::model_id(m), nn::model_id(path_));
  EXPECT_NE(m.checksum, 0u);
}

TEST_F(ModelFileTest, TruncatedCorruptedAndMismatchedFilesAreRefusedClearly) {
  write(bytes_.substr(0, bytes_.size() / 2));
  EXPECT_NE(error().find("truncated"), std::string::npos) << error();
  write("");
  EXPECT_NE(error().find("truncated (0 bytes"), std::string::npos) << error();
  std::filesystem::remove(path_);
  EXPECT_NE(error().find("cannot open " + path_), std::string::npos) << error();
  std::filesystem::create_directory(path_);
  EXPECT_NE(error().find("not a regular file"), std::string::npos) << error();
  std::filesystem::remove(path_);
  std::string flipped = bytes_;
  flipped[flipped.size() / 2] ^= 0x10;
  write(flipped);
  EXPECT_NE(error().find("CRC-32 mismatch"), std::string::npos) << error();
  std::string other = bytes_;
  other[0] = 'X';
  write(other);
  EXPECT_NE(error().find("not a D2MAV-A model file"), std::string::npos) << error();
  std::string version = bytes_;
  version[8] = 9;
  write(version);
  EXPECT_NE(error().find("format version 9"), std::string::npos) << error();
  write(bytes_ + "junk");
  EXPECT_NE(error().find("after the checksum"), std::string::npos) << error();
  std::filesystem::remove(path_);
  EXPECT_NE(error().find("cannot open"), std::string::npos) << error();
}

}  // namespace
}  // namespace atc::doda
