#include "contimo/types.hpp"

namespace contimo {

const char* to_string(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::unreachable: return "unreachable";
    case Status::limit_violation: return "limit_violation";
    case Status::not_converged: return "not_converged";
    case Status::invalid_request: return "invalid_request";
    case Status::nearest_feasible: return "nearest_feasible";
    case Status::singular: return "singular";
    case Status::cancelled: return "cancelled";
    case Status::overloaded: return "overloaded";
    case Status::deadline_exceeded: return "deadline_exceeded";
    case Status::shutting_down: return "shutting_down";
    case Status::internal: return "internal";
    case Status::timeout: return "timeout";
  }
  return "unknown";
}

const char* to_string(LimitKind k) {
  switch (k) {
    case LimitKind::none: return "none";
    case LimitKind::actuation: return "actuation";
    case LimitKind::bending: return "bending";
    case LimitKind::passive_joint: return "passive_joint";
  }
  return "unknown";
}

const char* to_string(SeedSource s) {
  switch (s) {
    case SeedSource::default_seed: return "default";
    case SeedSource::request: return "request";
    case SeedSource::client_cache: return "client_cache";
  }
  return "unknown";
}

const char* to_string(RobotType t) { return t == RobotType::cdr ? "cdr" : "planar"; }

}  // namespace contimo
