#pragma once
//! The one seam between the IDL types and the solver types: request decoding with validation, Solution <->
//! Reply (the status codes are in code.hpp, which needs no IDL). Used by the daemon and by every client.

#include <cstdint>
#include <optional>
#include <string>

#include "contimo.h"
#include "contimo/types.hpp"
#include "contimo_wire/code.hpp"

namespace contimo::wire {

const char* to_string(contimo_msgs::Operation op);
//! "ping", "ik", "fk", "describe", "plan", "job_start", ... -> operation; nullopt otherwise.
std::optional<contimo_msgs::Operation> parse_operation(const std::string& name);
//!< OP_PING .. OP_EVALUATE (OP_JOB_FEEDBACK, 8, is a reply's only). Sizes the daemon's per-operation metrics.
inline constexpr int operation_count = 10;
static_assert(contimo_msgs::OP_EVALUATE + 1 == operation_count, "an appended operation: raise operation_count");

//! Limits checked before any solve.
inline constexpr std::size_t max_id_length = 128;
inline constexpr std::size_t max_robot_name_length = 128;
inline constexpr std::size_t vector_length = 3;
inline constexpr std::size_t max_vector_values = 16;  //!< IDL bound of Request.input and Request.seed
inline constexpr std::size_t max_motion_spec_length = 64 * 1024;  //!< plan: motion spec JSON [bytes]

//! A client id usable in a reply topic name: 1..max_id_length characters of [A-Za-z0-9._-].
bool valid_client_id(const std::string& id);

//! Checks the fields of a request for its operation (ids, operation, model, robot name length, sizes, NaN,
//! the sections it needs).
//! Returns the reason when the request is invalid. Does not look up the robot.
std::optional<std::string> validate(const contimo_msgs::Request& r);

//! IDL -> solver. Call validate() first; these only convert.
IkRequest to_ik(const contimo_msgs::Request& r);
FkRequest to_fk(const contimo_msgs::Request& r);

//! Solver -> IDL (request side, for clients).
void fill_ik(const IkRequest& in, contimo_msgs::Request& out);
void fill_fk(const FkRequest& in, contimo_msgs::Request& out);

//! Solution -> reply fields (status, message and every result field). Leaves ids, op and timing alone.
void fill_reply(const Solution& s, contimo_msgs::Reply& out);
//! Reply -> Solution (inverse of fill_reply; the status is clamped to the solver's range,
//! service statuses become invalid_request with the reply's message).
Solution to_solution(const contimo_msgs::Reply& r);

}  // namespace contimo::wire
