// atc_view: the sector in a browser. Live, as a DDS participant of a
// running simulation (started by supervisor --view, or attached with
// --domain/--qos); or a replay of a finished run's directory (--replay).
// Serves the page over HTTP and its data over a WebSocket, on one Asio loop.
//
//   atc_view --case B --domain 0 --qos deploy/qos/clean.xml      # live, http://127.0.0.1:8080/
//   atc_view --replay runs/main --listen 8081                      # replay

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>

#include "airspace_sim/cli/config_file.h"
#include "airspace_sim/cli/options.h"
#include "airspace_sim/scenario/overrides.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/util/display_path.h"
#include "airspace_sim/util/log.h"
#include "idl/wire/dds_options.h"
#include "idl/wire/node.h"
#include "idl/wire/qos_profile.h"
#include "idl/wire/reader_events.h"
#include "supervisor/process/event_loop.h"
#include "tools/view/listen_address.h"
#include "tools/view/live_channel.h"
#include "tools/view/live_feed.h"
#include "tools/view/replay_channel.h"
#include "tools/view/replay_run.h"
#include "tools/view/view_server.h"

namespace {

struct Options {
  std::string listen = "8080";
  std::string replay_dir;
  atc::ScenarioChoice scenario;
  int domain = 0;
  std::string qos;
  std::string keystore;   // --secure: the identity atc_view of this keystore
  std::string policy;     // shown on the page
  std::string time_mode;  // shown on the page
  std::string web_dir;
  std::string stats_file;
  int max_clients = 64;
  int queue = 16;
};

void log(const std::string& m) { atc::log_line("atc_view", m); }

/// Checks a text shown on the page: short, printable.
CLI::Validator label_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.size() > 80) return "at most 80 characters";
        for (const char c : s) {
          if (static_cast<unsigned char>(c) < 0x20) return "no control characters";
        }
        return {};
      },
      "TEXT");
}

/// Serves until SIGINT/SIGTERM; `drain` runs after every wake of the loop.
int serve(atc::EventLoop& loop, atc::view::ViewServer& server, const Options& o, const std::string& what,
          const std::function<void()>& drain) {
  std::printf("atc_view: %s %s\n", what.c_str(), atc::view::page_url(server.local_endpoint()).c_str());
  std::fflush(stdout);
  while (!loop.stop_requested()) {
    loop.wait(atc::EventLoop::Clock::now() + std::chrono::hours(1));
    if (drain) drain();
  }
  const std::string stats = server.stats_json();
  server.shutdown();
  log("stopped: " + stats);
  if (!o.stats_file.empty()) {
    std::ofstream out(o.stats_file);
    out << stats << "\n";
    if (!out) log("cannot write --stats-file " + o.stats_file);
  }
  return 0;
}

