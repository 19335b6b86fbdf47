#pragma once
// The scheduler's PlanFn over contimod: each call sends one plan request at once (asynchronous, the
// scheduler bounds how many are in flight) and the future yields the daemon's trajectory.

#include "contimo_client/client.hpp"
#include "scheduler.hpp"

namespace contimo::pnp {

//! Plans through `client` (which must outlive the returned function). A service failure (timeout, overloaded,
//! ...) becomes a refused job whose message names it, so the schedule still shows every job.
PlanFn dds_planner(client::Client& client, client::CallOptions options);

}  // namespace contimo::pnp
