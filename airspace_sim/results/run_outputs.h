#pragma once
/// @file
/// What a run writes: per-simulation results, per-aircraft outcomes, the
/// separation-violation log (BlueSky style: "# " header lines, comma
/// separated, sim time first), a JSON summary and the printed table. The
/// files are written as one set (staged, then moved into place, see
/// run_outputs.cc): a failure such as a full disk leaves the previous set
/// untouched, and an output directory never holds a half-written file;
/// nothing in them depends on wall time, so the same run gives
/// byte-identical files.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "airspace_sim/episode/simulation_result.h"
#include "airspace_sim/sector/sector.h"
#include "airspace_sim/stats/summary_stats.h"

namespace atc {

/// What was run, recorded in every output file.
struct RunDescription {
  std::string tool;            // "atc_run", "supervisor", ...
  std::string policy;          // catalog name
  std::string policy_details;  // parameters, model id
  std::string surveillance;    // describe(SurveillanceModel) and its source
  std::uint64_t first_seed = 0;
  int simulations = 0;
};

struct RunSummary {
  MeanCi score;
  MeanCi los_events;
  MeanCi lost_separation;
  MeanCi speed_changes;
  MeanCi flight_time_s;
  MeanCi holds_forced;
  long total_aircraft = 0;
  long total_score = 0;
  long total_los_events = 0;
  long total_speed_changes = 0;
  long total_samples_rejected = 0;
  double aircraft_per_sim = 0.0;
};

RunSummary summarize_run(std::span<const SimulationResult> results);

/// The table printed at the end of a run.
std::string format_summary(const Sector& sector, const RunDescription& run, const RunSummary& summary);

/// Writes simulations.csv, aircraft.csv, separation_violations.log,
/// tracks.csv (when tracks were recorded; else an earlier one is removed),
/// summary.txt and summary.json into `dir`, creating it, as one set: either
/// all of them replace the previous set, or (on error) none does. Returns the
/// names written ("simulations.csv, ..."), for the line that tells the user.
/// Throws std::runtime_error naming the file on failure.
std::string write_run_outputs(const std::string& dir, const Sector& sector, const RunDescription& run,
                              std::span<const SimulationResult> results);

/// The separation-violation log lines of `results` (header included).
std::string format_violation_log(const Sector& sector, const RunDescription& run,
                                 std::span<const SimulationResult> results);

}  // namespace atc
