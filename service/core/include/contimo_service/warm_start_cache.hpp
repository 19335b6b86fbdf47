#pragma once
//! Constrained-IK warm starts: the last Ipopt primal-dual point per (client, robot), bounded in size and idle
//! time by the same BoundedCache as WarmCache (which holds Newton's last pose/actuation). A WarmStart is a few
//! hundred bytes.

#include <string>

#include "contimo/constrained_ik.hpp"
#include "contimo_service/bounded_cache.hpp"

namespace contimo::service {

class WarmStartCache : public BoundedCache<WarmStart> {
 public:
  using BoundedCache::BoundedCache;

  static std::string key(const std::string& client, const std::string& robot) { return client + '\x1f' + robot; }
};

}  // namespace contimo::service
