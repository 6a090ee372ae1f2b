#pragma once
/// @file
/// atc_experiment --verify: recomputes the cells of an experiment (all, or
/// an even sample of N) into a scratch directory and compares their files
/// line by line with the committed ones, without touching them. Per cell it
/// prints "identical" or "differs" with the first differing line, and the
/// ISA levels of the committed and the recomputed cell; a line that differs
/// only by naming the build's ISA level (summary.json) counts as identical.

#include <iosfwd>
#include <string>

#include "supervisor/process/event_loop.h"
#include "tools/experiment/experiment_spec.h"

namespace atc {

struct VerifyOptions {
  std::string committed_dir;  // the experiment's output directory
  int sample = 0;             // cells to recompute; 0: all
  int jobs = 1;               // threads of an in-process cell
  bool quiet = false;         // no progress bar
};

/// 0 if every recomputed cell is identical, 1 if one differs or none was
/// committed, 130 if interrupted. The scratch directory is removed.
int verify_experiment(const ExperimentSpec& spec, const VerifyOptions& options, EventLoop& loop, std::ostream& out);

}  // namespace atc
