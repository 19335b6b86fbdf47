#pragma once
//! The engine's settings (contimod's flags fill them; tests set them directly).

#include <chrono>
#include <cstddef>
#include <string>

#include "contimo_service/jobs.hpp"

namespace contimo::service {

struct EngineConfig {
  std::string robot_dir;                          //!< empty: contimo::default_robot_dir()
  int workers = 0;                                //!< 0: one per core
  std::size_t queue_capacity = 256;               //!< requests waiting for a worker, beyond which: overloaded
  std::size_t client_queue = 128;                 //!< of those, one client's at most (beyond: overloaded, to it)
  std::size_t client_heavy = 1;                   //!< plans of one client solved at once while others wait
  std::chrono::microseconds default_deadline{std::chrono::milliseconds(1000)};
  std::chrono::microseconds max_deadline{std::chrono::seconds(60)};
  std::size_t warm_cache_capacity = 10000;        //!< (client, robot, model) entries
  std::chrono::milliseconds warm_cache_idle{std::chrono::minutes(5)};
  std::chrono::milliseconds drain_budget{std::chrono::milliseconds(500)};  //!< at shutdown; then shutting_down
  std::chrono::microseconds test_solve_delay{0};  //!< tests only: extra time per solve (to fill the queue)
  // Constrained IK (handlers/constrained.cpp): Ipopt worker processes, each fed by one thread of its own lane.
  int ipopt_workers = 2;                          //!< 0: constrained IK is refused (invalid_request)
  std::string ipopt_worker_path;                  //!< empty: IpoptPool::default_worker_path()
  bool allow_fault_injection = false;             //!< tests only: obey a request's constrained fault
  std::size_t constrained_queue_capacity = 64;    //!< constrained requests waiting, beyond which: overloaded
  JobConfig jobs;                                 //!< long-running jobs (jobs.hpp)
  //! plan: samples per request at most (bounded work and reply size: 5000 samples are a 0.76 MB reply)
  std::size_t max_plan_samples = 5000;
};

}  // namespace contimo::service
