#include "supervisor/remote_launch.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace atc {
namespace {

/// `text` if it fits `bound` characters, else the reason.
std::string fitting(const std::string& text, std::size_t bound, const char* what) {
  if (text.size() > bound) {
    throw std::invalid_argument(std::string(what) + " '" + text + "' is longer than the " + std::to_string(bound) +
                                " characters a launch request carries");
  }
  return text;
}

/// A shipped case as it is, a file by its name (the launcher's directories hold it).
std::string scenario_name(const std::string& scenario) {
  const bool shipped = (scenario.size() == 1 && scenario[0] >= 'A' && scenario[0] <= 'D') || scenario.starts_with("steady:");
  return fitting(shipped ? scenario : std::filesystem::path(scenario).filename().string(), 64, "scenario");
}

msg::LaunchRun run_of(const SupervisorOptions& o, int index, std::uint64_t seed) {
  msg::LaunchRun r;
  r.simulation_index(static_cast<std::uint32_t>(index));
  r.seed(seed);
  r.scenario(scenario_name(o.scenario.scenario));
  const ScenarioOverrides& v = o.scenario.overrides;
  r.density(msg::DENSITY_OF_SCENARIO);
  if (v.density) {
    // apply_overrides() checked the name when the supervisor started.
    r.density(*v.density == "high" ? msg::DENSITY_HIGH : *v.density == "low" ? msg::DENSITY_LOW : msg::DENSITY_DEFAULT);
  } else if (v.interarrival) {  // "MIN:MAX", checked likewise
    const std::size_t colon = v.interarrival->find(':');
    r.density(msg::DENSITY_CUSTOM);
    r.interarrival_min_s(std::strtod(v.interarrival->substr(0, colon).c_str(), nullptr));
    r.interarrival_max_s(std::strtod(v.interarrival->substr(colon + 1).c_str(), nullptr));
  }
  if (v.aircraft) r.aircraft(static_cast<std::uint32_t>(*v.aircraft));
  r.on_los(!v.on_los ? msg::ON_LOS_OF_SCENARIO : *v.on_los == "continue" ? msg::ON_LOS_CONTINUE : msg::ON_LOS_REMOVE);
  r.time_mode(o.realtime ? msg::TIME_REALTIME : msg::TIME_LOCKSTEP);
  r.time_scale(o.realtime ? o.time_scale : 1.0);
  return r;
}

}  // namespace

RemoteParameters remote_simulator_parameters(const SupervisorOptions& o, int index, std::uint64_t seed,
                                             double step_timeout_s) {
  RemoteParameters p;
  p.run = run_of(o, index, seed);
  p.simulator.advisory_timeout_s(step_timeout_s);
  p.simulator.supervisor_pid(static_cast<std::uint32_t>(::getpid()));
  p.simulator.write_stats(o.sim_stats);
  return p;
}

RemoteParameters remote_agent_parameters(const SupervisorOptions& o, int index, std::uint64_t seed, std::uint32_t sim_pid,
                                         double deadline_s, double first_sweep_timeout_s,
                                         double sweep_gap_timeout_s) {
  RemoteParameters p;
  p.run = run_of(o, index, seed);
  msg::LaunchAgent& a = p.agent;
  a.sim_pid(sim_pid);
  a.policy(fitting(o.policy.name, 32, "policy"));
  if (!o.policy.model_path.empty()) a.model(fitting(std::filesystem::path(o.policy.model_path).filename().string(), 128, "model"));
  a.doda_n(static_cast<std::uint32_t>(o.policy.doda.dropout_passes));
  a.doda_m(static_cast<std::uint32_t>(o.policy.doda.disturbed_states));
  a.doda_p(o.policy.doda.dropout_p);
  a.doda_a(o.policy.doda.noise_amplitude);
  a.doda_action(o.policy.doda.action == doda::ActionRule::kArgmax ? msg::DODA_ACTION_ARGMAX : msg::DODA_ACTION_SAMPLE);
  a.doda_vote(o.policy.doda.vote == doda::VoteRule::kSoft ? msg::DODA_VOTE_SOFT : msg::DODA_VOTE_HARD);
  a.deadline_s(deadline_s);
  a.first_sweep_timeout_s(first_sweep_timeout_s);
  a.sweep_gap_timeout_s(sweep_gap_timeout_s);
  a.write_trace(o.agent_traces);
  return p;
}

}  // namespace atc
