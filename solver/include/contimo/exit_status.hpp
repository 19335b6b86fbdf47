#pragma once
//! The exit statuses of every contimo program, defined once (README, "Exit statuses"):
//!   0 ok, 1 a solver status that is not ok, 2 usage (CLI11's own parse errors included), 3 a robot file or robot
//!   name, 4 the service unavailable, timed out or overloaded (retryable).
//! Header only and free of any library: the programs include it, the solver does not use it.

#include <stdexcept>

namespace contimo::exit_status {

constexpr int ok = 0;
constexpr int not_ok = 1;
constexpr int usage = 2;
constexpr int robot = 3;
constexpr int unavailable = 4;

//! Thrown where a daemon did not answer, timed out, or answered with a service status (overloaded, deadline
//! exceeded, shutting down, internal): the caller may retry.
struct ServiceUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

//! The status for an error a program reports and exits on: unavailable for ServiceUnavailable, else robot (the
//! programs' other errors are robot files and names they could not load).
inline int of(const std::exception& e) { return dynamic_cast<const ServiceUnavailable*>(&e) ? unavailable : robot; }

//! What a CLI11 parse error exits with: App::exit prints the message (or the help, or the version) and gives
//! CLI11's own code, 0 for --help and --version; any other is a usage error.
template <class App, class ParseError>
int of_parse(App& app, const ParseError& e) {
  return app.exit(e) == 0 ? ok : usage;
}

}  // namespace contimo::exit_status
