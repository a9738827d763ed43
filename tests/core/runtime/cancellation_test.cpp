// The host's Ctrl-C (core/runtime/cancellation.hpp), in forked children: the signals and the
// process-wide flag stay out of the test process.
#include "core/runtime/cancellation.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

/// A child installs the handler (and the cell's rule, if asked), says it is ready, waits for the
/// first SIGINT, then takes 300 ms to stop (a run finishing its step and its files) and exits
/// with 130. Its parent, this process, sends SIGINT twice, 50 ms apart, as the terminal's Ctrl-C
/// and mimic evaluate's copy of it reach a cell. Returns the child's wait status.
int status_after_two_sigints_from_the_parent(bool cell) {
  int ready[2];
  if (pipe(ready) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(ready[0]);
    mimic::install_interrupt_handler();
    if (cell) mimic::parents_sigint_is_no_second_ctrl_c();
    const char c = 'r';
    if (write(ready[1], &c, 1) != 1) _exit(2);
    while (!mimic::cancel_requested()) usleep(1000);
    usleep(300000);
    _exit(130);
  }
  close(ready[1]);
  char c = 0;
  const bool child_ready = read(ready[0], &c, 1) == 1;
  close(ready[0]);
  if (!child_ready) return -1;
  kill(pid, SIGINT);
  usleep(50000);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

}  // namespace

// A second Ctrl-C stops a mimic at once (the first asked it to stop cleanly); a cell of mimic
// evaluate takes its parent's SIGINT after the first for the same Ctrl-C and stops cleanly.
TEST(Cancellation, ASecondSigintStopsAtOnceButACellTakesItsParentsCopyForTheSameCtrlC) {
  const int run = status_after_two_sigints_from_the_parent(false);
  EXPECT_TRUE(WIFSIGNALED(run) && WTERMSIG(run) == SIGINT) << "status " << run;
  const int cell = status_after_two_sigints_from_the_parent(true);
  EXPECT_TRUE(WIFEXITED(cell) && WEXITSTATUS(cell) == 130) << "status " << cell;
}
