#pragma once
// How the DDS clients (contimo's backends: dds_backend.cpp, kinetostatic_dds.cpp; contimo-gateway) turn a
// contimod answer into the error the local backend would have thrown, so both say failures the same way.

#include <stdexcept>
#include <string>

#include "contimo/exit_status.hpp"
#include "contimo_client/client.hpp"

namespace contimo::cli {

//! The daemon prefixes validation messages with the operation ("ik: ..."); the local backend does not.
inline std::string strip_op(const std::string& message, const char* op) {
  const std::string prefix = std::string(op) + ": ";
  return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

//! A service status (overloaded, deadline_exceeded, timeout, ...) as an error naming the daemon (exit status 4).
inline exit_status::ServiceUnavailable service_failure(const client::Result& r) {
  return exit_status::ServiceUnavailable(std::string("contimod: ") + wire::to_string(r.code) +
                            (r.message.empty() ? "" : ": " + r.message));
}

}  // namespace contimo::cli
