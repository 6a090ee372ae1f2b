// atc_run: K simulations of a case at a density with a policy, in one
// process. Prints a summary table; writes per-simulation results and the
// separation-violation log into --out.

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <thread>

#include "airspace_sim/cli/data_dir_option.h"
#include "airspace_sim/episode/episode.h"
#include "airspace_sim/results/run_outputs.h"
#include "airspace_sim/cli/options.h"
#include "airspace_sim/results/bluesky_export.h"
#include "airspace_sim/scenario/overrides.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/traffic/spawn_schedule.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/display_path.h"
#include "airspace_sim/util/output_dir.h"
#include "airspace_sim/util/parallel_for.h"
#include "airspace_sim/util/progress_bar.h"
#include "airspace_sim/util/stop_signal.h"
#include "doda/catalog/policy_catalog.h"
#include "doda/catalog/policy_options.h"
#include "idl/wire/dds_options.h"
#include "idl/wire/qos_profile.h"

namespace {

struct Options {
  atc::ScenarioChoice scenario;
  atc::PolicyOptions policy;
  int simulations = 50;
  std::uint64_t seed = 1;
  int jobs = 0;
  std::string out_dir;
  std::string qos;  // resolved QoS profile: its state-reader properties set the surveillance model
  bool record_tracks = false;
  bool quiet = false;
  std::string export_scn;  // write the first simulation's traffic as a BlueSky scenario
};

int run(const Options& opt, std::atomic<bool>& stop) {
  // Everything that can be wrong in the input is checked before anything runs.
  atc::check_seed_span(opt.seed, opt.simulations);
  const auto sector = std::make_shared<const atc::Sector>(
      atc::apply_overrides(atc::load_scenario(opt.scenario.scenario), opt.scenario.overrides));
  for (const std::string& note : sector->scenario().import_notes) std::cerr << "atc_run: " << note << "\n";
  const atc::PolicyBundle policy = atc::make_policy(opt.policy);
  const atc::PolicyFactory& factory = policy.factory;

  atc::EpisodeConfig config;
  config.record_tracks = opt.record_tracks;
  config.observation = policy.observation;
  config.surveillance = atc::wire::surveillance_from_profile(opt.qos);
  atc::RunDescription run{"atc_run", opt.policy.name, policy.details,
                          atc::describe(config.surveillance) + " (QoS " + atc::display_path(opt.qos) + ")", opt.seed, opt.simulations};

  atc::prepare_output_dir(opt.out_dir, "--out");  // before the simulations, not after them
  if (!opt.export_scn.empty()) {
    // The traffic is a function of (scenario, seed): known before anything flies.
    const std::vector<atc::SpawnEvent> traffic = atc::make_spawn_schedule(sector->scenario(), opt.seed);
    const std::string comment = "BlueSky scenario written by atc_run: scenario " + sector->scenario().name + " (" +
                                atc::display_path(sector->scenario().source) + "), simulation 0 (seed " +
                                std::to_string(opt.seed) + ")";
    atc::write_file_atomically(opt.export_scn, atc::export_bluesky_scn(*sector, traffic, comment));
    std::cerr << "atc_run: wrote the traffic of simulation 0 (seed " << opt.seed << "), " << traffic.size()
              << " aircraft on " << sector->routes().size() << " routes, to " << opt.export_scn << "\n";
  }
  std::vector<atc::SimulationResult> results(static_cast<std::size_t>(opt.simulations));
  std::vector<std::string> errors(results.size());
  std::atomic<int> done{0};
  atc::ProgressBar bar("simulations", opt.simulations, !opt.quiet);
  const int jobs = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency());
  std::vector<std::unique_ptr<atc::Policy>> instances(static_cast<std::size_t>(std::max(1, jobs)));  // one per worker
  atc::parallel_for(opt.simulations, jobs, [&](int worker, int i) {
    auto& instance = instances[static_cast<std::size_t>(worker)];
    if (!instance) instance = factory();
    try {
      results[static_cast<std::size_t>(i)] =
          atc::run_simulation(sector, opt.seed + static_cast<std::uint64_t>(i), i, *instance, config);
      ++done;
    } catch (const std::exception& e) {
      errors[static_cast<std::size_t>(i)] = e.what();
      stop.store(true);
    }
    bar.advance(1);
  }, &stop);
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
  std::string files;
  try {
    files = atc::write_run_outputs(opt.out_dir, *sector, run, results);
  } catch (const std::exception& e) {  // a full disk, say: not bad input (2), a failed run
    std::cerr << "atc_run: " << e.what() << "\n";
    return 1;
  }
  std::cout << atc::format_summary(*sector, run, atc::summarize_run(results));
  std::cout << "results: " << opt.out_dir << "/ (" << files << ")\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{"atc_run: fly K simulations of a sector in one process and tabulate the scores.\n"
               "Example: atc_run --case B --policy mvp --sims 50 --out runs/b_mvp"};
  atc::add_scenario_options(app, opt.scenario);
  atc::add_policy_options(app, opt.policy);
  app.add_option("--sims", opt.simulations, "Number of simulations")->check(CLI::Range(1, 1000000));
  atc::add_seed_option(app, opt.seed, "Seed of the first simulation; simulation i uses seed + i");
  app.add_option("--jobs", opt.jobs, "Worker threads (default: all cores)")->check(CLI::Range(0, 256));
  app.add_option("--out", opt.out_dir, "Output directory (created; files in it are replaced atomically)")->required();
  std::string qos;
  atc::wire::add_qos_option(app, qos, std::string("QoS profile whose surveillance properties apply (default $") +
                                   atc::wire::kQosEnvVar + " or deploy/qos/clean.xml)");
  app.add_flag("--record-tracks", opt.record_tracks, "Also write tracks.csv (positions every step)");
  app.add_flag("--quiet", opt.quiet, "No progress bar");
  app.add_option("--export-scn", opt.export_scn,
                 "Also write the traffic of the first simulation (creation times, routes, speeds) as a BlueSky "
                 "scenario FILE, to fly the same traffic in BlueSky");
  atc::add_data_dir_option(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  opt.qos = atc::wire::resolve_qos_profile(qos);
  std::atomic<bool>& stop = atc::stop_on_signals();  // set by SIGINT/SIGTERM; workers finish their simulation and stop
  try {
    return run(opt, stop);
  } catch (const atc::ScenarioError& e) {
    std::cerr << "atc_run: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "atc_run: " << e.what() << "\n";
  }
  return 2;
}
