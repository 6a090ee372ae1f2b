// atc_run: K simulations of a case at a density with a policy, in one
// process. Prints a summary table; writes per-simulation results and the
// separation-violation log into --out.

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <thread>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/results/run_outputs.h"
#include "airspace_sim/scenario/overrides.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/util/progress_bar.h"
#include "doda/catalog/policy_catalog.h"

namespace {

std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM; workers finish their simulation and stop
extern "C" void on_signal(int) { g_stop.store(true); }

struct Options {
  std::string scenario;
  atc::ScenarioOverrides overrides;
  atc::PolicyOptions policy;
  int simulations = 50;
  std::uint64_t seed = 1;
  int jobs = 0;
  std::string out_dir;
  bool record_tracks = false;
  bool quiet = false;
};

int run(const Options& opt) {
  // Everything that can be wrong in the input is checked before anything runs.
  const auto sector = std::make_shared<const atc::Sector>(
      atc::apply_overrides(atc::load_scenario(opt.scenario), opt.overrides));
  const atc::PolicyBundle policy = atc::make_policy(opt.policy);
  const atc::PolicyFactory& factory = policy.factory;

  atc::EpisodeConfig config;
  config.record_tracks = opt.record_tracks;
  config.observation = policy.observation;
  atc::RunDescription run{"atc_run", opt.policy.name, policy.details,
                          atc::describe(config.surveillance), opt.seed, opt.simulations};

  std::vector<atc::SimulationResult> results(static_cast<std::size_t>(opt.simulations));
  std::vector<std::string> errors(results.size());
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  atc::ProgressBar bar("simulations", opt.simulations, !opt.quiet);
  const int jobs = std::max(1, std::min(opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency()),
                                        opt.simulations));
  {
    std::vector<std::jthread> workers;
    for (int w = 0; w < jobs; ++w) {
      workers.emplace_back([&] {
        const std::unique_ptr<atc::Policy> instance = factory();
        for (int i = next++; i < opt.simulations && !g_stop.load(); i = next++) {
          try {
            results[static_cast<std::size_t>(i)] =
                atc::run_simulation(sector, opt.seed + static_cast<std::uint64_t>(i), i, *instance, config);
            ++done;
          } catch (const std::exception& e) {
            errors[static_cast<std::size_t>(i)] = e.what();
            g_stop.store(true);
          }
          bar.advance(1);
        }
      });
    }
  }
  bar.finish();
  for (const std::string& e : errors) {
    if (!e.empty()) {
      std::cerr << "atc_run: " << e << "\natc_run: nothing written\n";
      return 1;
    }
  }
  if (done.load() != opt.simulations) {
    std::cerr << "atc_run: interrupted after " << done.load() << " of " << opt.simulations
              << " simulations; nothing written\n";
    return 130;
  }
  atc::write_run_outputs(opt.out_dir, *sector, run, results);
  std::cout << atc::format_summary(*sector, run, atc::summarize_run(results));
  std::cout << "results: " << opt.out_dir << "/ (summary.json, simulations.csv, aircraft.csv, "
               "separation_violations.log)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{"atc_run: fly K simulations of a sector in one process and tabulate the scores.\n"
               "Example: atc_run --case B --policy mvp --sims 50 --out runs/b_mvp"};
  std::string known_policies;
  for (const std::string& n : atc::policy_names()) known_policies += (known_policies.empty() ? "" : ", ") + n;
  app.add_option("--case", opt.scenario, "Shipped case A-D, or a scenario file (.yaml, BlueSky .scn)")->required();
  app.add_option("--density", opt.overrides.density, "Traffic density preset: default (3-6 min), high (2.6-3), low (6-10)");
  app.add_option("--interarrival", opt.overrides.interarrival, "Custom inter-arrival interval MIN:MAX in seconds");
  app.add_option("--aircraft", opt.overrides.aircraft, "Aircraft per simulation (scenario default: 30)");
  app.add_option("--policy", opt.policy.name, "Policy: " + known_policies)->required();
  app.add_option("--model", opt.policy.model_path, "Model file of the learned policies (default: the shipped case-A model)");
  app.add_option("--doda-n", opt.policy.doda.dropout_passes, "DODA: MC-dropout passes n (default 5)");
  app.add_option("--doda-m", opt.policy.doda.disturbed_states, "DODA: disturbed states m (default 5)");
  app.add_option("--doda-p", opt.policy.doda.dropout_p, "DODA: dropout probability p at execution (default 0.2)");
  app.add_option("--doda-a", opt.policy.doda.noise_amplitude, "DODA: state noise amplitude a, U(-a, a) (default 0.1)");
  app.add_option("--sims", opt.simulations, "Number of simulations")->check(CLI::Range(1, 1000000));
  app.add_option("--seed", opt.seed, "Seed of the first simulation; simulation i uses seed + i");
  app.add_option("--jobs", opt.jobs, "Worker threads (default: all cores)")->check(CLI::Range(0, 256));
  app.add_option("--out", opt.out_dir, "Output directory (created; files in it are replaced atomically)")->required();
  app.add_flag("--record-tracks", opt.record_tracks, "Also write tracks.csv (positions every step)");
  app.add_flag("--quiet", opt.quiet, "No progress bar");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return run(opt);
  } catch (const atc::ScenarioError& e) {
    std::cerr << "atc_run: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "atc_run: " << e.what() << "\n";
  }
  return 2;
}
