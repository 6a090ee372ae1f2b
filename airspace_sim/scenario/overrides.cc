#include "airspace_sim/scenario/overrides.h"

#include <cmath>
#include <cstdlib>

#include "airspace_sim/scenario/density.h"
#include "airspace_sim/scenario/on_los.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/validate.h"

namespace atc {
namespace {

[[noreturn]] void fail(const std::string& option, const std::string& message) {
  throw ScenarioError({{"", 0, 0, option, message}});
}

double parse_seconds(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    fail(option, "expected MIN:MAX in seconds, got a bad number '" + text + "'");
  }
  return v;
}

}  // namespace

Scenario apply_overrides(Scenario s, const ScenarioOverrides& o) {
  if (o.density && o.interarrival) fail("--density", "give either --density or --interarrival, not both");
  if (!s.traffic.schedule.empty()) {
    for (const auto& [given, option] : {std::pair{o.density.has_value(), "--density"},
                                        std::pair{o.interarrival.has_value(), "--interarrival"},
                                        std::pair{o.aircraft.has_value(), "--aircraft"}}) {
      if (given) {
        fail(option, std::string("does not apply: ") + s.source + " has an explicit schedule of " +
                         std::to_string(s.traffic.schedule.size()) + " aircraft");
      }
    }
  }
  if (o.on_los) {
    const auto v = on_los_from_name(*o.on_los);
    if (!v) fail("--on-los", "unknown handling '" + *o.on_los + "' (known: remove, continue)");
    s.separation.on_los = *v;
  }
  if (o.density) {
    const auto preset = density_preset(*o.density);
    if (!preset) fail("--density", "unknown density '" + *o.density + "' (known: default, high, low)");
    s.traffic.density = *o.density;
    s.traffic.interarrival = *preset;
  }
  if (o.interarrival) {
    const auto colon = o.interarrival->find(':');
    if (colon == std::string::npos) fail("--interarrival", "expected MIN:MAX in seconds, got '" + *o.interarrival + "'");
    s.traffic.density = "custom";
    s.traffic.interarrival.min_s = parse_seconds(o.interarrival->substr(0, colon), "--interarrival");
    s.traffic.interarrival.max_s = parse_seconds(o.interarrival->substr(colon + 1), "--interarrival");
  }
  if (o.aircraft) s.traffic.total_aircraft = *o.aircraft;

  std::vector<Diagnostic> problems = check_scenario(s);
  for (Diagnostic& d : problems) {
    if (d.field.rfind("traffic.interarrival", 0) == 0 && (o.density || o.interarrival)) {
      // Name the part of MIN:MAX at fault: 0:0 gives two problems, not one line twice.
      const std::string part = d.field.ends_with(".min_s") ? " MIN" : d.field.ends_with(".max_s") ? " MAX" : "";
      d.field = o.interarrival ? "--interarrival" + part : "--density";
    } else if (d.field == "traffic.total_aircraft" && o.aircraft) {
      d.field = "--aircraft";
    } else if (d.file.empty()) {
      d.file = s.source;
    }
  }
  if (!problems.empty()) throw ScenarioError(std::move(problems));
  return s;
}

}  // namespace atc
