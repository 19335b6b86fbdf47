// See contimo/ipopt_process.hpp: why these replace Ipopt's timing clock and raise glibc's malloc thresholds.
#include "contimo/ipopt_process.hpp"

#include <malloc.h>
#include <sys/resource.h>

#include <atomic>
#include <ctime>

namespace {

std::atomic<bool> tuned{false};

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }

}  // namespace

namespace Ipopt {

// These definitions in the executable take the place of libipopt's own (ELF symbol interposition: libipopt calls
// them through its PLT). Signatures as in IpUtils.hpp (Number is double). Until configure_ipopt_process(true)
// they answer as Ipopt's own do (user and system time from getrusage).
double CpuTime() {
  if (tuned.load(std::memory_order_relaxed)) {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC_COARSE, &t);  // the vDSO: no system call
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return seconds(u.ru_utime);
}

double SysTime() {
  if (tuned.load(std::memory_order_relaxed)) return 0.0;
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return seconds(u.ru_stime);
}

}  // namespace Ipopt

namespace contimo::constrained {

void configure_ipopt_process(bool tune) {
  constexpr int kib128 = 128 * 1024;  // glibc's defaults, for tune = false
  // MUMPS's work arrays come from the heap, not a fresh mmap each, and the heap is not handed back after every
  // solve.
  mallopt(M_MMAP_THRESHOLD, tune ? 64 << 20 : kib128);
  mallopt(M_TRIM_THRESHOLD, tune ? 256 << 20 : kib128);
  mallopt(M_TOP_PAD, tune ? 16 << 20 : kib128);
  tuned.store(tune, std::memory_order_relaxed);
}

}  // namespace contimo::constrained
