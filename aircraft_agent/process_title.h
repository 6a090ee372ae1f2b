#pragma once
/// @file
/// The command line a forked agent shows (/proc/PID/cmdline, ps, pgrep -f):
/// its own, as if it had been exec'd with it, not its spawner's. There is no
/// system call for that without privileges; as setproctitle does, it is
/// written over the strings of the spawner's argv and environment, which
/// the kernel reads it from. The environment is first copied to the heap,
/// so getenv() keeps working.

#include <cstddef>
#include <string>
#include <vector>

namespace atc {

class ProcessTitle final {
 public:
  /// Takes main's argv (and the environment after it); call before
  /// anything else reads argv or keeps a pointer from getenv().
  ProcessTitle(int argc, char** argv);
  ProcessTitle(const ProcessTitle&) = delete;
  ProcessTitle& operator=(const ProcessTitle&) = delete;

  /// Bytes a title can have.
  std::size_t capacity() const { return capacity_; }
  /// Shows `args` joined by spaces (cut to the capacity). main's argv
  /// strings are gone after it.
  void set(const std::vector<std::string>& args) const;

 private:
  char* area_ = nullptr;
  std::size_t capacity_ = 0;
};

}  // namespace atc
