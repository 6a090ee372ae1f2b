#include "tools/experiment/verify.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/progress_bar.h"
#include "tools/experiment/cell_runner.h"
#include "tools/experiment/fingerprint.h"

namespace atc {
namespace {

namespace fs = std::filesystem;

/// The result files of a cell that hold its numbers (cell.json repeats them).
constexpr const char* kCompared[] = {"simulations.csv", "aircraft.csv", "separation_violations.log",
                                     "summary.txt",     "summary.json", "tracks.csv"};

/// A scratch directory, removed with everything in it when it goes.
class ScratchDir final {
 public:
  ScratchDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/atc-verify.XXXXXX";
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("cannot make a scratch directory " + templ);
    path_ = templ;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  if (from.empty()) return s;
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

/// "" if the files are equal, the recorded ISA level aside; else the first difference.
std::string first_difference(const fs::path& committed, const fs::path& now, const std::string& isa_then,
                             const std::string& isa_now) {
  const bool a = fs::exists(committed), b = fs::exists(now);
  if (!a && !b) return "";
  if (a != b) return committed.filename().string() + (a ? ": not recomputed" : ": not committed");
  std::ifstream fa(committed), fb(now);
  std::string la, lb;
  for (long line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(fa, la)), gb = static_cast<bool>(std::getline(fb, lb));
    if (!ga && !gb) return "";
    if (ga && gb && (la == lb || la == replace_all(lb, isa_now, isa_then))) continue;
    const auto shown = [](bool got, const std::string& l) {
      return got ? "\"" + (l.size() > 160 ? l.substr(0, 160) + "..." : l) + "\"" : std::string("(end of file)");
    };
    return committed.filename().string() + ":" + std::to_string(line) + ": committed " + shown(ga, la) +
           ", recomputed " + shown(gb, lb);
  }
}

}  // namespace

int verify_experiment(const ExperimentSpec& spec, const VerifyOptions& o, EventLoop& loop, std::ostream& out) {
  const std::vector<Cell> all = spec.cells();
  std::vector<Cell> chosen;
  const std::size_t n = o.sample > 0 ? std::min(all.size(), static_cast<std::size_t>(o.sample)) : all.size();
  for (std::size_t i = 0; i < n; ++i) chosen.push_back(all[i * all.size() / n]);  // spread over the grid
  ScratchDir scratch;
  CellRunner committed(spec, o.committed_dir, o.jobs, loop);
  CellRunner runner(spec, scratch.path(), o.jobs, loop);
  out << "verify " << spec.name << ": " << chosen.size() << " of " << all.size() << " cells, recomputed on "
      << ATC_ISA_LEVEL << " into " << scratch.path() << "\n";
  ProgressBar bar("simulations", static_cast<long>(chosen.size()) * spec.simulations, !o.quiet);
  int identical = 0, differ = 0, missing = 0;
  for (const Cell& cell : chosen) {
    const fs::path there = fs::path(committed.cell_dir(cell));
    if (!fs::exists(there / "cell.json")) {
      out << cell.name() << ": not committed (no " << (there / "cell.json").string() << ")\n";
      ++missing;
      continue;
    }
    const std::string isa_then = recorded_isa(read_file((there / "cell.json").string()));
    if (!runner.run(cell, bar)) {
      bar.finish();
      out << "verify: interrupted in " << cell.name() << "\n";
      return 130;
    }
    std::string diff;
    for (const char* f : kCompared) {
      diff = first_difference(there / f, fs::path(runner.cell_dir(cell)) / f, isa_then, ATC_ISA_LEVEL);
      if (!diff.empty()) break;
    }
    const std::string levels = " (committed on " + (isa_then.empty() ? std::string("?") : isa_then) +
                               ", recomputed on " + ATC_ISA_LEVEL + ")";
    if (diff.empty()) {
      ++identical;
      out << cell.name() << ": identical" << levels << "\n";
    } else {
      ++differ;
      out << cell.name() << ": differs" << levels << ": " << diff << "\n";
    }
  }
  bar.finish();
  out << "verify " << spec.name << ": " << identical << " identical, " << differ << " differ"
      << (missing ? ", " + std::to_string(missing) + " not committed" : "") << "\n";
  return differ == 0 && identical > 0 ? 0 : 1;
}

}  // namespace atc
