// atc_soak: distributed simulations back to back for a given time, with
// optional periodic faults (kill a random agent, freeze one with SIGSTOP
// then SIGCONT, packet loss), reporting every few seconds and at the end:
// simulations, aircraft, violations, faults injected and recovered, and the
// RSS, open files and threads of the long-lived process (this supervisor)
// over time with their slopes, /dev/shm entries and zombie children. It
// fails on the slopes, not the levels.
//
//   atc_soak --duration 120 --case B --policy baseline --faults kill,stop --out runs/soak
//   atc_soak --duration 3600 --faults kill,stop,loss --netns --out results/soak   # loss needs --netns

#include <sched.h>
#include <sys/mount.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <set>
#include <sstream>
#include <functional>
#include <map>
#include <optional>

#include "airspace_sim/cli/data_dir_option.h"
#include "airspace_sim/cli/options.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/output_dir.h"
#include "airspace_sim/util/stop_signal.h"
#include "doda/catalog/policy_options.h"
#include "idl/wire/dds_options.h"
#include "idl/wire/qos_profile.h"
#include "supervisor/process/event_loop.h"
#include "supervisor/soak/fault_injector.h"
#include "supervisor/soak/resource_monitor.h"
#include "supervisor/supervisor.h"

namespace {

using Clock = std::chrono::steady_clock;
using atc::fmt;

/// Seconds of samples after the warm-up needed to judge a slope.
constexpr double kMinSlopeSpanS = 60.0;


/// A private network namespace with its own loopback, so packet loss and
/// every packet stay inside it. Must run before any thread is started.
bool enter_private_netns() {
  if (::unshare(CLONE_NEWNET | CLONE_NEWNS) != 0) return false;
  // A private /dev/shm too: the soak's /dev/shm count is then its own
  // processes' alone, not the machine's, and goes when the soak ends.
  if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return false;
  if (::mount("tmpfs", "/dev/shm", "tmpfs", MS_NOSUID | MS_NODEV, "mode=1777") != 0) return false;
  return std::system("ip link set lo up") == 0;
}

}  // namespace

