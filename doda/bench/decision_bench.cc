// One decision's latency: the plain policy and DA+DO (m = 5 disturbed
// states x n = 5 dropout passes) with 5 and 20 intruders, against
//  - the arithmetic limit: FLOPs of the decision / the peak float GEMM rate
//    measured on this core in the same run (Eigen, 512^3), and
//  - the same network with the same weights in PyTorch (torch_reference.py,
//    1 thread, OpenBLAS), batched and pass by pass.
// Rounds alternate C++ and PyTorch so machine-speed drift hits both alike;
// every figure is the median over rounds of per-round medians.
//
// The title names the build's ISA level (ATC_ISA) and the CPU; the last line
// says whether the targets are met. PyTorch's OpenBLAS picks its kernels for
// the CPU at run time, whatever level this build is: on an AVX-512 machine a
// v3 build is compared with PyTorch at AVX-512 (`deploy/bench.sh decision
// --isa x86-64-v3` prints both levels' tables).
//
//   decision_bench [--model PATH] [--rounds 3] [--no-torch]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "airspace_sim/random/counter_rng.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "doda/nn/model_file.h"
#include "doda/voting/doda_policy.h"
#include "airspace_sim/util/data_dir.h"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

atc::Observation random_observation(int k) {
  atc::Observation o;
  atc::CounterRng rng(1, atc::RngPurpose::kTraining, static_cast<std::uint64_t>(k));
  for (int f = 0; f < atc::kOwnshipFeatures; ++f) o.ownship(f) = static_cast<float>(rng.uniform01());
  o.intruders.resize(atc::kIntruderFeatures, k);
  for (Eigen::Index i = 0; i < o.intruders.size(); ++i) o.intruders.data()[i] = static_cast<float>(rng.uniform01());
  o.intruder_ids.resize(static_cast<std::size_t>(k));
  return o;
}

/// Median latency (us) of decisions of `policy` over `reps` successive steps.
double decision_us(atc::Policy& policy, const atc::Sector& sector, const atc::Observation& obs, int reps) {
  atc::TrackReport own;
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = Clock::now();
    const atc::Decision d = policy.decide({sector, 1, 0, i, own, {}, obs});
    const auto t1 = Clock::now();
    if (d.shares[0] < 0) std::puts("");  // keep the result alive
    t.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  return median(t);
}

/// Peak float GEMM rate of Eigen on one core (GFLOP/s), best of a few tries.
double peak_gemm_gflops() {
  const int n = 512;
  Eigen::MatrixXf a = Eigen::MatrixXf::Random(n, n), b = Eigen::MatrixXf::Random(n, n), c(n, n);
  double best = 0.0;
  for (int rep = 0; rep < 8; ++rep) {
    const auto t0 = Clock::now();
    c.noalias() = a * b;
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    best = std::max(best, 2.0 * n * n * n / s / 1e9);
  }
  return best + 0.0 * c(0, 0);
}

/// Multiply-adds x 2 of a decision as this implementation computes it.
double decision_flops(int k, int m, int n, bool dropout) {
  const double e = atc::nn::kEmbed, t = atc::nn::kTrunk, a = atc::nn::kActions;
  const double per_state = 2 * e * atc::nn::kOwnIn + 2 * e * atc::nn::kIntruderIn * k  // encoders
                           + 2 * e * e + 4 * e * k                                      // query, scores, context
                           + 2 * e * e                                                 // context dense
                           + 2 * t * 2 * e;                                            // trunk layer 1
  const double per_pass = 2 * t * t + 2 * a * t + (dropout ? 0.0 : 2 * t);              // layer 2, heads
  return m * per_state + m * n * per_pass;
}

/// performance.md's count for the same decision with layer 1 repeated per pass.
double reference_flops(int k, int m, int n) {
  const double e = atc::nn::kEmbed, t = atc::nn::kTrunk, a = atc::nn::kActions;
  const double enc = 2 * e * atc::nn::kOwnIn + 2 * e * atc::nn::kIntruderIn * k + 2 * e * e * k + 4 * e * k + 2 * e * e;
  return m * enc + m * n * (2 * t * 2 * e + 2 * t * t + 2 * a * t + 2 * t);
}

/// The CPU's name as /proc/cpuinfo gives it, for the record.
std::string cpu_model() {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen("/proc/cpuinfo", "r"), std::fclose);
  char line[512];
  while (f && std::fgets(line, sizeof line, f.get())) {
    const std::string s(line);
    if (s.rfind("model name", 0) == 0 && s.find(':') != std::string::npos) {
      const std::string name = s.substr(s.find(':') + 2);
      return name.substr(0, name.find_last_not_of(" \n") + 1);
    }
  }
  return "unknown CPU";
}

/// PyTorch's figures (us by key), or why there are none.
struct TorchRun {
  std::map<std::string, double> us;
  std::string failure;  // the reference's last line of output when it gave no figures
};

