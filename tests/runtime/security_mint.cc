// Mints an agent identity as the supervisor does when it starts an agent
// (idl/wire/agent_minting.h), for the tests: a rogue with a minted identity
// of aircraft 3, an expired one. With --count K it mints K identities and
// prints the CPU time per minting (the cost an agent start pays).
//
//   atc_mint --keystore KS --aircraft N --out DIR [--minter supervisor] [--run R]
//            [--incarnation I] [--shift-s S] [--count K]
//
// DIR receives the minted keystore (pass it as --secure DIR); --shift-s
// moves the validity window by S seconds (negative: in the past).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "idl/wire/agent_minting.h"

namespace {

double cpu_ms() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Mints an agent identity (idl/wire/agent_minting.h)"};
  std::string keystore, minter = "supervisor", out;
  atc::wire::AgentStart start;
  long shift_s = 0;
  int count = 1;
  app.add_option("--keystore", keystore, "Keystore with the minter's minting CA")->required()->check(CLI::ExistingDirectory);
  app.add_option("--minter", minter, "Identity whose minting CA signs (supervisor, launcher_H)");
  app.add_option("--aircraft", start.aircraft, "Aircraft id")->required();
  app.add_option("--run", start.run_id, "Run id");
  app.add_option("--incarnation", start.incarnation, "Incarnation");
  app.add_option("--out", out, "Directory for the minted keystore (must not exist)")->required();
  app.add_option("--shift-s", shift_s, "Move the validity window by this many seconds");
  app.add_option("--count", count, "Mint this many and print the CPU time per minting")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  namespace fs = std::filesystem;
  try {
    if (fs::exists(out)) throw std::runtime_error(out + " exists");
    const fs::path scratch = out + ".minting";
    atc::wire::AgentMinter m(keystore, minter, scratch);
    if (!m.enabled()) throw std::runtime_error(keystore + ": no minting CA for " + minter);
    const auto now = std::chrono::system_clock::now() + std::chrono::seconds(shift_s);
    std::string made;
    const double t0 = cpu_ms();
    const auto w0 = std::chrono::steady_clock::now();
    for (int k = 0; k < count; ++k) {
      start.incarnation += k == 0 ? 0 : 1;
      made = m.mint(start, now);
    }
    const double cpu = cpu_ms() - t0;
    const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
    fs::copy(made, out, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    if (count > 1) {
      std::printf("minted %d identities: %.3f ms CPU, %.3f ms wall each\n", count, cpu / count, wall / count);
    }
    std::printf("%s\n", out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "atc_mint: %s\n", e.what());
    return 2;
  }
  return 0;
}
