// The host's stop request: Ctrl-C (SIGINT) sets it, every plugin sees it through the host
// table (mimic_host.progress answers "stop", mimic_host.cancelled reads it), and a long fit
// returns MIMIC_E_CANCELLED instead of being killed halfway through a file.
#pragma once

namespace mimic {

/// Async-signal-safe: sets a lock-free flag.
void request_cancel() noexcept;
bool cancel_requested() noexcept;
void clear_cancel() noexcept;
/// Installs a SIGINT handler that calls request_cancel (a second Ctrl-C kills the process).
void install_interrupt_handler();
/// From now on a SIGINT that the parent process sent after the first one is not a second Ctrl-C
/// (a cell of mimic evaluate: the terminal's Ctrl-C reaches it and the sweep passes it on too).
void parents_sigint_is_no_second_ctrl_c() noexcept;

}  // namespace mimic