TorchRun run_torch(const std::string& model, int k, int reps) {
  const std::string script = atc::data_path(atc::DataItem::kBench) + "/torch_reference.py";
  // OpenBLAS at its best on this core: the machine's Haswell override halves it.
  const std::string cmd = "env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OMP_NUM_THREADS=1 /usr/bin/python3 '" + script +
                          "' --model '" + model + "' --intruders " + std::to_string(k) + " --reps " +
                          std::to_string(reps) + " 2>&1";
  TorchRun out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) {
    out.failure = "could not start /usr/bin/python3";
    return out;
  }
  char line[4096];
  std::string last;
  while (fgets(line, sizeof line, pipe.get())) {
    const std::string s(line);
    if (s.find_first_not_of(" \n") != std::string::npos) last = s.substr(0, s.find_last_not_of(" \n") + 1);
    for (const char* key : {"forward_1_us", "dada_batched_25_us", "dada_shared_encoders_us", "dada_sequential_25_us"}) {
      const auto at = s.find(std::string("\"") + key + "\":");
      if (at != std::string::npos) out.us[key] = std::atof(s.c_str() + at + std::string(key).size() + 3);
    }
  }
  if (!out.us.contains("dada_batched_25_us")) out.failure = last.empty() ? "no output" : last;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_path = atc::nn::default_model_path();
  int rounds = 3;
  bool torch = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--model" && i + 1 < argc) model_path = argv[++i];
    else if (a == "--rounds" && i + 1 < argc) rounds = std::max(1, std::atoi(argv[++i]));
    else if (a == "--no-torch") torch = false;
    else {
      std::fprintf(stderr, "usage: decision_bench [--model PATH] [--rounds N] [--no-torch]\n");
      return 2;
    }
  }
  const auto model = std::make_shared<const atc::nn::Model>(atc::nn::load_model(model_path));
  const atc::Sector sector(atc::load_scenario("B"));
  atc::doda::DodaConfig plain_cfg, dada_cfg;
  plain_cfg.mode = atc::doda::Mode::kBaseline;
  dada_cfg.mode = atc::doda::Mode::kBoth;
  atc::doda::DodaPolicy plain(model, plain_cfg), dada(model, dada_cfg);

  struct Row {
    std::vector<double> plain, dada, gemm;
    std::map<std::string, std::vector<double>> torch;
  };
  std::string torch_failure;
  std::map<int, Row> rows;
  for (int r = 0; r < rounds; ++r) {
    for (int k : {5, 20}) {
      const atc::Observation obs = random_observation(k);
      Row& row = rows[k];
      row.gemm.push_back(peak_gemm_gflops());
      row.plain.push_back(decision_us(plain, sector, obs, 3000));
      row.dada.push_back(decision_us(dada, sector, obs, 2000));
      if (torch) {
        const TorchRun t = run_torch(model_path, k, 1000);
        for (const auto& [key, v] : t.us) row.torch[key].push_back(v);
        if (!t.failure.empty()) torch_failure = t.failure;
      }
    }
  }
  std::printf("D2MAV-A decision latency, 1 thread, ISA %s, %s, median of %d rounds (us)\n", ATC_ISA_LEVEL,
              cpu_model().c_str(), rounds);
  std::printf("%-4s %9s %9s | %9s %9s %8s %9s %9s | %9s %9s %9s %9s | %7s\n", "K", "plain", "DA+DO", "MFLOP", "GFLOP/s",
              "limit", "x limit", "ref MFLOP", "pt fwd", "pt batch", "pt shared", "pt seq", "batch/us");
  std::string x_limit_figures, faster_figures;
  bool x_limit_met = true, faster_met = true;
  for (const auto& [k, row] : rows) {
    const double gemm = median(row.gemm);
    const double flops = decision_flops(k, 5, 5, true);
    const double limit_us = flops / (gemm * 1e3);
    const double dada_us = median(row.dada);
    const auto t = [&](const char* key) { return row.torch.contains(key) ? median(row.torch.at(key)) : 0.0; };
    std::printf("%-4d %9.1f %9.1f | %9.2f %9.1f %8.1f %9.2f %9.2f | %9.1f %9.1f %9.1f %9.1f | %7.1f\n", k,
                median(row.plain), dada_us, flops / 1e6, gemm, limit_us, dada_us / limit_us, reference_flops(k, 5, 5) / 1e6,
                t("forward_1_us"), t("dada_batched_25_us"), t("dada_shared_encoders_us"), t("dada_sequential_25_us"),
                t("dada_batched_25_us") > 0 ? t("dada_batched_25_us") / dada_us : 0.0);
    char figure[64];
    std::snprintf(figure, sizeof figure, "%s%.2fx at K=%d", x_limit_figures.empty() ? "" : ", ", dada_us / limit_us, k);
    x_limit_figures += figure;
    x_limit_met = x_limit_met && dada_us / limit_us <= 2.0;
    const double faster = t("dada_batched_25_us") / dada_us;
    std::snprintf(figure, sizeof figure, "%s%.1fx at K=%d", faster_figures.empty() ? "" : ", ", faster, k);
    faster_figures += figure;
    faster_met = faster_met && faster >= 5.0;
  }
  std::printf("plain = one pass, dropout off; DA+DO = 5 disturbed states x 5 MC-dropout passes, votes included.\n"
              "MFLOP = this implementation's work (layer 1 once per disturbed state); ref MFLOP = encoders once per\n"
              "state, 25 full trunk passes (performance.md). limit = MFLOP / peak Eigen GEMM rate (512^3, same run);\n"
              "x limit = DA+DO / limit (target <= 2). pt = PyTorch %s: forward 1 state, DA+DO as one batch of 25, encoders\n"
              "once then 25 trunk rows, 25 sequential passes. batch/us = PyTorch batched / ours (target >= 5).\n",
              torch ? "(torch_reference.py)" : "(skipped: --no-torch)");
  const bool torch_measured = torch && torch_failure.empty();
  if (torch && !torch_measured) {
    std::printf("PyTorch not measured: /usr/bin/python3 torch_reference.py said \"%s\" (deploy/bench.sh decision\n"
                "installs python3-torch, python3-numpy and libopenblas0).\n",
                torch_failure.c_str());
  }
  std::printf("targets on %s: DA+DO <= 2x the arithmetic limit: %s (%s); >= 5x faster than PyTorch batched: %s\n",
              ATC_ISA_LEVEL, x_limit_met ? "met" : "NOT met", x_limit_figures.c_str(),
              torch_measured ? (std::string(faster_met ? "met (" : "NOT met (") + faster_figures + ")").c_str()
                             : "not measured");
  return 0;
}
