#include "airspace_sim/surveillance/surveillance_model.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace atc {
namespace {

double parse_number(const std::string& name, const std::string& value, double lo, double hi) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size() || errno == ERANGE || !std::isfinite(v)) {
    throw std::invalid_argument("property " + name + ": expected a number, got '" + value + "'");
  }
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << "property " << name << ": " << value << " is outside [" << lo << ", " << hi << "]";
    throw std::invalid_argument(msg.str());
  }
  return v;
}

std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

SurveillanceModel surveillance_from_properties(
    const std::vector<std::pair<std::string, std::string>>& properties) {
  SurveillanceModel m;
  const std::string prefix = kSurveillancePropertyPrefix;
  for (const auto& [name, value] : properties) {
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string key = name.substr(prefix.size());
    if (key == "position_sigma_m") {
      m.position_sigma_m = parse_number(name, value, 0.0, 50000.0);
    } else if (key == "speed_sigma_mps") {
      m.speed_sigma_mps = parse_number(name, value, 0.0, 100.0);
    } else if (key == "loss_probability") {
      m.loss_probability = parse_number(name, value, 0.0, 1.0);
    } else if (key == "delay_updates") {
      const double v = parse_number(name, value, 0.0, 100.0);
      if (v != std::floor(v)) throw std::invalid_argument("property " + name + ": expected a whole number of updates, got '" + value + "'");
      m.delay_updates = static_cast<int>(v);
    } else if (key == "max_coast_updates") {
      const double v = parse_number(name, value, 0.0, 100.0);
      if (v != std::floor(v)) throw std::invalid_argument("property " + name + ": expected a whole number of updates, got '" + value + "'");
      m.max_coast_updates = static_cast<int>(v);
    } else if (key == "seed") {
      m.seed = static_cast<std::uint64_t>(parse_number(name, value, 0.0, 9007199254740992.0));
    } else {
      throw std::invalid_argument("property " + name +
                                  ": unknown (known: position_sigma_m, speed_sigma_mps, "
                                  "loss_probability, delay_updates, max_coast_updates, seed)");
    }
  }
  return m;
}

std::vector<std::pair<std::string, std::string>> surveillance_to_properties(const SurveillanceModel& m) {
  const std::string p = kSurveillancePropertyPrefix;
  return {{p + "position_sigma_m", text(m.position_sigma_m)},
          {p + "speed_sigma_mps", text(m.speed_sigma_mps)},
          {p + "loss_probability", text(m.loss_probability)},
          {p + "delay_updates", std::to_string(m.delay_updates)},
          {p + "max_coast_updates", std::to_string(m.max_coast_updates)},
          {p + "seed", std::to_string(m.seed)}};
}

std::string describe(const SurveillanceModel& m) {
  if (m.is_perfect()) return "perfect";
  std::ostringstream s;
  s << "position " << m.position_sigma_m << " m, speed " << m.speed_sigma_mps << " m/s, loss "
    << m.loss_probability << ", delay " << m.delay_updates << " updates, coast "
    << m.max_coast_updates << " updates, seed " << m.seed;
  return s.str();
}

}  // namespace atc
