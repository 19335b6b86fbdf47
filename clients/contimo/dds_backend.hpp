#pragma once
// `contimo` over DDS: the same Backend, answered by contimod; plus `status` and `ping`.

#include <memory>
#include <string>

#include "backend.hpp"

namespace contimo::cli {

struct DdsOptions {
  int domain = 0;
  std::string profile;   //!< empty: the loopback profile
  double timeout_s = 2.0;
};

//! A backend that asks contimod. Throws std::runtime_error if the DDS entities cannot be created.
std::unique_ptr<Backend> make_dds_backend(const DdsOptions& options);
//! Prints the status topic (every daemon instance); 0 if at least one was read, 1 otherwise.
int run_status(const DdsOptions& options, bool json);
//! 0 when the daemon answers a ping within the timeout, 1 otherwise (health checks).
int run_ping(const DdsOptions& options, bool json);

}  // namespace contimo::cli
