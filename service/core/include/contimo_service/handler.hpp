#pragma once
//! One handler per operation. The engine admits (wire::validate, then the handler's validate), puts the request
//! where the handler says (answered on the intake thread, or queued on a lane) and sends what handle() filled
//! in; it knows nothing of any operation. Adding an operation: an IDL section, a wire converter, one handler
//! file in service/core/handlers/, one line in handler_for() and make_handlers().

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "contimo_service/work.hpp"
#include "contimo_wire/wire.hpp"

namespace contimo::service {

//! The one place a request's operation (and model, and sections) chooses its handler. Call after wire::validate.
HandlerId handler_for(const contimo_msgs::Request& request);

//! Where a handler's requests are served.
enum class Where {
  intake,       //!< at once, on the transport's thread: cheap and never blocking (describe, jobs)
  solver,       //!< the solver lane: one thread per core
  constrained,  //!< the constrained lane: one thread per Ipopt worker process
};

//! A refusal before any work: the code and the message the client gets.
struct Refusal {
  wire::Code code = wire::Code::invalid_request;
  std::string message;
};

class Handler {
 public:
  virtual ~Handler() = default;
  virtual Where where() const = 0;
  //! Plans: one caller's take at most EngineConfig::client_heavy solver threads while others wait.
  virtual bool heavy() const { return false; }
  //! The daemon's own checks after wire::validate (the robot is served, the feature is on); nullopt: admitted.
  virtual std::optional<Refusal> validate(const Work& work) const = 0;
  //! Serves one admitted request: fills status, message and result fields (the engine adds ids and op).
  //! `thread` is the lane thread's index (0 on the intake thread). Must not throw.
  virtual void handle(std::size_t thread, const Work& work, contimo_msgs::Reply& reply) = 0;
};

//! A refusal for an unknown robot, nullopt when the set serves it.
std::optional<Refusal> unknown_robot(const Work& work);

}  // namespace contimo::service
