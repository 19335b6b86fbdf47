#include "dds_planner.hpp"

#include <stdexcept>

namespace contimo::pnp {
namespace {

Trajectory refused(std::string message) {
  Trajectory t;
  t.status = Status::invalid_request;
  t.message = std::move(message);
  return t;
}

}  // namespace

PlanFn dds_planner(client::Client& c, client::CallOptions options) {
  return [&c, options](const std::string& robot, const MotionSpec& spec) -> std::future<Trajectory> {
    std::string text;
    try {
      text = motion_spec_to_json(spec);
    } catch (const std::invalid_argument& e) {
      std::promise<Trajectory> p;
      p.set_value(refused(e.what()));
      return p.get_future();
    }
    // Sent now; decoded when the scheduler collects it (deferred: no thread per request).
    return std::async(std::launch::deferred, [answer = c.plan_async(robot, text, options)]() mutable {
      client::Result r = answer.get();
      if (static_cast<int>(r.code) >= 100)
        return refused(std::string("contimod: ") + wire::to_string(r.code) + (r.message.empty() ? "" : ": " + r.message));
      return client::trajectory_of(r);
    });
  };
}

}  // namespace contimo::pnp
