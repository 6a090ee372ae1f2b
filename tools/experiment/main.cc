// atc_experiment: runs an experiment file's grid of cells (resumably),
// then writes its tables, paired comparisons and plots.
//
//   atc_experiment my/experiment.yaml                # writes beside the file
//   atc_experiment results/unseen/experiment.yaml    # made elsewhere: writes to a fresh runs/unseen
//   atc_experiment results/unseen/experiment.yaml --update   # recomputes there what was made otherwise
//   atc_experiment --verify results/unseen/experiment.yaml --sample 3

#include <CLI/CLI.hpp>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <thread>

#include "tools/experiment/cell_runner.h"
#include "tools/experiment/report.h"
#include "tools/experiment/output_choice.h"
#include "tools/experiment/verify.h"
#include "airspace_sim/cli/data_dir_option.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/output_dir.h"
#include "airspace_sim/util/stop_signal.h"

int main(int argc, char** argv) {
  std::string file, out;
  int jobs = 0, sample = 0;
  bool quiet = false, no_plots = false, update = false, verify = false;
  CLI::App app{"atc_experiment: a grid of cases x densities x surveillance profiles x policies, each cell the same\n"
               "seeded simulations; tables with 95% CIs, paired tests against the reference policy, plots.\n"
               "Interrupted runs resume: finished cells are kept, an unfinished cell is run again."};
  app.add_option("file", file, "Experiment file (YAML, see results/README.md)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "Output directory (default: the experiment file's directory)");
  app.add_option("--jobs", jobs, "Threads for in-process cells (default: all cores)")->check(CLI::Range(0, 256));
  app.add_flag("--no-plots", no_plots, "Skip the gnuplot pictures");
  app.add_flag("--quiet", quiet, "No progress bar");
  auto* update_flag = app.add_flag("--update", update,
                                   "Recompute in place the cells of the output directory whose numbers were made "
                                   "otherwise (another ISA level, model, revision); without it they are never "
                                   "overwritten");
  auto* verify_flag = app.add_flag("--verify", verify,
                                   "Recompute the cells into a scratch directory and compare them with the "
                                   "committed ones (the output directory); writes nothing there");
  app.add_option("--sample", sample, "--verify: recompute N cells spread over the grid (default: all)")
      ->check(CLI::Range(1, 100000))
      ->needs(verify_flag);
  verify_flag->excludes(update_flag);
  atc::add_data_dir_option(app);
  CLI11_PARSE(app, argc, argv);
  const bool out_given = !out.empty();
  if (out.empty()) out = std::filesystem::path(file).parent_path().string();
  if (out.empty()) out = ".";
  std::atomic<bool>& stop = atc::stop_on_signals();  // SIGINT/SIGTERM: finish nothing half-way; rerun to resume
  try {
    const atc::ExperimentSpec spec = atc::load_experiment(file);
    const std::vector<atc::Cell> cells = spec.cells();
    atc::EventLoop loop(stop);  // the process's one loop: signals, a cell's end
    const int threads = jobs > 0 ? jobs : static_cast<int>(std::thread::hardware_concurrency());
    if (verify) return atc::verify_experiment(spec, {out, sample, threads, quiet}, loop, std::cout);
    if (!update) {
      // Cells made otherwise are never overwritten unasked.
      const std::string conflict = atc::cells_made_otherwise(spec, out, threads, loop);
      if (!conflict.empty() && out_given) {
        std::cerr << "atc_experiment: " << out << " holds cells made otherwise (" << conflict
                  << "): --update recomputes them there, or choose another --out\n";
        return 2;
      }
      if (!conflict.empty()) {
        const std::string fresh = atc::fresh_output_dir(spec, "runs/" + spec.name, threads, loop);
        std::cerr << "atc_experiment: " << out << " holds cells made otherwise (" << conflict << "); writing to "
                  << fresh << " instead (--update recomputes them there)\n";
        out = fresh;
      }
    }
    atc::prepare_output_dir(out, "--out");
    atc::CellRunner runner(spec, out, threads, loop);
    int already = 0;
    for (const atc::Cell& c : cells) already += runner.finished(c) ? 1 : 0;
    std::cerr << "atc_experiment " << spec.name << ": " << cells.size() << " cells x " << spec.simulations
              << " simulations" << (already ? ", " + std::to_string(already) + " finished before" : "") << "\n";
    atc::ProgressBar bar("simulations", static_cast<long>(cells.size()) * spec.simulations, !quiet);
    std::vector<atc::CellRecord> records;
    for (const atc::Cell& c : cells) {
      std::optional<atc::CellRecord> r = runner.run(c, bar);
      if (!r) {
        bar.finish();
        std::cerr << "atc_experiment: interrupted in " << c.name() << "; finished cells are kept, rerun to resume\n";
        return 130;
      }
      records.push_back(std::move(*r));
    }
    bar.finish();
    atc::write_report(spec, records, out);
    if (!no_plots && !atc::render_plots(out)) std::cerr << "atc_experiment: gnuplot missing or failed; no pictures\n";
    std::cout << atc::read_file(out + "/table.md") << "\n" << atc::read_file(out + "/comparisons.md");
    std::cout << "\nresults: " << out << "/table.md, table.csv, comparisons.md, cells/, plots/\n";
    return 0;
  } catch (const atc::ScenarioError& e) {
    std::cerr << "atc_experiment: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "atc_experiment: " << e.what() << "\n";
    return 1;
  }
}
