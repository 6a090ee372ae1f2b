#pragma once
/// @file
/// Running the cells of an experiment. A cell's directory holds the usual
/// run outputs (simulations.csv, aircraft.csv, the violation log, summary)
/// and, written last, cell.json: the per-simulation figures and the cell's
/// fingerprint (what changes its numbers, fingerprint.h) and what it was
/// made with. A cell whose cell.json matches is finished and never rerun;
/// an interrupted cell left no cell.json, so it runs again from the start.
/// Every file is written atomically: nothing is ever half-written.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "airspace_sim/episode/simulation_result.h"
#include "tools/experiment/experiment_spec.h"
#include "airspace_sim/sector/sector.h"
#include "airspace_sim/util/progress_bar.h"
#include "supervisor/process/event_loop.h"

namespace atc {

/// What reports need of a finished cell.
struct CellRecord {
  Cell cell;
  std::string policy_details;
  std::string surveillance;
  std::vector<std::uint64_t> seeds;
  std::vector<double> score, los_events, speed_changes, flight_time_s;
};

class CellRunner final {
 public:
  /// Cells wait on `loop` (a distributed cell's supervisor exit, an
  /// in-process cell's pool finishing, SIGINT/SIGTERM).
  CellRunner(const ExperimentSpec& spec, std::string out_dir, int jobs, EventLoop& loop);

  /// The finished record of `cell`, running it first unless its directory
  /// already holds one with the same fingerprint. nullopt if interrupted.
  /// Throws std::runtime_error if a simulation fails.
  std::optional<CellRecord> run(const Cell& cell, ProgressBar& bar);

  /// The record of a finished cell, if its directory holds one that matches.
  std::optional<CellRecord> finished(const Cell& cell) const;

  /// "" unless the directory holds a finished cell whose numbers were made
  /// otherwise (another ISA level, model, revision ...): then what differs.
  std::string made_otherwise(const Cell& cell) const;

  std::string cell_dir(const Cell& cell) const;

 private:
  std::string fingerprint(const Cell& cell) const;
  bool run_in_process(const Cell& cell, ProgressBar& bar);
  bool run_distributed(const Cell& cell, ProgressBar& bar);
  CellRecord record_from_outputs(const Cell& cell) const;
  static void write_trajectory(const std::string& path, const Sector& sector, const SimulationResult& result);

  const ExperimentSpec& spec_;
  std::string out_dir_;
  int jobs_;
  EventLoop& loop_;
  const std::atomic<bool>& stop_;
  std::string model_id_;
};

}  // namespace atc
