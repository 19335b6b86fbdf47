#pragma once
//! One daemon's status sample as `contimo status --json` prints it (shared with the HTTP gateway's /v1/status).

#include <nlohmann/json.hpp>

#include "contimo_client/service_status.hpp"

namespace contimo::cli {

nlohmann::json status_json(const client::ServiceStatus& s);

}  // namespace contimo::cli
