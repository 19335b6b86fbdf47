#pragma once
//! Warm-start state: the last solution per (client, robot, model), bounded in size and idle time.

#include <optional>
#include <string>

#include "contimo/types.hpp"
#include "contimo_service/bounded_cache.hpp"

namespace contimo::service {

//! What a Newton (planar) or kinetostatic solve leaves behind for the next request of the same key.
struct WarmEntry {
  Vec3 pose = Vec3::Zero();
  Vec3 actuation = Vec3::Zero();
  //! Kinetostatic model only: the rods' shooting unknowns (contimo::ShootingState::rods; with pose and
  //! actuation, the whole warm start). Kept here so that one bound and one expiry cover both models.
  std::optional<Eigen::Matrix<double, 12, 1>> rods;
};

class WarmCache : public BoundedCache<WarmEntry> {
 public:
  using Entry = WarmEntry;
  using BoundedCache::BoundedCache;

  static std::string key(const std::string& client, const std::string& robot, int model) {
    return client + '\x1f' + robot + '\x1f' + std::to_string(model);
  }
};

}  // namespace contimo::service
