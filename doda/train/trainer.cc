#include "doda/train/trainer.h"

#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>

#include "airspace_sim/scenario/overrides.h"
#include "airspace_sim/scenario/procedural.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/output_dir.h"
#include "airspace_sim/util/parallel_for.h"
#include "doda/nn/model_file.h"
#include "doda/train/checkpoint.h"
#include "airspace_sim/util/data_dir.h"

namespace atc::train {
namespace {


bool is_procedural(const TrainConfig& c) { return c.scenario == "procedural"; }

nn::ModelInfo model_info(const TrainConfig& c, const Sector& sector, long episodes, double rolling) {
  nn::ModelInfo info;
  info.dropout_p = c.ppo.dropout_p;
  info.observation = c.observation;
  info.max_route_nm = sector.routes().max_length_m() / 1852.0;
  info.tas_min_mps = sector.performance().tas_min_mps;
  info.tas_max_mps = sector.performance().tas_max_mps;
  info.los_nm = sector.scenario().separation.los_nm;
  info.training_case = is_procedural(c) ? "procedural" : sector.scenario().name;
  info.training_density = is_procedural(c) ? "procedural" : sector.scenario().traffic.density;
  if (is_procedural(c)) info.max_route_nm = ProceduralSpec{}.max_route_nm;
  info.training_seed = c.seed;
  info.episodes = episodes;
  info.rolling_mean_score = rolling;
  info.rolling_window = c.rolling_window;
  info.threads = c.threads;
  info.source_revision = c.source_revision;
 info.notes = "PPO: lr " + fmt("%g", c.ppo.adam.learning_rate) +
               (c.final_learning_rate >= 0.0 ? fmt(" -> %g", c.final_learning_rate) : std::string()) + ", gamma " +
               fmt("%g", c.ppo.gamma) + ", entropy " + fmt("%g", c.ppo.entropy_coef) + ", clip " + fmt("%g", c.ppo.clip) + ", minibatch " +
               std::to_string(c.ppo.minibatch) + ", epochs " + std::to_string(c.ppo.epochs) + ", episodes/update " +
               std::to_string(c.episodes_per_update);
  return info;
}

void plot(const std::string& dir) {
  const std::string gp = data_path(DataItem::kTrainPlots) + "/plot_learning_curve.gp";
  const std::string cmd = "command -v gnuplot >/dev/null 2>&1 && gnuplot -e \"dir='" + dir + "'\" '" + gp +
                          "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    // gnuplot is optional: the CSV holds the curve.
  }
}

// The keys whose values differ between two train_config.json texts, but for
// the source revision (a run may resume at a later revision).
std::string config_differences(const std::string& saved, const std::string& now) {
  nlohmann::json a = nlohmann::json::parse(saved), b = nlohmann::json::parse(now);
  std::string out;
  for (auto it = b.begin(); it != b.end(); ++it) {
    if (it.key() == "source_revision") continue;
    if (!a.contains(it.key()) || a[it.key()] != it.value())
      out += (out.empty() ? "" : ", ") + it.key() + " (checkpoint: " + (a.contains(it.key()) ? a[it.key()].dump() : "none") +
             ", now: " + it.value().dump() + ")";
  }
  return out;
}

}  // namespace

