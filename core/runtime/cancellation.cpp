#include "core/runtime/cancellation.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <csignal>

namespace mimic {

namespace {
std::atomic<bool> g_cancel{false};
std::atomic<bool> g_parents_copy_is_no_repeat{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the flags are read in a signal handler");

extern "C" void on_interrupt(int, siginfo_t* info, void*) {
  if (!g_cancel.exchange(true)) return;  // the first Ctrl-C: stop cleanly
  // A cell of mimic evaluate gets the terminal's Ctrl-C (it is in the sweep's process group) and
  // then the sweep's copy of it, sent to cells that might not have had it: that is no second one.
  if (g_parents_copy_is_no_repeat.load() && info && info->si_code == SI_USER &&
      info->si_pid == getppid())
    return;
  std::signal(SIGINT, SIG_DFL);  // the second Ctrl-C: stop now
  std::raise(SIGINT);
}
}  // namespace

void request_cancel() noexcept { g_cancel.store(true); }
bool cancel_requested() noexcept { return g_cancel.load(std::memory_order_relaxed); }
void clear_cancel() noexcept { g_cancel.store(false); }
void install_interrupt_handler() {
  struct sigaction action {};
  action.sa_sigaction = on_interrupt;
  action.sa_flags = SA_SIGINFO | SA_RESTART;  // as std::signal's BSD semantics on glibc
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}
void parents_sigint_is_no_second_ctrl_c() noexcept { g_parents_copy_is_no_repeat.store(true); }

}  // namespace mimic
