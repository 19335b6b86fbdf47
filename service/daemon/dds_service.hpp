#pragma once
//! contimod's DDS side: participant, request/reply/status endpoints around the Engine.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "contimo_service/engine.hpp"

namespace contimo::service {

struct DaemonConfig {
  int domain = 0;
  std::string profile;  //!< XML profile file; empty: the loopback profile; "none": Fast DDS defaults
  EngineConfig engine;
  std::chrono::milliseconds status_period{1000};
  std::chrono::seconds stats_log_period{10};
  std::string instance_id;  //!< empty: host-pid; [A-Za-z0-9._-], its request partition's name (contimo_wire/instance.hpp)
  //! Also read requests that name no instance (the default partition). With several daemons on a domain at most
  //! one may, or a client that names none gets one answer from each.
  bool unaddressed = true;
  std::size_t max_clients = 1024;  //!< reply writers (one per client) at once; beyond, the least recently used goes
  std::size_t routes_per_participant = 4;  //!< reply routes of one DDS participant (a Client has one)
  bool require_security = false;   //!< refuse to start without the DDS Security plugins (secure profiles imply it)
  std::chrono::milliseconds ack_budget{500};  //!< at shutdown: waiting for clients to acknowledge their replies
  bool ros2 = false;  //!< also serve the status and ik under ROS 2's names and types (ros2_bridge.hpp)
};

//! Owns every DDS entity; created in dependency order, deleted in reverse. Throws std::runtime_error
//! when an entity cannot be created.
class DdsService {
 public:
  explicit DdsService(DaemonConfig config);
  ~DdsService();
  DdsService(const DdsService&) = delete;
  DdsService& operator=(const DdsService&) = delete;

  //! Starts the workers and the status publisher; requests are served from here on.
  void start();
  //! Stops admitting, drains, then tears every entity down. Idempotent.
  void stop();
  const std::string& instance_id() const { return config_.instance_id; }
  //! The profile the participant was made with (file, participant profile, security), for the log.
  const std::string& profile() const;
  Engine& engine();

 private:
  struct Impl;
  DaemonConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace contimo::service
