#pragma once
//! The status vocabulary of replies and client calls, without the IDL types: the client library's public headers
//! include this one, not wire.hpp (which needs the generated contimo.h). enum_mirrors.cpp checks that the IDL's
//! STATUS_* constants equal these codes.

#include <cstdint>

#include "contimo/types.hpp"

namespace contimo::wire {

//! Every status a reply (or a client call) can have. 0..6 mirror contimo::Status; 100+ are the service's.
enum class Code : int32_t {
  ok = 0,
  unreachable = 1,
  limit_violation = 2,
  not_converged = 3,
  invalid_request = 4,
  nearest_feasible = 5,
  singular = 6,
  overloaded = 100,
  deadline_exceeded = 101,
  shutting_down = 102,
  internal = 103,
  timeout = 104,  //!< client-side only: no reply within the timeout; never on the wire
};

const char* to_string(Code c);
//! The code of a solver status (same number).
inline Code to_code(Status s) { return static_cast<Code>(static_cast<int32_t>(s)); }
//! Every code, for reports.
inline constexpr Code all_codes[] = {Code::ok, Code::unreachable, Code::limit_violation, Code::not_converged,
                                     Code::invalid_request, Code::nearest_feasible, Code::singular,
                                     Code::overloaded, Code::deadline_exceeded, Code::shutting_down,
                                     Code::internal, Code::timeout};
inline constexpr int code_count = 12;
//! Dense index 0..code_count-1 of a code (for counters); code_count-1 for unknown numbers too (never happens).
int code_index(int32_t code);

}  // namespace contimo::wire
