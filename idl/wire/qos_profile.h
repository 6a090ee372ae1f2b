#pragma once
/// @file
/// The QoS profile file every process loads: which one, loading it, and the
/// surveillance model its state-reader profile configures.

#include <stdexcept>
#include <string>

#include "airspace_sim/surveillance/surveillance_model.h"

namespace atc::wire {

class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The environment variable that selects a profile when --qos is not given.
inline constexpr const char* kQosEnvVar = "ATC_QOS_PROFILE";

/// `option` if set, else $ATC_QOS_PROFILE, else deploy/qos/clean.xml.
std::string resolve_qos_profile(const std::string& option);

/// Loads `path` into Fast DDS (a second load of the same path is a no-op).
/// Throws WireError naming the file if it is missing or Fast DDS rejects it,
/// or if it lacks one of the runtime's profiles.
void load_qos_profile(const std::string& path);

/// The surveillance model of the "radar_sweep_reader" profile in the file
/// `path` itself (not Fast DDS's registry, where the first file loaded would
/// win), without creating any DDS entity. The in-process runner and the
/// experiment tool use this; agents read the same properties from their
/// reader's QoS. Throws WireError.
SurveillanceModel surveillance_from_profile(const std::string& path);

}  // namespace atc::wire
