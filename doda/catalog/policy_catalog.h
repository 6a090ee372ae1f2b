#pragma once
/// @file
/// Every policy selectable by name, learned or not: the one place the
/// runner, the experiment command and the aircraft_agent process turn a
/// policy name and its options into policy instances.

#include <string>
#include <vector>

#include "airspace_sim/policy/policy.h"

namespace atc {

struct PolicyOptions {
  std::string name = "hold";  // one of policy_names()
};

/// The known names, in the order --help lists them.
std::vector<std::string> policy_names();

/// A factory of instances of the named policy. Throws std::invalid_argument
/// naming the unknown policy and the known ones.
PolicyFactory make_policy_factory(const PolicyOptions& options);

/// Parameters in force, for summaries ("" for parameterless policies).
std::string describe_policy(const PolicyOptions& options);

}  // namespace atc
