#pragma once
/// @file
/// Every policy selectable by name, learned or not: the one place the
/// runner, the experiment command and the aircraft_agent process turn a
/// policy name and its options into policy instances.

#include <string>
#include <vector>

#include "airspace_sim/observation/observation.h"
#include "airspace_sim/policy/policy.h"
#include "doda/voting/doda_config.h"

namespace atc {

struct PolicyOptions {
  std::string name = "hold";   // one of policy_names()
  std::string model_path;      // learned policies; empty = the shipped model
  doda::DodaConfig doda;       // n, m, p, a (mode comes from the name)
};

/// The known names, in the order --help lists them.
std::vector<std::string> policy_names();

/// Whether the named policy uses the network (and so a model file).
bool is_learned(const std::string& name);

/// A policy ready to make instances, with what describes it.
struct PolicyBundle {
  PolicyFactory factory;
  std::string details;             // parameters in force, model id
  ObservationConfig observation;   // the observation the policy expects
};

/// Loads what the named policy needs (the model file for learned ones).
/// Throws std::invalid_argument for an unknown name or bad DODA parameter,
/// nn::ModelError for a bad model file.
PolicyBundle make_policy(const PolicyOptions& options);

/// Convenience: make_policy(options).factory.
PolicyFactory make_policy_factory(const PolicyOptions& options);

}  // namespace atc
