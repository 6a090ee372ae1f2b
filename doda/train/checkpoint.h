#pragma once
/// @file
/// A training run's state between two PPO updates, so a run longer than a
/// sitting can stop and resume with the same result as one without a stop.
///
/// Updates are deterministic given (seed, update index) and rollouts given
/// the episode's traffic seed, so the state is what accumulates: weights,
/// Adam's moments and step, the rolling window, the best model's record and
/// the learning curve so far. `config_json` is the run's train_config.json;
/// resuming under another configuration is refused.
///
///   "ATCCKPT1"  magic, 8 bytes
///   header      u64 length + JSON (counters, window, best, config)
///   tensors     u64 count + float32 little-endian: parameters, Adam m, Adam v
///   curve       u64 length + the learning curve CSV text
///   CRC-32      u32 of every byte before it

#include <string>
#include <vector>

#include "doda/nn/parameters.h"
#include "doda/train/adam.h"

namespace atc::train {

struct TrainCheckpoint {
  long episode = 0;            // episodes done
  long update = 0;             // next update index
  std::vector<double> window;  // scores of the rolling window, oldest first
  double window_sum = 0.0;     // kept as accumulated (not re-summed), for bit-equal resumes
  double best_rolling_mean = -1.0;
  long best_at_episode = 0;
  std::string config_json;
  std::string curve_csv;
  nn::Parameters<float> parameters;
  AdamState adam;
};

/// File name of the checkpoint inside a training output directory.
inline constexpr const char* kCheckpointFile = "checkpoint.bin";

/// Writes atomically. Throws std::runtime_error naming the path.
void save_checkpoint(const std::string& path, const TrainCheckpoint& checkpoint);

/// Reads and checks (magic, lengths, CRC). Throws std::runtime_error naming
/// the path and what is wrong.
TrainCheckpoint load_checkpoint(const std::string& path);

}  // namespace atc::train
