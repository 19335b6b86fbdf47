// ping: queued and taken like ik on the solver lane, not solved. Its round trip is the service's floor, so
// "ik vs ping" isolates the solve, and a ping under overload says overloaded.
#include "handlers.hpp"

namespace contimo::service {
namespace {

class PingHandler final : public Handler {
 public:
  Where where() const override { return Where::solver; }
  std::optional<Refusal> validate(const Work&) const override { return std::nullopt; }
  void handle(std::size_t, const Work&, contimo_msgs::Reply& reply) override {
    reply.status(static_cast<int32_t>(wire::Code::ok));
  }
};

}  // namespace

std::unique_ptr<Handler> make_ping_handler() { return std::make_unique<PingHandler>(); }

}  // namespace contimo::service
