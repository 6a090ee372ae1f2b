#pragma once
/// @file
/// Resource use of the long-lived processes of a soak run, sampled over
/// time: resident memory, open file descriptors, threads, /dev/shm entries,
/// zombie children. A leak shows as a slope, so the verdict is on slopes
/// (least squares over the samples after a warm-up), not on levels.

#include <sys/types.h>

#include <string>
#include <vector>

namespace atc {

struct ResourceSample {
  double t_s = 0.0;  // since the monitor started
  long rss_kb = 0;
  long fds = 0;
  long threads = 0;
  long shm_entries = 0;  // files in /dev/shm, all owners
  long zombies = 0;      // children of the process in state Z
  long children = 0;     // live children of the process
};

/// Reads the figures of process `pid` (/proc).
ResourceSample sample_process(pid_t pid, double t_s);

/// Least-squares slope of y over x; 0 with fewer than 3 points.
double slope(const std::vector<double>& x, const std::vector<double>& y);

struct SlopeReport {
  double rss_kb_per_min = 0.0;
  double fds_per_min = 0.0;
  double threads_per_min = 0.0;
  int samples_used = 0;
  double span_s = 0.0;  // from the first to the last sample used
};

/// Slopes over the samples after the first `warmup_fraction` of the run.
SlopeReport slopes(const std::vector<ResourceSample>& samples, double warmup_fraction);

}  // namespace atc
