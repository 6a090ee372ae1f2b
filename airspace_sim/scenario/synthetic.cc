#include "airspace_sim/scenario/synthetic.h"

#include "airspace_sim/scenario/scenario_error.h"

namespace atc {

Scenario steady_traffic_scenario(int aircraft, double route_nm) {
  if (aircraft <= 0 || aircraft % 10 != 0 || aircraft > 10000) {
    throw ScenarioError({{"", 0, 0, "case", "steady:N needs N a multiple of 10 in 10..10000, got " +
                                                std::to_string(aircraft)}});
  }
  if (!(route_nm >= 50.0 && route_nm <= 900.0)) {
    throw ScenarioError({{"", 0, 0, "case", "steady:N:LEN_NM needs a route length in [50, 900] nm"}});
  }
  Scenario s;
  s.name = "steady_" + std::to_string(aircraft);
  s.description = "synthetic: " + std::to_string(aircraft) + " aircraft in the air at once";
  s.source = "steady:" + std::to_string(aircraft) + ":" + std::to_string(static_cast<int>(route_nm));
  const int routes = aircraft / 10;
  constexpr double kLatStart = 38.0;
  const double kLatExit = kLatStart + route_nm / 60.0;  // 1 degree of latitude = 60 nm
  constexpr double kLon0 = -100.0, kLonStep = 6.0 / 60.0 / 0.78;     // ~6 nm apart at 40 deg N
  s.centre = LatLon{(kLatStart + kLatExit) / 2, kLon0 + kLonStep * (routes - 1) / 2.0};
  for (int r = 0; r < routes; ++r) {
    const double lon = kLon0 + kLonStep * r;
    s.routes.push_back({"n" + std::to_string(r), {kLatStart, lon}, {kLatExit, lon}});
  }
  s.traffic.total_aircraft = aircraft;
  s.traffic.density = "custom";
  s.traffic.interarrival = {120.0, 120.0};
  return s;
}

}  // namespace atc
