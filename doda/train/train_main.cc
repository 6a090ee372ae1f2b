// atc_train: trains the D2MAV-A policy with PPO (default: case A, default
// density) and keeps the model of the best rolling mean score.

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "airspace_sim/cli/data_dir_option.h"
#include "airspace_sim/cli/options.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/util/data_dir.h"
#include "airspace_sim/util/stop_signal.h"
#include "doda/nn/model_file.h"
#include "doda/train/trainer.h"

namespace {

// The checkout's revision when run from its build directory; an installed
// program has no checkout to ask.
std::string git_revision() {
  const std::optional<std::string> src = atc::source_tree_of_build();
  if (!src) return "installed " ATC_VERSION;
  const std::string cmd = "git -C '" + *src + "' describe --always --dirty --abbrev=12 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return "unknown";
  char buf[128] = {0};
  std::string out = fgets(buf, sizeof buf, pipe.get()) ? buf : "unknown";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  atc::train::TrainConfig c;
  CLI::App app{"atc_train: PPO training of the D2MAV-A speed-advisory policy.\n"
               "Example: atc_train --episodes 3000 --seed 1 --out runs/train"};
  app.add_option("--case", c.scenario,
                 "Training case or scenario file (default A), or procedural: episode e flies procedural sector e of "
                 "generator seed --seed, never one of A-D (airspace_sim/scenario/procedural.h)");
  app.add_option("--density", c.density, "Density preset (default, high, low)");
  app.add_option("--episodes", c.episodes, "Episodes to train")->check(CLI::Range(1L, 100000000L));
  atc::add_seed_option(app, c.seed, "Seed of weights, shuffles and dropout masks");
  atc::add_seed_option(app, c.episode_seed_base, "Episode e flies traffic seed base + e", "--episode-seed-base");
  app.add_option("--episodes-per-update", c.episodes_per_update, "Episodes of experience per PPO update")
      ->check(CLI::Range(1, 1000));
  app.add_option("--threads", c.threads, "Threads for rollouts and gradients (the weights depend on it)")
      ->check(CLI::Range(1, 64));
  app.add_option("--window", c.rolling_window, "Rolling-mean window that selects the best model")->check(CLI::Range(1, 100000));
  app.add_option("--time-limit", c.time_limit_s, "Stop after this many seconds (0 = no limit)")
      ->check(atc::finite_non_negative());
  app.add_option("--lr", c.ppo.adam.learning_rate, "Adam learning rate")->check(atc::finite_positive());
  app.add_option("--lr-final", c.final_learning_rate, "Anneal the learning rate linearly to this (-1: constant)")
      ->check(atc::finite_in(-1.0, 1.0));
  app.add_option("--minibatch", c.ppo.minibatch, "PPO minibatch")->check(CLI::Range(8, 1 << 20));
  app.add_option("--epochs", c.ppo.epochs, "PPO epochs per update")->check(CLI::Range(1, 100));
  app.add_option("--entropy", c.ppo.entropy_coef, "Entropy coefficient")->check(atc::finite_non_negative());
  app.add_option("--gamma", c.ppo.gamma, "Discount factor")->check(atc::finite_in(0.0, 1.0));
  app.add_option("--lambda", c.ppo.lambda, "GAE lambda")->check(atc::finite_in(0.0, 1.0));
  app.add_option("--clip", c.ppo.clip, "PPO clip range")->check(atc::finite_in(0.01, 1.0));
  app.add_option("--init", c.init_model, "Continue from this model file");
  app.add_option("--out", c.out_dir, "Output directory")->required();
  app.add_flag("--resume", c.resume,
               "Continue the run whose checkpoint is in --out (same options); without one, start it");
  bool quiet = false;
  app.add_flag("--quiet", quiet, "No per-update line");
  atc::add_data_dir_option(app);
  CLI11_PARSE(app, argc, argv);
  c.source_revision = git_revision();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    atc::check_seed_span(c.episode_seed_base, c.episodes, "--episode-seed-base", "--episodes");
    // SIGINT/SIGTERM: stop after the current update with a checkpoint.
    std::atomic<bool>& stop_requested = atc::stop_on_signals();
    const atc::train::TrainResult r = atc::train::train(c, [&](const atc::train::TrainProgress& p) {
      if (quiet) return;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("episode %6ld  score %4.1f  rolling %6.3f  best %6.3f  pi %+.4f  v %.4f  H %.3f  kl %.4f  clip %.3f  %6.0fs\n",
                  p.episodes_done, p.last_score, p.rolling_mean, p.best_rolling_mean, p.last_update.policy_loss,
                  p.last_update.value_loss, p.last_update.entropy, p.last_update.approx_kl, p.last_update.clip_fraction, s);
      std::fflush(stdout);
    }, [&] { return stop_requested.load(); });
    if (r.episodes < c.episodes) {
      std::printf("stopped at episode %ld of %ld; checkpoint in %s (continue with --resume)\n", r.episodes, c.episodes,
                  c.out_dir.c_str());
      return stop_requested.load() ? 130 : 0;
    }
    std::printf("trained %ld episodes; best rolling mean %.3f at episode %ld -> %s\n", r.episodes, r.best_rolling_mean,
                r.best_at_episode, r.best_model_path.c_str());
  } catch (const atc::ScenarioError& e) {
    std::cerr << "atc_train: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "atc_train: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
