#include "supervisor/run_state.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/log.h"

namespace atc {
namespace {

namespace fs = std::filesystem;

std::string this_host() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

std::string now_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

bool supervisor_alive(long pid) {
  if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) return false;
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  std::getline(comm, name);
  return name == "supervisor" || name == "atc_soak";  // not a stranger that reused the pid
}

}  // namespace

RunStateFile::RunStateFile(std::string out_dir) : out_dir_(std::move(out_dir)), started_(now_utc()) {
  const fs::path state = fs::path(out_dir_) / "run_state.json";
  if (fs::exists(state)) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(read_file(state.string()));
    } catch (const std::exception& e) {
      throw std::invalid_argument(state.string() + ": not a run state file (" + e.what() + "); remove it or choose another --out");
    }
    if (j.value("state", "") == "running") {
      const long pid = j.value("pid", 0L);
      if (j.value("host", "") == this_host() && supervisor_alive(pid)) {
        throw std::invalid_argument("supervisor pid " + std::to_string(pid) + " is running in " + out_dir_ +
                                    "; choose another --out");
      }
      int n = 1;
      while (fs::exists(fs::path(out_dir_) / ("logs.interrupted." + std::to_string(n)))) ++n;
      const fs::path moved = fs::path(out_dir_) / ("logs.interrupted." + std::to_string(n));
      if (fs::exists(fs::path(out_dir_) / "logs")) fs::rename(fs::path(out_dir_) / "logs", moved);
      recovered_ = "run started " + j.value("started", std::string("?")) + " by supervisor pid " + std::to_string(pid) +
                   " on " + j.value("host", std::string("?")) + " was interrupted (it did not end); its logs are in " +
                   moved.string();
      std::ofstream(fs::path(out_dir_) / "interrupted_runs.log", std::ios::app) << now_utc() << " " << recovered_ << "\n";
    }
  }
  fs::create_directories(fs::path(out_dir_) / "logs");
  nlohmann::ordered_json j{{"state", "running"}, {"pid", ::getpid()}, {"host", this_host()}, {"started", started_}};
  write_file_atomically(state.string(), j.dump(2) + "\n");
}

void RunStateFile::finish(int exit_code, const std::string& reason) {
  const char* state = exit_code == 0 ? "finished" : exit_code == 130 ? "interrupted" : "failed";
  nlohmann::ordered_json j{{"state", state}, {"pid", ::getpid()},   {"host", this_host()},
                           {"started", started_}, {"ended", now_utc()}, {"exit_code", exit_code}};
  if (exit_code != 0 && !reason.empty()) j["reason"] = reason;
  const std::string text = j.dump(2) + "\n";
  const std::string path = (fs::path(out_dir_) / "run_state.json").string();
  try {
    write_file_atomically(path, text);
    return;
  } catch (const std::exception& e) {
    log_line("supervisor", std::string("run state: ") + e.what() + "; writing it in place");
  }
  // A full disk has no block for the temporary file, but the old state's
  // block is still ours: overwrite it, then cut the file to the new length.
  // Not atomic, which is why it is only the fallback.
  int error = 0;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) {
    error = errno;
  } else {
    if (::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()) ||
        ::ftruncate(fd, static_cast<off_t>(text.size())) != 0 || ::fsync(fd) != 0) {
      error = errno != 0 ? errno : EIO;
    }
    if (::close(fd) != 0 && error == 0) error = errno;
  }
  if (error != 0) {
    log_line("supervisor", "run state: cannot record that the run " + std::string(state) + " in " + path + " (" +
                               std::strerror(error) + "); the next run here will call it interrupted");
  }
}

}  // namespace atc
