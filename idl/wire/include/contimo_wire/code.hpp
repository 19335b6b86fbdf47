#pragma once
//! The status vocabulary of replies and client calls, without the IDL types: the client library's public headers
//! include this one, not wire.hpp (which needs the generated contimo.h). enum_mirrors.cpp checks that the IDL's
//! STATUS_* constants equal these codes.

#include <cstdint>

#include "contimo/types.hpp"

namespace contimo::wire {

//! Every status a reply (or a client call) can have: the one status enum, contimo::Status (contimo/types.hpp).
using Code = Status;
using contimo::to_string;

//! Every code, for reports.
inline constexpr Code all_codes[] = {Code::ok, Code::unreachable, Code::limit_violation, Code::not_converged,
                                     Code::invalid_request, Code::nearest_feasible, Code::singular,
                                     Code::cancelled, Code::overloaded, Code::deadline_exceeded, Code::shutting_down,
                                     Code::internal, Code::timeout};
inline constexpr int code_count = 13;
//! Dense index 0..code_count-1 of a code (for counters); code_count-1 for unknown numbers too (never happens).
int code_index(int32_t code);

}  // namespace contimo::wire
