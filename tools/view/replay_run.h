#pragma once
/// @file
/// A finished run read back from its directory, as the frames the page
/// shows: tracks.csv (positions each step, written with --record-tracks by
/// atc_run and the supervisor alike), separation_violations.log (the
/// losses), aircraft.csv (exits, hence the score so far) and summary.json
/// (scenario, policy, surveillance). tracks.csv has no CAS or advisory:
/// the CAS is computed from the recorded TAS at the scenario's altitude
/// (ISA), and the advisory shown is the speed change since the previous
/// step (slowing, holding, speeding up), as the live view shows the
/// acceleration of the radar report.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "airspace_sim/sector/sector.h"
#include "tools/view/scene.h"

namespace atc::view {

struct ReplaySimulation {
  int sim = 0;
  std::int64_t first_step = 0;
  std::vector<SceneFrame> frames;  // steps first_step, first_step + 1, ...
  std::vector<std::int64_t> loss_steps;
  std::int64_t last_step() const { return first_step + static_cast<std::int64_t>(frames.size()) - 1; }
};

struct ReplayRun {
  std::string dir;
  std::shared_ptr<const Sector> sector;
  std::string policy;        // from summary.json ("" if absent)
  std::string surveillance;  // likewise
  std::string tool;
  std::vector<ReplaySimulation> simulations;  // ascending by sim index
};

/// Reads `dir`. The sector is the one summary.json names unless `scenario`
/// ("" : from the files) says which (--case). Throws std::runtime_error
/// naming the file and line of anything missing or malformed.
ReplayRun load_replay_run(const std::string& dir, const std::string& scenario = "");

}  // namespace atc::view
