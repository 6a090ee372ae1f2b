#include "airspace_sim/results/bluesky_export.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "airspace_sim/util/format.h"

namespace atc {
namespace {

/// The shortest text that reads back as exactly `v`.
std::string exact(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : fmt("%.17g", v);
}

/// BlueSky's time stamp HH:MM:SS.ss.
std::string time_stamp(double t_s) {
  const long centis = std::lround(t_s * 100.0);
  return fmt("%02ld:%02ld:%02ld.%02ld", centis / 360000, centis / 6000 % 60, centis / 100 % 60, centis % 100);
}

}  // namespace

std::string export_bluesky_scn(const Sector& sector, std::span<const SpawnEvent> schedule, const std::string& comment) {
  const Scenario& s = sector.scenario();
  std::string out = "# " + comment + "\n";
  out += fmt("# %zu aircraft on %d routes, all %s at %s ft; a route's exit is its DEFWPT.\n", schedule.size(),
             sector.routes().size(), s.aircraft.type.c_str(), exact(s.aircraft.altitude_ft).c_str());
  out += fmt("# Here: loss of separation under %s nm (BlueSky: ZONER %s), an aircraft within %s nm of its exit\n",
             exact(s.separation.los_nm).c_str(), exact(s.separation.los_nm).c_str(), exact(s.separation.exit_nm).c_str());
  out += "# has left; speed is the only manoeuvre. Conflict detection and resolution are BlueSky's settings\n";
  out += "# (e.g. ASAS ON, RESO MVP, RMETHH SPD), not part of this file.\n";
  for (int i = 0; i < sector.routes().size(); ++i) {
    const RouteSpec& r = s.routes[static_cast<std::size_t>(i)];
    // BlueSky splits its arguments at blanks and commas; '#' and '>' start a comment and end a time stamp.
    if (r.name.empty() || r.name.find_first_of(" \t,#>") != std::string::npos) {
      throw std::invalid_argument("route name '" + r.name + "' cannot be a BlueSky waypoint name (no blank, ',', '#', '>')");
    }
    out += "00:00:00.00>DEFWPT " + r.name + "," + exact(r.exit.lat_deg) + "," + exact(r.exit.lon_deg) + "\n";
  }
  const int width = schedule.size() > 1000 ? static_cast<int>(std::to_string(schedule.size() - 1).size()) : 3;
  for (const SpawnEvent& e : schedule) {
    const RouteSpec& r = s.routes[static_cast<std::size_t>(e.route)];
    const ScheduledFlight* given = e.id < s.traffic.schedule.size() ? &s.traffic.schedule[e.id] : nullptr;
    const std::string callsign =
        given && !given->callsign.empty() ? given->callsign : fmt("AC%0*u", width, static_cast<unsigned>(e.id));
    const double cas_kts = given && given->cas_kts ? *given->cas_kts : s.aircraft.initial_cas_kts;
    const std::string t = time_stamp(e.t_s);
    out += t + ">CRE " + callsign + "," + s.aircraft.type + "," + exact(r.start.lat_deg) + "," +
           exact(r.start.lon_deg) + "," + fmt("%.2f", sector.routes().route(e.route).heading_deg) + "," +
           exact(s.aircraft.altitude_ft) + "," + exact(cas_kts) + "\n";
    out += t + ">ADDWPT " + callsign + " " + r.name + "\n";
  }
  return out;
}

}  // namespace atc
