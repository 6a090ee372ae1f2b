#pragma once
/// @file
/// An experiment's tables from its finished cells: table.csv and table.md
/// (mean score out of 30 with 95% CI, LoS events, speed changes, flight time
/// per cell), comparisons.csv and comparisons.md (each DODA variant against
/// the reference policy on the same seeds: mean difference with its CI,
/// paired t-test and Wilcoxon signed-rank p-values), and the gnuplot data
/// of the bar charts. Files are written atomically and depend only on the
/// cells' figures, so a rerun gives identical bytes.

#include <string>
#include <vector>

#include "tools/experiment/cell_runner.h"

namespace atc {

void write_report(const ExperimentSpec& spec, const std::vector<CellRecord>& cells, const std::string& out_dir);

/// Renders the bar charts (plots/scores_*.png) and trajectory pictures
/// (plots/trajectory_*.png) with gnuplot; returns false if gnuplot is missing.
/// Titles say in words what the chart shows ("Case B-D, default density,
/// perfect surveillance"), read from the cells' cell.json and QoS profiles;
/// bars.gp gives every policy the same colour in every chart.
bool render_plots(const std::string& out_dir);

}  // namespace atc
