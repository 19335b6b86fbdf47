#include "stop_signal.hpp"

#include <csignal>
#include <cstdio>
#include <initializer_list>
#include <unistd.h>

namespace contimo::cli {
namespace {
std::atomic<bool> g_stop{false};
void on_stop(int) { g_stop.store(true); }
}  // namespace

std::atomic<bool>& stop_requested() {
  static const bool installed = [] {
    struct sigaction sa {};
    sa.sa_handler = on_stop;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
    return true;
  }();
  (void)installed;
  return g_stop;
}

void progress_line(double fraction, double elapsed_s) {
  if (!isatty(STDERR_FILENO)) return;
  const int width = 30, filled = static_cast<int>(fraction * width + 0.5);
  std::fprintf(stderr, "\r[%.*s%.*s] %3d%%  %.1f s", filled, "##############################", width - filled,
               "------------------------------", static_cast<int>(fraction * 100 + 0.5), elapsed_s);
  std::fflush(stderr);
}

void end_progress_line() {
  if (isatty(STDERR_FILENO)) std::fputc('\n', stderr);
}

}  // namespace contimo::cli