TrainResult train(const TrainConfig& c, const std::function<void(const TrainProgress&)>& progress,
                  const std::function<bool()>& stop) {
  if (c.episodes < 1) throw std::invalid_argument("--episodes must be at least 1");
  if (c.episodes_per_update < 1) throw std::invalid_argument("--episodes-per-update must be at least 1");
  if (c.threads < 1 || c.threads > 64) throw std::invalid_argument("--threads must be in [1, 64]");
  if (c.rolling_window < 1) throw std::invalid_argument("--window must be at least 1");
  // "procedural": episode e flies procedural sector e of generator seed
  // c.seed (its own geometry and inter-arrival window, never one of A-D);
  // otherwise every episode flies the one case at c.density.
  const std::vector<SectorSignature> excluded = is_procedural(c) ? evaluation_signatures() : std::vector<SectorSignature>{};
  const auto sector_of_episode = [&](long e) {
    return std::make_shared<const Sector>(procedural_sector(c.seed, static_cast<std::uint64_t>(e), excluded));
  };
  const auto sector = is_procedural(c) ? sector_of_episode(0)
                                       : std::make_shared<const Sector>(apply_overrides(
                                             load_scenario(c.scenario), ScenarioOverrides{c.density, std::nullopt, std::nullopt}));
  prepare_output_dir(c.out_dir, "--out");

  nn::Parameters<float> params =
      c.init_model.empty() ? nn::glorot_init(c.seed) : nn::load_model(c.init_model).parameters;
  Adam adam(static_cast<Eigen::Index>(nn::kParameterCount), c.ppo.adam);
  EpisodeConfig episode_config;
  episode_config.observation = c.observation;

  nlohmann::ordered_json cj;
  cj["scenario"] = is_procedural(c) ? "procedural" : sector->scenario().name;
  cj["density"] = is_procedural(c) ? "procedural" : sector->scenario().traffic.density;
  cj["seed"] = c.seed;
  cj["episode_seed_base"] = c.episode_seed_base;
  cj["episodes"] = c.episodes;
  cj["episodes_per_update"] = c.episodes_per_update;
  cj["threads"] = c.threads;
  cj["rolling_window"] = c.rolling_window;
  cj["init_model"] = c.init_model;
  cj["source_revision"] = c.source_revision;
  cj["final_learning_rate"] = c.final_learning_rate;
  cj["ppo"] = {{"learning_rate", c.ppo.adam.learning_rate}, {"clip", c.ppo.clip}, {"entropy_coef", c.ppo.entropy_coef},
               {"value_coef", c.ppo.value_coef}, {"minibatch", c.ppo.minibatch}, {"epochs", c.ppo.epochs},
               {"gamma", c.ppo.gamma}, {"lambda", c.ppo.lambda}, {"max_grad_norm", c.ppo.max_grad_norm},
               {"dropout_p", c.ppo.dropout_p}};
  const std::string config_json = cj.dump(2) + "\n";
  const std::string checkpoint_path = c.out_dir + "/" + kCheckpointFile;
  std::optional<TrainCheckpoint> resumed;
  if (std::filesystem::exists(checkpoint_path)) {
    if (!c.resume)
      throw std::invalid_argument(c.out_dir + " holds a training checkpoint (" + kCheckpointFile +
                                  "); pass --resume to continue that run, or choose another --out");
    resumed = load_checkpoint(checkpoint_path);
    const std::string diff = config_differences(resumed->config_json, config_json);
    if (!diff.empty())
      throw std::invalid_argument(checkpoint_path + " was made with another configuration: " + diff);
  }
  write_file_atomically(c.out_dir + "/train_config.json", config_json);

  std::string curve =
      "episode,seed,score,los_events,speed_changes,rolling_mean,update,policy_loss,value_loss,entropy,approx_kl,"
      "clip_fraction,grad_norm\n";
  std::deque<double> window;
  double window_sum = 0.0;
  TrainResult result;
  result.best_rolling_mean = -1.0;
  result.best_model_path = c.out_dir + "/best.model";
  TrainProgress prog;
  long episode = 0;
  long update = 0;
  if (resumed) {
    episode = resumed->episode;
    update = resumed->update;
    window.assign(resumed->window.begin(), resumed->window.end());
    window_sum = resumed->window_sum;
    result.best_rolling_mean = resumed->best_rolling_mean;
    result.best_at_episode = resumed->best_at_episode;
    curve = resumed->curve_csv;
    params = std::move(resumed->parameters);
    adam = Adam(c.ppo.adam, std::move(resumed->adam));
    prog.rolling_mean = window.empty() ? 0.0 : window_sum / static_cast<double>(window.size());
    prog.last_score = window.empty() ? 0.0 : window.back();
  }
  const auto save_state = [&] {
    TrainCheckpoint k;
    k.episode = episode;
    k.update = update;
    k.window.assign(window.begin(), window.end());
    k.window_sum = window_sum;
    k.best_rolling_mean = result.best_rolling_mean;
    k.best_at_episode = result.best_at_episode;
    k.config_json = config_json;
    k.curve_csv = curve;
    k.parameters = params;
    k.adam = adam.state();
    save_checkpoint(checkpoint_path, k);
  };
  const auto t0 = std::chrono::steady_clock::now();
  for (; episode < c.episodes; ) {
    const int count = static_cast<int>(std::min<long>(c.episodes_per_update, c.episodes - episode));
    std::vector<Episode> batch(static_cast<std::size_t>(count));
    parallel_for(count, c.threads, [&](int /*worker*/, int i) {
      const long e = episode + i;
      batch[static_cast<std::size_t>(i)] =
          collect_episode(is_procedural(c) ? sector_of_episode(e) : sector, params, c.episode_seed_base + static_cast<std::uint64_t>(e), static_cast<int>(e),
                          episode_config, c.reward, c.ppo.gamma, c.ppo.lambda);
    });
    std::vector<Transition> transitions;
    for (Episode& ep : batch) {
      for (Transition& t : ep.transitions) transitions.push_back(std::move(t));
    }
    if (c.final_learning_rate >= 0.0) {
      const double done = static_cast<double>(episode) / static_cast<double>(c.episodes);
      adam.set_learning_rate(c.ppo.adam.learning_rate + (c.final_learning_rate - c.ppo.adam.learning_rate) * done);
    }
    const UpdateStats st = ppo_update(c.ppo, transitions, params, adam, c.seed, update, c.threads);

    for (const Episode& ep : batch) {
      const double score = ep.result.score;
      window.push_back(score);
      window_sum += score;
      if (static_cast<int>(window.size()) > c.rolling_window) {
        window_sum -= window.front();
        window.pop_front();
      }
      const double rolling = window_sum / static_cast<double>(window.size());
      curve += fmt("%ld,%llu,%d,%d,%d,%.4f,%ld,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", episode,
                   static_cast<unsigned long long>(ep.result.seed), ep.result.score, ep.result.los_events,
                   ep.result.speed_changes, rolling, update, st.policy_loss, st.value_loss, st.entropy, st.approx_kl,
                   st.clip_fraction, st.grad_norm);
      ++episode;
      prog.rolling_mean = rolling;
      prog.last_score = score;
    }
    // Keep the model of the best full-window rolling mean (weights after this update).
    const bool full = static_cast<int>(window.size()) == c.rolling_window || episode >= c.episodes;
    if (full && prog.rolling_mean > result.best_rolling_mean) {
      result.best_rolling_mean = prog.rolling_mean;
      result.best_at_episode = episode;
      nn::save_model(result.best_model_path, {model_info(c, *sector, episode, prog.rolling_mean), params});
    }
    write_file_atomically(c.out_dir + "/learning_curve.csv", curve);
    if (update % 25 == 0 || episode >= c.episodes) {
      nn::save_model(c.out_dir + "/last.model", {model_info(c, *sector, episode, prog.rolling_mean), params});
      plot(c.out_dir);
    }
    prog.episodes_done = episode;
    prog.best_rolling_mean = result.best_rolling_mean;
    prog.last_update = st;
    ++update;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool stopping = (c.time_limit_s > 0.0 && elapsed > c.time_limit_s) || (stop && stop());
    if (stopping || episode >= c.episodes || update % c.checkpoint_every == 0) save_state();
    if (progress) progress(prog);
    if (stopping) break;
  }
  nn::save_model(c.out_dir + "/last.model", {model_info(c, *sector, episode, prog.rolling_mean), params});
  plot(c.out_dir);
  result.episodes = episode;
  return result;
}

}  // namespace atc::train
