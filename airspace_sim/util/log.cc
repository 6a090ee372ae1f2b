#include "airspace_sim/util/log.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace atc {

void log_line(const std::string& component, const std::string& message) {
  const double t = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%.3f ", t);
  const std::string line = stamp + component + ": " + message + "\n";
  if (::write(STDERR_FILENO, line.data(), line.size()) < 0) {
    // Nowhere left to report to.
  }
}

}  // namespace atc
