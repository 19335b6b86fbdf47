#pragma once
//! The handlers of service/core/handlers/, one file each, and the state they share. Private to the engine.

#include <array>
#include <memory>

#include "contimo_service/engine_config.hpp"
#include "contimo_service/handler.hpp"
#include "contimo_service/jobs.hpp"
#include "contimo_service/robot_set.hpp"
#include "contimo_service/warm_cache.hpp"

namespace contimo::service {

//! What the engine lends its handlers; outlives them.
struct HandlerContext {
  const EngineConfig& config;
  WarmCache& cache;   //!< warm starts of ik/fk (both models), keyed by caller, robot and model
  JobManager& jobs;
};

using HandlerTable = std::array<std::unique_ptr<Handler>, handler_count>;

//! Every handler, at its HandlerId's index. The constrained one starts the Ipopt worker processes (throws when
//! one cannot start) unless EngineConfig::ipopt_workers is 0.
HandlerTable make_handlers(HandlerContext context);

std::unique_ptr<Handler> make_ping_handler();
std::unique_ptr<Handler> make_describe_handler();
std::unique_ptr<Handler> make_kinematics_handler(HandlerContext context);
std::unique_ptr<Handler> make_kinetostatic_handler(HandlerContext context);
std::unique_ptr<Handler> make_plan_handler(HandlerContext context);
std::unique_ptr<Handler> make_jobs_handler(HandlerContext context);
std::unique_ptr<Handler> make_evaluate_handler(HandlerContext context);

//! The constrained-IK handler, with what the engine reports of its Ipopt pool.
class ConstrainedHandler : public Handler {
 public:
  virtual int ipopt_workers() const = 0;
  virtual std::uint64_t ipopt_restarts() const = 0;
  virtual void expire() = 0;  //!< idle warm starts
  //! The workers restart on the robot files in `dir` (IpoptPool::reload_robots) / start there after a crash.
  virtual void reload_robots(const std::string& dir) = 0;
  virtual void set_robot_dir(const std::string& dir) = 0;
};
std::unique_ptr<ConstrainedHandler> make_constrained_handler(HandlerContext context);

//! The time since t0 [µs] (Reply.solve_time_us).
inline double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

}  // namespace contimo::service
