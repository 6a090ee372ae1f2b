#pragma once
/// @file
/// The training loop: rollouts of several episodes (in parallel threads),
/// one PPO update, the learning curve, and the model kept by the rolling
/// mean score (the original's 150-episode criterion).
///
/// Output directory: learning_curve.csv (one row per episode), best.model
/// (highest rolling mean), last.model, train_config.json, checkpoint.bin
/// (checkpoint.h: written every few updates and when the run stops);
/// learning_curve.png when gnuplot is installed. A resumed run gives the
/// same files as one that never stopped.

#include <cstdint>
#include <functional>
#include <string>

#include "airspace_sim/observation/observation.h"
#include "airspace_sim/reward/reward.h"
#include "doda/train/ppo.h"

namespace atc::train {

struct TrainConfig {
  std::string scenario = "A";
  std::string density = "default";
  std::uint64_t seed = 1;                  // weights, shuffles, masks
  std::uint64_t episode_seed_base = 1000000;  // episode e flies seed base + e: disjoint from evaluation seeds
  long episodes = 3000;
  int episodes_per_update = 4;
  int threads = 1;                         // the shipped model's; weights depend on it
  int rolling_window = 150;
  double time_limit_s = 0.0;               // 0 = none; otherwise stop after the update that passes it
  double final_learning_rate = 1e-5;       // linear from ppo.adam.learning_rate to this; < 0: constant
  std::string out_dir = "runs/train";
  std::string init_model;                  // optional: continue from this model
  bool resume = false;                     // continue out_dir's checkpoint if it has one
  int checkpoint_every = 10;               // updates between checkpoints
  std::string source_revision;
  RewardConfig reward;
  ObservationConfig observation;
  PpoConfig ppo;
};

struct TrainProgress {
  long episodes_done = 0;
  double rolling_mean = 0.0;
  double best_rolling_mean = 0.0;
  double last_score = 0.0;
  UpdateStats last_update;
};

struct TrainResult {
  long episodes = 0;
  double best_rolling_mean = 0.0;
  long best_at_episode = 0;
  std::string best_model_path;
};

/// Trains; calls `progress` after every update and stops early, with a
/// checkpoint, after the update in which `stop` returns true. Throws on bad
/// input, on a checkpoint in out_dir without `resume`, and on one made
/// under another configuration.
TrainResult train(const TrainConfig& config, const std::function<void(const TrainProgress&)>& progress = {},
                  const std::function<bool()>& stop = {});

}  // namespace atc::train
