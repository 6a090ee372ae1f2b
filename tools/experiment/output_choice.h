#pragma once
/// @file
/// Where atc_experiment writes. Beside the experiment file by default, but
/// never over cells made otherwise (another machine's ISA level, another
/// model or revision): without --update such an experiment goes to a fresh
/// directory, so rerunning a committed experiment elsewhere cannot change it.

#include <string>

#include "supervisor/process/event_loop.h"
#include "tools/experiment/experiment_spec.h"

namespace atc {

/// "" if no finished cell in `out_dir` was made otherwise; else the first
/// such cell and what differs, and how many more there are.
std::string cells_made_otherwise(const ExperimentSpec& spec, const std::string& out_dir, int jobs, EventLoop& loop);

/// `base` if it does not exist yet or holds no cell made otherwise (an
/// earlier, perhaps interrupted run of the same: it resumes), else the first
/// of base-2, base-3 ... that is so.
std::string fresh_output_dir(const ExperimentSpec& spec, const std::string& base, int jobs, EventLoop& loop);

}  // namespace atc
