#include "supervisor/soak/resource_monitor.h"

#include <dirent.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace atc {
namespace {

long status_field(pid_t pid, const std::string& key) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ":", 0) == 0) return std::stol(line.substr(key.size() + 1));
  }
  return 0;
}

long count_entries(const std::string& dir) {
  long n = 0;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec); !ec && it != std::filesystem::directory_iterator(); ++it) ++n;
  return n;
}

}  // namespace

ResourceSample sample_process(pid_t pid, double t_s) {
  ResourceSample s;
  s.t_s = t_s;
  s.rss_kb = status_field(pid, "VmRSS");
  s.threads = status_field(pid, "Threads");
  s.fds = count_entries("/proc/" + std::to_string(pid) + "/fd");
  s.shm_entries = count_entries("/dev/shm");
  // Children: scan /proc/<p>/stat for parent pid and state.
  if (DIR* proc = opendir("/proc")) {
    while (dirent* e = readdir(proc)) {
      if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
      std::ifstream in(std::string("/proc/") + e->d_name + "/stat");
      std::string line;
      if (!std::getline(in, line)) continue;
      const auto close = line.rfind(')');
      if (close == std::string::npos) continue;
      std::istringstream rest(line.substr(close + 2));
      char state = 0;
      long ppid = 0;
      rest >> state >> ppid;
      if (ppid != pid) continue;
      if (state == 'Z') {
        ++s.zombies;
      } else {
        ++s.children;
      }
    }
    closedir(proc);
  }
  return s;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 3) return 0.0;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : 0.0;
}

SlopeReport slopes(const std::vector<ResourceSample>& samples, double warmup_fraction) {
  SlopeReport r;
  if (samples.empty()) return r;
  const double t0 = samples.front().t_s + warmup_fraction * (samples.back().t_s - samples.front().t_s);
  std::vector<double> t, rss, fds, threads;
  for (const ResourceSample& s : samples) {
    if (s.t_s < t0) continue;
    t.push_back(s.t_s / 60.0);
    rss.push_back(static_cast<double>(s.rss_kb));
    fds.push_back(static_cast<double>(s.fds));
    threads.push_back(static_cast<double>(s.threads));
  }
  r.samples_used = static_cast<int>(t.size());
  r.span_s = t.size() < 2 ? 0.0 : 60.0 * (t.back() - t.front());
  r.rss_kb_per_min = slope(t, rss);
  r.fds_per_min = slope(t, fds);
  r.threads_per_min = slope(t, threads);
  return r;
}

}  // namespace atc
