#include "airspace_sim/util/stop_signal.h"

#include <signal.h>
#include <unistd.h>

namespace atc {
namespace {

std::atomic<bool> g_stop{false};
unsigned g_grace_s = 0;  // written before the handlers are installed, read in them

extern "C" void on_stop_signal(int) {
  // alarm() is async-signal-safe; only the first request arms it, so a
  // second Ctrl-C does not push the bound back.
  if (!g_stop.exchange(true) && g_grace_s > 0) ::alarm(g_grace_s);
}

}  // namespace

std::atomic<bool>& stop_on_signals(unsigned grace_s) {
  g_grace_s = grace_s;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sa.sa_flags = SA_RESTART;  // as std::signal: interrupted system calls resume
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  if (grace_s > 0) {
    struct sigaction alarm_default {};
    alarm_default.sa_handler = SIG_DFL;
    sigemptyset(&alarm_default.sa_mask);
    ::sigaction(SIGALRM, &alarm_default, nullptr);
  }
  return g_stop;
}

}  // namespace atc
