#include "airspace_sim/cli/options.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace atc {
namespace {

/// A finite number in [lo, hi] (`lo_open`: in (lo, hi]); `range` names it in messages.
CLI::Validator finite_check(double lo, double hi, bool lo_open, const std::string& range) {
  return CLI::Validator(
      [=](std::string& input) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(input.c_str(), &end);
        const bool number = !input.empty() && end == input.c_str() + input.size() && std::isfinite(v);
        if (!number || v > hi || (lo_open ? v <= lo : v < lo)) {
          return "must be a finite number " + range + ", got '" + input + "'";
        }
        return {};
      },
      "FLOAT " + range);
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::vector<std::string> ScenarioChoice::to_args() const {
  std::vector<std::string> a{"--case", scenario};
  if (overrides.density) a.insert(a.end(), {"--density", *overrides.density});
  if (overrides.interarrival) a.insert(a.end(), {"--interarrival", *overrides.interarrival});
  if (overrides.aircraft) a.insert(a.end(), {"--aircraft", std::to_string(*overrides.aircraft)});
  if (overrides.on_los) a.insert(a.end(), {"--on-los", *overrides.on_los});
  return a;
}

void add_scenario_options(CLI::App& app, ScenarioChoice& c, bool required) {
  auto* opt = app.add_option("--case", c.scenario, "Shipped case A-D, steady:N, or a scenario file (.yaml, BlueSky .scn)");
  if (required) opt->required();
  app.add_option("--density", c.overrides.density, "Traffic density preset: default (3-6 min), high (2.6-3), low (6-10)");
  app.add_option("--interarrival", c.overrides.interarrival, "Custom inter-arrival interval MIN:MAX in seconds");
  app.add_option("--aircraft", c.overrides.aircraft, "Aircraft per simulation (scenario default: 30)");
  app.add_option("--on-los", c.overrides.on_los,
                 "At a loss of separation: remove both aircraft (default, the paper's) or continue flying "
                 "(each LoS episode counted once, as BlueSky counts them)")
      ->check(CLI::IsMember({"remove", "continue"}));
}

CLI::Option* add_seed_option(CLI::App& app, std::uint64_t& seed, const std::string& help, const std::string& name) {
  const CLI::Validator whole_number(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto [stop, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ec != std::errc() || stop != end) {
          return "a seed is a whole number in [0, 18446744073709551615], got '" + text + "'";
        }
        return {};
      },
      "UINT64");
  return app.add_option(name, seed, help)->check(whole_number);
}

CLI::Validator finite_in(double lo, double hi) {
  return finite_check(lo, hi, false, "in [" + number_text(lo) + ", " + number_text(hi) + "]");
}
CLI::Validator finite_positive() {
  return finite_check(0.0, std::numeric_limits<double>::max(), true, "> 0");
}
CLI::Validator finite_non_negative() {
  return finite_check(0.0, std::numeric_limits<double>::max(), false, ">= 0");
}

void check_seed_span(std::uint64_t seed, long count, const std::string& seed_option, const std::string& count_option) {
  if (count > 1 && seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(count - 1)) {
    throw std::invalid_argument(seed_option + " " + std::to_string(seed) + " with " + count_option + " " +
                                std::to_string(count) + ": seeds " + seed_option + " + i for i < " + std::to_string(count) +
                                " would pass 2^64 - 1");
  }
}

}  // namespace atc
