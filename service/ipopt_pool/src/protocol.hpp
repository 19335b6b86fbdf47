#pragma once
// The pool's wire format between the daemon side and a worker: frames of a 4-byte little-endian length and
// a JSON body. Doubles are printed with round-trip precision, so results are bit-identical across the pipe.

#include <chrono>
#include <optional>
#include <string>

#include "contimo/constrained_ik.hpp"

namespace contimo::pool::protocol {

constexpr std::size_t kMaxFrame = 16u << 20;

std::string encode_request(const std::string& robot, const ConstrainedIkRequest& r, const std::string& fault);
//! Throws std::exception on malformed input.
ConstrainedIkRequest decode_request(const std::string& body, std::string& robot, std::string& fault);

std::string encode_result(const ConstrainedIkResult& r, double solve_time_us);
//! Throws std::exception on malformed input.
ConstrainedIkResult decode_result(const std::string& body, double& solve_time_us);

std::string encode_ready();
bool is_ready(const std::string& body);

//! Blocking frame I/O on a file descriptor. write_frame: false on error (never raises SIGPIPE on sockets).
bool write_frame(int fd, const std::string& body);
//! How reading a frame ended.
enum class Read {
  frame,      //!< `body` holds the frame
  closed,     //!< end of stream or a read error: the worker died or closed its pipe
  timed_out,  //!< the deadline passed first
  oversized,  //!< the length prefix is over kMaxFrame: the peer is broken
};
//! Reads one frame before `deadline` (nullopt: wait forever).
Read read_frame(int fd, std::string& body, std::optional<std::chrono::steady_clock::time_point> deadline);

}  // namespace contimo::pool::protocol
