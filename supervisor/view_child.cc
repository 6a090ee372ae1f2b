#include "supervisor/view_child.h"

#include <boost/asio/ip/address.hpp>
#include <charconv>

#include "airspace_sim/util/format.h"

namespace atc {
namespace {

struct HostPort {
  std::string host = "127.0.0.1";
  std::string port;
};

HostPort split(const std::string& text) {
  HostPort hp;
  hp.port = text;
  if (!text.empty() && text.front() == '[') {
    const auto close = text.find("]:");
    if (close != std::string::npos) {
      hp.host = text.substr(1, close - 1);
      hp.port = text.substr(close + 2);
    }
  } else if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    hp.host = text.substr(0, colon);
    hp.port = text.substr(colon + 1);
  }
  return hp;
}

}  // namespace

std::string check_view_address(const std::string& text) {
  const HostPort hp = split(text);
  unsigned port = 0;
  const auto [end, ec] = std::from_chars(hp.port.data(), hp.port.data() + hp.port.size(), port);
  if (hp.port.empty() || ec != std::errc() || end != hp.port.data() + hp.port.size() || port < 1 || port > 65535) {
    return "'" + text + "': expected [ADDR:]PORT with PORT 1..65535";
  }
  boost::system::error_code bad;
  boost::asio::ip::make_address(hp.host, bad);
  if (bad) return "'" + text + "': '" + hp.host + "' is not an IP address";
  return {};
}

std::string view_url(const std::string& text) {
  const HostPort hp = split(text);
  const bool v6 = hp.host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + hp.host + "]" : hp.host) + ":" + hp.port + "/";
}

std::unique_ptr<ChildProcess> start_viewer(const SupervisorOptions& o) {
  std::vector<std::string> argv{build_executable("tools/view/atc_view"), "--listen", o.view};
  for (const std::string& a : o.scenario.to_args()) argv.push_back(a);
  argv.insert(argv.end(), {"--domain", std::to_string(o.domain), "--qos", o.qos, "--policy", o.policy.name, "--time-mode",
                           o.realtime ? fmt("real time x%g", o.time_scale) : "lockstep", "--stats-file",
                           o.out_dir + "/logs/view_stats.json"});
  if (!o.keystore.empty()) argv.insert(argv.end(), {"--secure", o.keystore});
  return std::make_unique<ChildProcess>(argv, o.out_dir + "/logs/view.log");
}

}  // namespace atc
