#pragma once
// Ctrl-C, SIGTERM and SIGHUP cancel a long command (a daemon job, or the local run) instead of killing the
// process, so a daemon job does not go on computing for nobody (as `contimo workspace` does).

#include <atomic>

namespace contimo::cli {

//! Installs the handlers (once) and returns the flag they set.
std::atomic<bool>& stop_requested();
//! A progress bar on stderr when it is a terminal (scripts and tests read stdout and keep a clean stderr).
void progress_line(double fraction, double elapsed_s);
//! Ends the progress bar's line (nothing when stderr is not a terminal: no bar was drawn).
void end_progress_line();

}  // namespace contimo::cli