int main(int argc, char** argv) {
  atc::SupervisorOptions o;
  std::string qos, faults_text;
  double duration_s = 120, every_s = 20, stop_s = 3, loss_pct = 20, loss_s = 10, report_s = 10, max_rss_slope = 300;
  std::uint64_t fault_seed = 1;
  bool netns = false;
  CLI::App app{"atc_soak: distributed simulations back to back with periodic faults, watching for leaks\n"
               "(default: --case B --policy baseline)."};
  atc::add_scenario_options(app, o.scenario, false);
  atc::add_policy_options(app, o.policy, false);
  app.add_option("--duration", duration_s, "Wall seconds to keep starting simulations")->check(atc::finite_positive());
  app.add_option("--faults", faults_text, "Comma list of kill, stop, loss (loss needs --netns); empty: none");
  app.add_option("--fault-every", every_s, "Seconds between faults")->check(atc::finite_positive());
  app.add_option("--stop-for", stop_s, "Seconds an agent stays frozen by SIGSTOP")->check(atc::finite_positive());
  app.add_option("--loss", loss_pct, "Packet loss percentage of a loss fault")->check(atc::finite_in(0.0, 100.0));
  app.add_option("--loss-for", loss_s, "Seconds a loss fault lasts")->check(atc::finite_positive());
  app.add_option("--fault-seed", fault_seed, "Seed of the fault schedule");
  app.add_option("--report-every", report_s, "Seconds between report lines")->check(atc::finite_positive());
  app.add_option("--max-rss-slope", max_rss_slope, "Fail above this RSS growth of the supervisor (KB per minute)")
      ->check(atc::finite_non_negative());
  app.add_flag("--netns", netns, "Run inside a private network namespace with a private /dev/shm (needed for loss faults)");
  atc::add_seed_option(app, o.seed, "Seed of the first simulation");
  atc::wire::add_domain_option(app, o.domain);
  atc::wire::add_qos_option(app, qos, "QoS profile file");
  app.add_option("--out", o.out_dir, "Output directory (results, logs/, soak_report.txt, soak_samples.csv)")->required();
  atc::add_data_dir_option(app);
  CLI11_PARSE(app, argc, argv);
  if (o.scenario.scenario.empty()) o.scenario.scenario = "B";
  if (app.count("--policy") == 0) o.policy.name = "baseline";  // a learned policy: the agents load the model
  std::set<std::string> kinds;
  for (std::stringstream list(faults_text); list.good();) {
    std::string k;
    std::getline(list, k, ',');
    if (k.empty()) continue;
    if (k != "kill" && k != "stop" && k != "loss") {
      std::fprintf(stderr, "atc_soak: --faults: unknown fault '%s' (known: kill, stop, loss)\n", k.c_str());
      return 2;
    }
    kinds.insert(k);
  }
  if (kinds.contains("loss") && !netns) {
    std::fprintf(stderr, "atc_soak: --faults loss needs --netns (packet loss only inside the soak's own network namespace)\n");
    return 2;
  }
  if (netns && !enter_private_netns()) {
    std::fprintf(stderr, "atc_soak: --netns: cannot create a network namespace (root needed)\n");
    return 2;
  }
  o.qos = atc::wire::resolve_qos_profile(qos);
  o.simulations = 1000000;
  o.stop_after_s = duration_s;
  o.quiet = true;
  std::atomic<bool>& stop = atc::stop_on_signals();
  try {
    atc::prepare_output_dir(o.out_dir, "--out");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "atc_soak: %s\n", e.what());
    return 2;
  }

  atc::FaultInjector faults(kinds, every_s, stop_s, loss_pct, loss_s, fault_seed);
  std::vector<atc::ResourceSample> samples;
  const auto start = Clock::now();
  const pid_t self = ::getpid();
  std::string report;
  // The report rides on the supervisor's event loop (its tick at each
  // report time), beside the faults: one loop, no thread of its own.
  class SoakHooks final : public atc::RunHooks {
   public:
    SoakHooks(atc::FaultInjector& faults, std::function<void()> report, Clock::duration every)
        : faults_(faults), report_(std::move(report)), every_(every), next_(Clock::now()) {}
    void on_tick(int sim, const std::map<atc::AircraftId, atc::ManagedProcess*>& agents) override {
      faults_.on_tick(sim, agents);
      if (Clock::now() < next_) return;
      report_();
      next_ += every_;
    }
    void on_simulation_end(int sim, const atc::SimulationResult* r, const atc::SupervisorCounters& c) override {
      faults_.on_simulation_end(sim, r, c);
      on_tick(sim, {});
    }
    std::optional<Clock::time_point> next_tick() const override {
      const auto f = faults_.next_tick();
      return f ? std::min(*f, next_) : next_;
    }

   private:
    atc::FaultInjector& faults_;
    std::function<void()> report_;
    Clock::duration every_;
    Clock::time_point next_;
  };
  SoakHooks hooks(
      faults,
      [&] {
        const double t = std::chrono::duration<double>(Clock::now() - start).count();
        samples.push_back(atc::sample_process(self, t));
        const atc::ResourceSample& s = samples.back();
        const atc::SupervisorCounters c = faults.counters();
        const atc::FaultCounts f = faults.counts();
        std::printf("t=%6.0fs  sims %4ld  aircraft %6ld  violations %5ld  faults %3ld (kill %ld, stop %ld, loss %ld)  "
                    "replaced %3ld  rss %6ld KB  fds %4ld  threads %3ld  shm %3ld  zombies %ld  children %ld\n",
                    t, c.simulations, c.aircraft, c.violations, f.kills + f.stops + f.losses, f.kills, f.stops,
                    f.losses, c.replacements, s.rss_kb, s.fds, s.threads, s.shm_entries, s.zombies, s.children);
        std::fflush(stdout);
      },
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(report_s)));
  const int code = atc::run_supervisor(o, stop, &hooks);
  faults.heal();
  {
    // Let departed participants' leases expire before the last sample; a
    // signal ends the wait early.
    atc::EventLoop loop(stop);
    loop.wait_until([] { return false; }, Clock::now() + std::chrono::seconds(6));
  }
  samples.push_back(atc::sample_process(self, std::chrono::duration<double>(Clock::now() - start).count()));

  // Slopes over the samples taken while the supervisor ran (the last one is
  // after it ended and its participant was deleted).
  const atc::SlopeReport sl = atc::slopes(std::vector<atc::ResourceSample>(samples.begin(), samples.end() - 1), 0.2);
  const atc::ResourceSample& first = samples.front();
  const atc::ResourceSample& last = samples.back();
  const atc::SupervisorCounters c = faults.counters();
  const atc::FaultCounts f = faults.counts();
  const long recovered_kills = std::min(f.kills, c.replacements);
  std::vector<std::string> failures;
  if (code != 0) failures.push_back(fmt("supervisor ended with code %d", code));
  if (faults.failed_simulations() > 0) failures.push_back(fmt("%ld simulations failed", faults.failed_simulations()));
  // The supervisor's RSS grows over its first simulations (Fast DDS's pools)
  // for some 15 s: a slope over less than a minute after the warm-up would
  // judge that growth, not a leak.
  const bool slopes_judged = sl.span_s >= kMinSlopeSpanS;
  if (slopes_judged) {
    if (sl.rss_kb_per_min > max_rss_slope) failures.push_back(fmt("RSS grows %.0f KB/min (limit %.0f)", sl.rss_kb_per_min, max_rss_slope));
    if (sl.fds_per_min > 1.0) failures.push_back(fmt("open files grow %.2f per minute", sl.fds_per_min));
    if (sl.threads_per_min > 1.0) failures.push_back(fmt("threads grow %.2f per minute", sl.threads_per_min));
  }
  if (last.shm_entries > first.shm_entries) failures.push_back(fmt("/dev/shm entries %ld -> %ld", first.shm_entries, last.shm_entries));
  if (last.zombies > 0) failures.push_back(fmt("%ld zombie children", last.zombies));
  if (last.children > 0) failures.push_back(fmt("%ld children still running", last.children));

  report += fmt("ATC-DODA soak: %.0f s requested, %.0f s run; case %s, policy %s, %s\n", duration_s, last.t_s,
                o.scenario.scenario.c_str(), o.policy.name.c_str(), netns ? "private network namespace" : "this host");
  report += fmt("simulations %ld, aircraft flown %ld, violations %ld, agent processes %ld\n", c.simulations, c.aircraft,
                c.violations, c.agents_started);
  report += fmt("faults injected %ld: %ld kills (%ld replaced), %ld freezes (%ld resumed), %ld loss periods of %g%% (%ld healed)\n",
                f.kills + f.stops + f.losses, f.kills, recovered_kills, f.stops, f.stops_resumed, f.losses, loss_pct,
                f.losses_healed);
  report += fmt("supervisor RSS %ld -> %ld KB, slope %+.1f KB/min (limit %.0f) over %d samples after a 20%% warm-up\n",
                first.rss_kb, last.rss_kb, sl.rss_kb_per_min, max_rss_slope, sl.samples_used);
  report += fmt("open files %ld -> %ld (slope %+.2f/min), threads %ld -> %ld (slope %+.2f/min)\n", first.fds, last.fds,
                sl.fds_per_min, first.threads, last.threads, sl.threads_per_min);
  report += fmt("/dev/shm entries %ld -> %ld, zombie children at the end %ld, children still running %ld\n",
                first.shm_entries, last.shm_entries, last.zombies, last.children);
  if (!slopes_judged) {
    report += fmt("slopes not judged: %.0f s of samples after the warm-up, %.0f s needed (--duration 120 or more)\n",
                  sl.span_s, kMinSlopeSpanS);
  }
  report += failures.empty() ? "verdict: PASS\n" : "verdict: FAIL\n";
  for (const std::string& why : failures) report += "  - " + why + "\n";
  std::string csv = "t_s,rss_kb,fds,threads,shm_entries,zombies,children\n";
  for (const atc::ResourceSample& s : samples) {
    csv += fmt("%.1f,%ld,%ld,%ld,%ld,%ld,%ld\n", s.t_s, s.rss_kb, s.fds, s.threads, s.shm_entries, s.zombies, s.children);
  }
  atc::write_file_atomically(o.out_dir + "/soak_report.txt", report);
  atc::write_file_atomically(o.out_dir + "/soak_samples.csv", csv);
  std::printf("\n%s", report.c_str());
  return failures.empty() ? 0 : 1;
}
