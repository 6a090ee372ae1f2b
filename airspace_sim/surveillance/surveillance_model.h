#pragma once
/// @file
/// The surveillance error model: what separates the traffic an aircraft sees
/// from the truth. Configured by the properties of the state topic's QoS
/// profile (see deploy/qos/README.md) or directly by the in-process runner;
/// every error is drawn from (seed, observed aircraft, measurement step), so
/// all observers see the same error, in any process.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace atc {

struct SurveillanceModel {
  double position_sigma_m = 0.0;  // Gaussian error, along and across track
  double speed_sigma_mps = 0.0;   // Gaussian error of the reported TAS
  double loss_probability = 0.0;  // chance a report never arrives
  int delay_updates = 0;          // reports are this many radar updates old
  int max_coast_updates = 5;      // a missing track is dead-reckoned this long, then dropped
  std::uint64_t seed = 0;         // mixed with the simulation seed

  bool is_perfect() const {
    return position_sigma_m == 0.0 && speed_sigma_mps == 0.0 && loss_probability == 0.0 &&
           delay_updates == 0;
  }
  bool operator==(const SurveillanceModel&) const = default;
};

/// Property names in a QoS profile, with the prefix "atc.surveillance.".
inline constexpr const char* kSurveillancePropertyPrefix = "atc.surveillance.";

/// Builds the model from (name, value) properties; names without the prefix
/// are ignored. Throws std::invalid_argument naming the property and the
/// problem for an unknown atc.surveillance.* name or a bad or out-of-range value.
SurveillanceModel surveillance_from_properties(
    const std::vector<std::pair<std::string, std::string>>& properties);

/// The model as (name, value) properties, the inverse of the above.
std::vector<std::pair<std::string, std::string>> surveillance_to_properties(const SurveillanceModel& m);

/// One line for summaries: "position 150 m, speed 2 m/s, loss 0.05, delay 1, coast 5, seed 7"
/// or "perfect".
std::string describe(const SurveillanceModel& m);

}  // namespace atc
