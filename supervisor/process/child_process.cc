#include "supervisor/process/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace atc {

std::string build_executable(const std::string& relative) {
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  const std::filesystem::path installed = self.parent_path() / std::filesystem::path(relative).filename();
  if (self.parent_path().filename() == "bin" && std::filesystem::exists(installed)) return installed.string();
  return (self.parent_path().parent_path() / relative).string();
}

std::string ExitStatus::describe() const {
  if (!note.empty()) return note;
  if (signal != 0) return std::string("killed by signal ") + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit code " + std::to_string(code);
}

namespace {
/// Blocks until child `pid` has ended or `timeout` passed (a pidfd becomes
/// readable when its process ends); true if it ended. Without pidfd support
/// (kernel < 5.3) it reports "not ended" at once and the caller escalates.
bool wait_for_end(pid_t pid, std::chrono::milliseconds timeout) {
  const int fd = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
  if (fd < 0) return false;
  struct pollfd p {fd, POLLIN, 0};
  int r = 0;
  const auto until = std::chrono::steady_clock::now() + timeout;
  do {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    r = ::poll(&p, 1, static_cast<int>(std::max<long>(0, left.count())));
  } while (r < 0 && errno == EINTR);
  ::close(fd);
  return r > 0;
}

/// How a waited-for child ended, from wait4's status and usage.
ExitStatus ended(int st, const struct rusage& u) {
  const double cpu_ms = (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
  return WIFSIGNALED(st) ? ExitStatus{0, WTERMSIG(st), u.ru_maxrss, cpu_ms, {}}
                         : ExitStatus{WEXITSTATUS(st), 0, u.ru_maxrss, cpu_ms, {}};
}
}  // namespace

std::unique_ptr<ChildProcess> ChildProcess::adopt(pid_t pid) { return std::unique_ptr<ChildProcess>(new ChildProcess(pid)); }

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& log_path, int pass_fd) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot open log " + log_path + ": " + std::strerror(errno));
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(log);
    throw std::runtime_error("cannot fork for " + argv.front() + ": " + std::strerror(errno));
  }
  if (pid_ == 0) {
    // Child: only async-signal-safe calls until exec.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    // Fast DDS opens its sockets without close-on-exec: without this every
    // agent would hold the supervisor's UDP ports open (seen with ss), and a
    // restarted supervisor could find its own ports taken.
    if (pass_fd == 3) {
      ::fcntl(3, F_SETFD, 0);  // dup2 onto itself would keep close-on-exec
    } else if (pass_fd >= 0) {
      ::dup2(pass_fd, 3);
    }
    ::close_range(pass_fd >= 0 ? 4 : 3, ~0U, 0);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execv(args[0], args.data());
    const char msg[] = "exec failed\n";
    if (::write(STDERR_FILENO, msg, sizeof msg - 1) < 0) {
    }
    ::_exit(127);
  }
  ::close(log);
}

ChildProcess::~ChildProcess() {
  if (running()) stop();
}

bool ChildProcess::poll() {
  if (status_) return true;
  int st = 0;
  struct rusage usage {};
  const pid_t r = ::wait4(pid_, &st, WNOHANG, &usage);
  if (r == pid_) {
    status_ = ended(st, usage);
    return true;
  }
  return false;
}

void ChildProcess::signal(int sig) const {
  if (!status_) ::kill(pid_, sig);
}

void ChildProcess::stop(std::chrono::milliseconds grace) {
  if (poll()) return;
  ::kill(pid_, SIGTERM);
  if (wait_for_end(pid_, grace) && poll()) return;
  ::kill(pid_, SIGKILL);
  int st = 0;
  struct rusage usage {};
  pid_t r = -1;
  do {
    r = ::wait4(pid_, &st, 0, &usage);
  } while (r < 0 && errno == EINTR);
  status_ = r == pid_ ? ended(st, usage) : ExitStatus{0, SIGKILL, 0, 0.0, {}};
}

}  // namespace atc
