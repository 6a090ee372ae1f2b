// How decisive the plain policy is, case by case: the mean probability of its
// most likely action, the share of decisions above 0.95, the share of holds.
// A vote over samples (DO, DA, DA+DO) can only change decisions the policy is
// unsure about; results/README.md uses these figures.
//
//   atc_decisiveness [--sims 20] [--model PATH]

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "doda/catalog/policy_catalog.h"

namespace {

struct Watch final : atc::EpisodeObserver {
  double sum = 0;
  long n = 0, sure = 0, hold = 0;
  void on_decision(const atc::DecisionContext&, const atc::Decision& d) override {
    const float m = std::max({d.shares[0], d.shares[1], d.shares[2]});
    sum += m;
    ++n;
    sure += m > 0.95f ? 1 : 0;
    hold += d.action == atc::Action::kHold ? 1 : 0;
  }
};

}  // namespace

int main(int argc, char** argv) {
  int sims = 20;
  atc::PolicyOptions options;
  options.name = "baseline";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sims" && i + 1 < argc) {
      sims = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--model" && i + 1 < argc) {
      options.model_path = argv[++i];
    } else {
      std::fprintf(stderr, "usage: atc_decisiveness [--sims N] [--model PATH]\n");
      return 2;
    }
  }
  const atc::PolicyBundle bundle = atc::make_policy(options);
  std::printf("plain D2MAV-A policy, %d simulations a case (seeds 1..%d), default density\n", sims, sims);
  std::printf("%-6s %22s %26s %12s\n", "case", "mean max-probability", "decisions with max > 0.95", "holds");
  for (const char* c : {"A", "B", "C", "D"}) {
    const auto sector = std::make_shared<const atc::Sector>(atc::load_scenario(c));
    const auto policy = bundle.factory();
    Watch w;
    atc::EpisodeConfig config;
    config.observation = bundle.observation;
    for (int i = 0; i < sims; ++i) atc::run_simulation(sector, 1 + static_cast<std::uint64_t>(i), i, *policy, config, &w);
    std::printf("%-6s %22.3f %25.1f%% %11.1f%%\n", c, w.sum / static_cast<double>(w.n),
                100.0 * static_cast<double>(w.sure) / static_cast<double>(w.n),
                100.0 * static_cast<double>(w.hold) / static_cast<double>(w.n));
  }
  return 0;
}
