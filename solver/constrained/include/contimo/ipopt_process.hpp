#pragma once
//! Process-wide tuning for a process whose work is Ipopt solves: the pool's worker (contimo-ipopt-worker) and the
//! constrained benchmark. `contimo_constrained_bench --benchmark_min_time=2` on the quiet 2-core VM, tuned vs
//! untuned in one run: tiny NLP (2 variables, 1 constraint) p50 5.9 vs 18.0 ms, CDR warm 7.2 vs 19.3 ms; what
//! remains is MUMPS's own per-call cost (solver/constrained/README.md, "Measured figures").
//!
//! What it changes, and why it is only for such processes:
//! - Ipopt 3.11 times every sub-step of every iteration with getrusage() (Ipopt::CpuTime, Ipopt::SysTime; there is
//!   no option to switch timing off before 3.12), about two thousand system calls per solve, slow on a VM. Linking
//!   this file defines Ipopt::CpuTime as the coarse monotonic clock (a single-threaded solve process: wall time
//!   is its CPU time to within the clock's few milliseconds) and Ipopt::SysTime as 0. They feed only Ipopt's
//!   timing statistics and max_cpu_time, which contimo does not set (deadlines are the pool's, by the wall clock).
//!   The definitions come with configure_ipopt_process(): a program that never calls it does not link them, and
//!   until it is called with true they answer as Ipopt's own.
//! - MUMPS allocates and frees its work arrays on every factorisation; above glibc's default mmap threshold
//!   (128 KiB) each one is a fresh mmap and page faults. Raising the mmap and trim thresholds keeps them in the
//!   heap: the process keeps its peak heap (a few MB) instead of returning it after every solve.
namespace contimo::constrained {

//! Call at the start of main(), before any solve. false restores glibc's malloc defaults and Ipopt's getrusage
//! clock (the benchmark measures both in one run). Not thread-safe with a solve in progress.
void configure_ipopt_process(bool tune = true);

}  // namespace contimo::constrained
