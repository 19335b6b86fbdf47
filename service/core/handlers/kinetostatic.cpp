// ik/fk with the kinetostatic model (Request.model MODEL_KINETOSTATIC): the load from Request.load, the warm start
// from this client's last kinetostatic solution on this robot (the warm cache keeps its shooting state).
#include "contimo_wire/kinetostatic_wire.hpp"
#include "handlers.hpp"

namespace contimo::service {
namespace {

class KinetostaticHandler final : public Handler {
 public:
  explicit KinetostaticHandler(HandlerContext c) : c_(c) {}
  Where where() const override { return Where::solver; }
  std::optional<Refusal> validate(const Work& work) const override { return unknown_robot(work); }

  void handle(std::size_t, const Work& work, contimo_msgs::Reply& reply) override {
    const contimo_msgs::Request& r = work.request;
    const KinetostaticModel& model = *work.robots->kinetostatic(r.robot());  // every served robot has one
    reply.model(static_cast<int32_t>(r.model()));
    // The cache key carries the model, so a constant-curvature entry never seeds a kinetostatic solve.
    const std::string key = r.warm_start() ? WarmCache::key(work.caller, r.robot(), r.model()) : "";
    std::optional<ShootingState> warm;
    if (r.warm_start()) {
      if (auto cached = c_.cache.find(key); cached && cached->rods)
        warm = ShootingState{*cached->rods, cached->actuation, cached->pose};
    }
    const auto t0 = Clock::now();
    KinetostaticResult s;
    if (r.op() == contimo_msgs::OP_IK) {
      KinetostaticIkRequest q = wire::to_kinetostatic_ik(r);
      q.warm_start = warm;
      s = model.ik(q);  // a planar robot's model answers invalid_request ("defined for the CDR only")
    } else {
      KinetostaticFkRequest q = wire::to_kinetostatic_fk(r);
      q.warm_start = warm;
      s = model.fk(q);
    }
    reply.solve_time_us(us_since(t0));
    // The model says `request` when the given warm start converged; a cached state that did not falls back to
    // the constant-curvature seed and stays default_seed.
    if (warm && s.seed_source == SeedSource::request) s.seed_source = SeedSource::client_cache;
    if (r.warm_start() && s.status == Status::ok)
      c_.cache.put(key, WarmCache::Entry{s.state.position, s.state.actuation, s.state.rods});
    wire::fill_reply(s, reply);
  }

 private:
  HandlerContext c_;
};

}  // namespace

std::unique_ptr<Handler> make_kinetostatic_handler(HandlerContext c) {
  return std::make_unique<KinetostaticHandler>(c);
}

}  // namespace contimo::service