int run(const Options& o, std::atomic<bool>& stop) {
  using namespace atc;
  const boost::asio::ip::tcp::endpoint endpoint = view::parse_listen_address(o.listen);
  const view::StaticFiles files(o.web_dir.empty() ? view::StaticFiles::default_dir() : o.web_dir);
  view::ServerLimits limits;
  limits.max_clients = static_cast<std::size_t>(o.max_clients);
  limits.queue_capacity = static_cast<std::size_t>(o.queue);
  EventLoop loop(stop);

  if (!o.replay_dir.empty()) {
    std::optional<view::ReplayRun> loaded;
    try {
      loaded = view::load_replay_run(o.replay_dir, o.scenario.scenario);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(std::string("--replay: ") + e.what());  // bad input, not a failure of the viewer
    }
    const view::ReplayRun& run = *loaded;
    std::vector<view::ReplayIndex> index;
    for (const view::ReplaySimulation& s : run.simulations) index.push_back({s.sim, s.first_step, s.last_step(), s.loss_steps});
    const view::RunLabel label{"replay", o.policy.empty() ? run.policy : o.policy, run.surveillance,
                               o.time_mode.empty() ? run.tool : o.time_mode, display_path(o.replay_dir)};
    view::ReplayChannel channel(loop.io(), view::hello_message(*run.sector, label, index), run);
    view::ViewServer server(loop.io(), endpoint, files, channel, limits);
    return serve(loop, server, o, "replay of " + o.replay_dir + ",", {});
  }

  if (o.scenario.scenario.empty()) throw std::invalid_argument("the live view needs --case (the run's sector), or --replay DIR");
  auto sector = std::make_shared<const Sector>(apply_overrides(load_scenario(o.scenario.scenario), o.scenario.overrides));
  const std::string qos = wire::resolve_qos_profile(o.qos);
  const view::RunLabel label{"live", o.policy, display_path(qos), o.time_mode, "domain " + std::to_string(o.domain)};
  view::LiveChannel channel(view::hello_message(*sector, label, {}));
  // Declared before the node: they outlive its readers (reader_events.h).
  wire::ReaderEvents events([&loop] { loop.notify(); });
  wire::Node node({.domain_id = o.domain,
                   .qos_profile = qos,
                   .name = "atc_view",
                   // A new airspace_sim announces itself to the supervisor
                   // alone, so it finds an observer only when the observer
                   // announces itself: at the profile's 1 s, a lockstep
                   // simulation of case B (~0.5 s) could be over unseen.
                   .adjust_participant =
                       [](wire::dds::DomainParticipantQos& q) {
                         q.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
                             eprosima::fastrtps::Duration_t(0.1);
                       },
                   .security = {o.keystore, o.keystore.empty() ? std::string() : "atc_view"}});
  view::LiveFeed feed(node, events, sector, [&channel](const view::SceneFrame& f) { channel.publish(f); });
  view::ViewServer server(loop.io(), endpoint, files, channel, limits);
  const int code = serve(loop, server, o, "live view of domain " + std::to_string(o.domain) + ",", [&feed] { feed.drain(); });
  log("sweeps " + std::to_string(feed.sweeps()) + ", simulations " + std::to_string(feed.simulations()) +
      ", reports rejected " + std::to_string(feed.rejected()));
  // As an agent ends: no goodbye to the run's peers (node.h).
  wire::exit_without_goodbye(code);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"atc_view: the sector in a browser, live from a run's DDS topics or replayed from its directory.\n"
               "Example: atc_view --case B --domain 0                 (live; supervisor --view starts it for you)\n"
               "         atc_view --replay runs/main --listen 8081    (replay of a run recorded with --record-tracks)"};
  app.add_option("--listen", o.listen,
                 "Where to serve the page, [ADDR:]PORT (default 8080 on 127.0.0.1; another address only when given)");
  app.add_option("--replay", o.replay_dir, "Replay this finished run's directory (tracks.csv and result files)");
  atc::add_scenario_options(app, o.scenario, /*required=*/false);
  atc::wire::add_domain_option(app, o.domain);
  atc::wire::add_qos_option(app, o.qos);
  atc::wire::add_secure_option(app, o.keystore,
                               "DDS-Security keystore of a secure run: the viewer joins as its read-only identity atc_view");
  app.add_option("--policy", o.policy, "Policy name shown on the page")->check(label_check());
  app.add_option("--time-mode", o.time_mode, "Time mode shown on the page (lockstep, real time x20)")->check(label_check());
  app.add_option("--web-dir", o.web_dir, "Folder of the page's files (default: web/ beside this program)");
  app.add_option("--stats-file", o.stats_file, "At exit, write the server's counts, peak RSS and CPU time here (JSON)");
  app.add_option("--max-clients", o.max_clients, "Connections at once, at most")->check(CLI::Range(1, 1024));
  app.add_option("--queue", o.queue, "Messages waiting per browser before older frames are dropped")->check(CLI::Range(2, 1024));
  if (const std::optional<int> code = atc::parse_command_line(app, argc, argv, "atc_view")) return *code;
  std::atomic<bool> stop{false};
  try {
    return run(o, stop);
  } catch (const atc::ScenarioError& e) {
    log(std::string("configuration: ") + e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    log(std::string("configuration: ") + e.what());
    return 2;
  } catch (const std::exception& e) {
    log(std::string("error: ") + e.what());
    return 1;
  }
}
