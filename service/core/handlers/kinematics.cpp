// ik/fk with the constant-curvature model and the client's warm start (its last solution on this robot).
#include "handlers.hpp"

namespace contimo::service {
namespace {

class KinematicsHandler final : public Handler {
 public:
  explicit KinematicsHandler(HandlerContext c) : c_(c) {}
  Where where() const override { return Where::solver; }
  std::optional<Refusal> validate(const Work& work) const override { return unknown_robot(work); }

  void handle(std::size_t, const Work& work, contimo_msgs::Reply& reply) override {
    const contimo_msgs::Request& r = work.request;
    const RobotModel& model = *work.robots->find(r.robot());  // validate() checked it, in the same set
    reply.model(static_cast<int32_t>(r.model()));
    // A seed in the request wins over the cache; the answer is cached either way (warm_start on).
    const bool use_cache = r.warm_start() && r.seed().empty();
    const std::string key = r.warm_start() ? WarmCache::key(work.caller, r.robot(), r.model()) : "";
    std::optional<WarmCache::Entry> cached;
    if (use_cache) cached = c_.cache.find(key);
    const auto t0 = Clock::now();
    Solution s;
    if (r.op() == contimo_msgs::OP_IK) {
      IkRequest q = wire::to_ik(r);
      if (cached) q.seed = cached->actuation;
      s = model.ik(q);
    } else {
      FkRequest q = wire::to_fk(r);
      if (cached) q.seed = cached->pose;
      s = model.fk(q);
    }
    reply.solve_time_us(us_since(t0));
    if (cached) s.seed_source = SeedSource::client_cache;
    if (r.warm_start() && s.status == Status::ok) c_.cache.put(key, WarmCache::Entry{s.pose, s.actuation, std::nullopt});
    wire::fill_reply(s, reply);
  }

 private:
  HandlerContext c_;
};

}  // namespace

std::unique_ptr<Handler> make_kinematics_handler(HandlerContext c) { return std::make_unique<KinematicsHandler>(c); }

}  // namespace contimo::service
