#pragma once
//! A job's state, without the IDL types (the client library's public headers use it; JobReply.state carries it
//! as the IDL's JOB_* numbers, which enum_mirrors.cpp checks equal these).

#include <cstdint>

namespace contimo::wire {

enum class JobState : int32_t {
  queued = 0,
  running = 1,
  completed = 2,
  cancelled = 3,
  failed = 4,
};

//! "queued", "running", "completed", "cancelled", "failed"; "unknown" for a number outside the enum (a reply
//! from a newer or broken peer).
const char* to_string(JobState s);

//! Queued or running: the job may still change.
inline bool is_active(JobState s) { return s == JobState::queued || s == JobState::running; }

}  // namespace contimo::wire
