#pragma once
//! Ending a one-shot program without Fast DDS's static teardown. By the time main returns, every participant of
//! ours has been deleted (its goodbye sent, so contimod frees this client's reply writer at once), but
//! DomainParticipantFactory's destructor, run among the static destructors, then sleeps 100 ms unconditionally
//! (Fast DDS 2.9.1): two thirds of a warm `contimo ping`. After flushing what we printed, _exit skips it.
//! Sanitizer builds exit normally: LeakSanitizer reports from the exit handlers.

#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace contimo::cli {

[[noreturn]] inline void fast_exit(int code) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  std::exit(code);
#else
  _exit(code);
#endif
}

}  // namespace contimo::cli
