#pragma once
// `contimo` over DDS: the same Backend, answered by contimod; plus `status` and `ping`.

#include <memory>
#include <string>

#include "backend.hpp"
#include "contimo_client/client.hpp"

namespace contimo::cli {

struct DdsOptions {
  int domain = 0;
  std::string profile;   //!< empty: the loopback profile
  double timeout_s = 2.0;
  std::string spread = "affinity";  //!< which instance takes a call when several serve (client::parse_spread)
  std::string instance;             //!< non-empty: only this daemon instance (its --instance-id) is asked
};

//! The client library's options for `options` (spread checked when parsed: std::invalid_argument otherwise).
client::ClientOptions client_options(const DdsOptions& options);
//! Checks for --spread and --instance: "" when valid, else what is wrong.
std::string spread_error(const std::string& name);
std::string instance_error(const std::string& id);

//! A backend that asks contimod. Throws std::runtime_error if the DDS entities cannot be created.
std::unique_ptr<Backend> make_dds_backend(const DdsOptions& options);
//! Prints the status topic: every daemon instance, or only `options.instance`. With `json` one object,
//! {"instances": [status object, ...]}, sorted by instance id. 0 if one was read, exit_status::unavailable if not.
int run_status(const DdsOptions& options, bool json);
//! 0 when the daemon answers a ping within the timeout, 1 otherwise (health checks).
int run_ping(const DdsOptions& options, bool json);

}  // namespace contimo::cli
