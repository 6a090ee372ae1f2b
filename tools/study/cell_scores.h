#pragma once
/// @file
/// The per-simulation scores of one finished experiment cell, read back from
/// the files atc_experiment writes (cells/NAME/summary.json for what the
/// cell is, simulations.csv for its seeds and scores), so a study can pair
/// cells of several experiments by seed.

#include <cstdint>
#include <string>
#include <vector>

namespace atc::study {

struct CellScores {
  std::string scenario;  // "case_b"
  std::string density;   // "default"
  std::string policy;    // "da+do"
  std::string surveillance;
  std::vector<std::uint64_t> seeds;
  std::vector<double> score;  // aircraft that exited safely, per simulation
};

/// Every finished cell of an experiment's output directory (DIR/cells/*),
/// sorted by cell directory name. Throws std::runtime_error naming the file
/// and what is wrong (no cells/, a cell without its files, a bad row).
std::vector<CellScores> read_experiment_cells(const std::string& experiment_dir);

/// Short case label: "case_b" -> "B"; other names as they are.
std::string case_label(const std::string& scenario);

}  // namespace atc::study
