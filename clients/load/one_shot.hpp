#pragma once
//! `contimo-load one-shot`: what a script, a health check or a cron job pays for asking contimod once. Each run
//! is a whole `contimo` process (start, discovery, the answer, teardown, exit), timed from spawn to exit. The
//! same command with `--local` (the same process without DDS: loading, parsing, the solve) runs in the same
//! session as the baseline, so the report separates the service's share from the program's own.

#include <string>
#include <vector>

namespace contimo::load {

struct OneShotOptions {
  std::string cli;                     //!< the contimo program
  std::vector<std::string> command;    //!< its arguments after --domain N (e.g. ik --robot cdr --position ...)
  int domain = 0;
  int runs = 100;                      //!< sequential runs
  int rounds = 20;                     //!< rounds of `parallel` processes started at once (0: none)
  int parallel = 6;
  int timeout_ms = 5000;               //!< a run still going then is killed and counted as failed
  double duration_s = 300;             //!< stop starting runs after this long
  bool json = false;
};

//! Runs the measurement and prints the report; exit code 0 when no run failed.
int run_one_shot(const OneShotOptions& o);

//! The contimo program beside this one (installed: the same bin folder; build tree: ../contimo/contimo), else
//! "contimo".
std::string default_cli();

}  // namespace contimo::load
