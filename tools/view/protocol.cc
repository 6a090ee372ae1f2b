#include "tools/view/protocol.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "airspace_sim/geo/units.h"

namespace atc::view {
namespace {

using nlohmann::json;

/// Rounded for the wire: a page needs metres, not nanometres, and the
/// shortest round-trip print of a rounded number is short.
double r3(double v) { return std::round(v * 1000.0) / 1000.0; }
double r1(double v) { return std::round(v * 10.0) / 10.0; }

json point_nm(const Eigen::Vector2d& p_m) { return json::array({r3(units::m_to_nm(p_m.x())), r3(units::m_to_nm(p_m.y()))}); }

}  // namespace

const char* advisory_name(Advisory a) {
  switch (a) {
    case Advisory::kSlowDown: return "slow";
    case Advisory::kHold: return "hold";
    case Advisory::kSpeedUp: return "speed up";
    case Advisory::kUnknown: break;
  }
  return "";
}

std::string hello_message(const Sector& sector, const RunLabel& run, const std::vector<ReplayIndex>& replay) {
  json routes = json::array();
  for (const Route& r : sector.routes().routes()) {
    routes.push_back({{"name", r.name}, {"start_nm", point_nm(r.start_m)}, {"exit_nm", point_nm(r.exit_m)}});
  }
  json sims = json::array();
  for (const ReplayIndex& s : replay) {
    sims.push_back({{"sim", s.sim}, {"first_step", s.first_step}, {"last_step", s.last_step}, {"loss_steps", s.loss_steps}});
  }
  const Scenario& sc = sector.scenario();
  json j = {{"v", kSchemaVersion},
            {"type", "hello"},
            {"mode", run.mode},
            {"sector",
             {{"name", sc.name},
              {"routes", routes},
              {"los_nm", sc.separation.los_nm},
              {"exit_nm", sc.separation.exit_nm},
              {"lookahead_s", sc.separation.lookahead_s},
              {"decision_interval_s", sc.timing.decision_interval_s}}},
            {"run", {{"policy", run.policy}, {"qos", run.qos}, {"time_mode", run.time_mode}, {"source", run.source}}},
            {"aircraft_fields", {"id", "x_nm", "y_nm", "heading_deg", "cas_kts", "advisory", "route"}},
            {"loss_fields", {"step", "a", "b", "x_a_nm", "y_a_nm", "x_b_nm", "y_b_nm", "dist_nm"}},
            {"replay", sims},
            {"limits", {{"max_client_message_bytes", kMaxClientMessageBytes},
                        {"min_speed", kMinReplaySpeed},
                        {"max_speed", kMaxReplaySpeed}}}};
  return j.dump();
}

std::string frame_message(const SceneFrame& f) {
  json aircraft = json::array();
  for (const ShownAircraft& a : f.aircraft) {
    aircraft.push_back({a.id, r3(a.x_nm), r3(a.y_nm), r1(a.heading_deg), r1(a.cas_kts), advisory_name(a.advisory), a.route});
  }
  json conflicts = json::array();
  for (const auto& [a, b] : f.conflicts) conflicts.push_back({a, b});
  json losses = json::array();
  for (const ShownLoss& l : f.losses) {
    losses.push_back({l.step, l.a, l.b, r3(l.x_a_nm), r3(l.y_a_nm), r3(l.x_b_nm), r3(l.y_b_nm), r3(l.dist_nm)});
  }
  const json j = {{"v", kSchemaVersion},
                  {"type", "frame"},
                  {"sim", f.sim},
                  {"step", f.step},
                  {"t_s", r1(f.t_s)},
                  {"phase", f.phase},
                  {"aircraft", aircraft},
                  {"conflicts", conflicts},
                  {"losses", losses},
                  {"counts",
                   {{"in_air", f.aircraft.size()},
                    {"exits", f.exits},
                    {"los", f.losses.size()},
                    {"score", f.exits}}}};
  return j.dump();
}

std::string replay_state_message(bool playing, double speed, int sim, std::int64_t step) {
  const json j = {{"v", kSchemaVersion}, {"type", "replay_state"}, {"playing", playing},
                  {"speed", speed},      {"sim", sim},             {"step", step}};
  return j.dump();
}

std::optional<Control> parse_control(std::string_view text, std::string& error) {
  if (text.size() > kMaxClientMessageBytes) {
    error = "message of " + std::to_string(text.size()) + " bytes, more than " + std::to_string(kMaxClientMessageBytes);
    return std::nullopt;
  }
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    error = "not a JSON object";
    return std::nullopt;
  }
  const auto field = [&](const char* name) -> const json* {
    const auto it = j.find(name);
    return it == j.end() ? nullptr : &*it;
  };
  const json* v = field("v");
  if (v == nullptr || !v->is_number_integer() || v->get<long long>() != kSchemaVersion) {
    error = "\"v\" must be " + std::to_string(kSchemaVersion);
    return std::nullopt;
  }
  const json* type = field("type");
  if (type == nullptr || !type->is_string() || type->get<std::string>() != "control") {
    error = "\"type\" must be \"control\" (the only message a page may send)";
    return std::nullopt;
  }
  const json* action = field("action");
  if (action == nullptr || !action->is_string()) {
    error = "\"action\" must be play, pause, speed or seek";
    return std::nullopt;
  }
  const std::string a = action->get<std::string>();
  Control c;
  std::vector<std::string> allowed{"v", "type", "action"};
  if (a == "play") {
    c.action = Control::Action::kPlay;
  } else if (a == "pause") {
    c.action = Control::Action::kPause;
  } else if (a == "speed") {
    c.action = Control::Action::kSpeed;
    const json* value = field("value");
    if (value == nullptr || !value->is_number() || !std::isfinite(value->get<double>()) ||
        value->get<double>() < kMinReplaySpeed || value->get<double>() > kMaxReplaySpeed) {
      error = "speed: \"value\" must be a number in [" + std::to_string(kMinReplaySpeed) + ", " +
              std::to_string(kMaxReplaySpeed) + "]";
      return std::nullopt;
    }
    c.speed = value->get<double>();
    allowed.push_back("value");
  } else if (a == "seek") {
    c.action = Control::Action::kSeek;
    const json* sim = field("sim");
    const json* step = field("step");
    if (sim == nullptr || !sim->is_number_integer() || sim->get<long long>() < 0 || sim->get<long long>() > 1000000 ||
        step == nullptr || !step->is_number_integer() || step->get<long long>() < 0 ||
        step->get<long long>() > (1LL << 40)) {
      error = "seek: \"sim\" and \"step\" must be whole numbers >= 0";
      return std::nullopt;
    }
    c.sim = static_cast<int>(sim->get<long long>());
    c.step = step->get<long long>();
    allowed.insert(allowed.end(), {"sim", "step"});
  } else {
    error = "unknown action \"" + a.substr(0, 32) + "\" (play, pause, speed, seek)";
    return std::nullopt;
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      error = "unknown field \"" + it.key().substr(0, 32) + "\" in " + a;
      return std::nullopt;
    }
  }
  return c;
}

}  // namespace atc::view
