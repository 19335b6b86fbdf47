#pragma once
//! Process-wide tuning for a process whose work is Ipopt solves: the pool's worker (contimo-ipopt-worker) and the
//! constrained benchmark. Measured on a tiny NLP (2 variables, 1 constraint, 7.5 iterations) on the 2-core VM:
//! 11.8 ms per solve untuned, 7.3 ms with Ipopt's timing clock replaced, 5.2 ms with the malloc settings as well;
//! what remains is MUMPS's own per-call cost (solver/constrained/README.md, "Performance").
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
