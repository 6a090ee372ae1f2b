#pragma once
/// @file
/// Command-line options shared by every program (the sector, seeds, number
/// checks), so one spelling and one check serve all of them. The policy's
/// options are in doda/catalog/policy_options.h, the DDS ones in
/// idl/wire/dds_options.h: a program links only what it uses.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "airspace_sim/scenario/overrides.h"

namespace atc {

/// Which sector, and how much traffic.
struct ScenarioChoice {
  std::string scenario;  // case A-D, steady:N, or a file
  ScenarioOverrides overrides;

  /// The flags that reproduce this choice on another command line.
  std::vector<std::string> to_args() const;
};

void add_scenario_options(CLI::App& app, ScenarioChoice& choice, bool required = true);

/// A seed option (`--seed` unless named otherwise): a whole number in
/// [0, 2^64 - 1]; CLI11 alone would read "-1" as 2^64 - 1.
CLI::Option* add_seed_option(CLI::App& app, std::uint64_t& seed, const std::string& help,
                             const std::string& name = "--seed");

/// Simulation i flies seed + i: throws std::invalid_argument if the last
/// one's seed would pass 2^64 - 1 (it would wrap round to seed 0). The
/// option names are for the message.
void check_seed_span(std::uint64_t seed, long count, const std::string& seed_option = "--seed",
                     const std::string& count_option = "--sims");

/// Checks of number options that, unlike CLI::Range, PositiveNumber and
/// NonNegativeNumber, refuse NaN and infinity (every comparison with NaN is
/// false, so those let "nan" through): finite and in [lo, hi].
CLI::Validator finite_in(double lo, double hi);
/// Finite and > 0.
CLI::Validator finite_positive();
/// Finite and >= 0.
CLI::Validator finite_non_negative();

}  // namespace atc
