#include "tools/experiment/output_choice.h"

#include <filesystem>

#include "tools/experiment/cell_runner.h"

namespace atc {

std::string cells_made_otherwise(const ExperimentSpec& spec, const std::string& out_dir, int jobs, EventLoop& loop) {
  const CellRunner runner(spec, out_dir, jobs, loop);
  std::string first;
  int count = 0;
  for (const Cell& c : spec.cells()) {
    const std::string d = runner.made_otherwise(c);
    if (d.empty()) continue;
    if (count++ == 0) first = c.name() + ": " + d;
  }
  if (count > 1) first += "; and " + std::to_string(count - 1) + " more";
  return first;
}

std::string fresh_output_dir(const ExperimentSpec& spec, const std::string& base, int jobs, EventLoop& loop) {
  std::string candidate = base;
  for (int i = 2; std::filesystem::exists(candidate) && !cells_made_otherwise(spec, candidate, jobs, loop).empty(); ++i) {
    candidate = base + "-" + std::to_string(i);
  }
  return candidate;
}

}  // namespace atc
