// Constrained IK: its own lane, one thread per Ipopt worker process, so a slow constrained solve blocks only a
// constrained thread and never the ik/fk/ping workers. Newton runs here (for the fallback policy), Ipopt only in
// the IpoptPool's worker processes: the daemon does not link Ipopt at all (service/FAST-DDS-NOTES.md: Ipopt 3.11
// with MUMPS crashes when two threads of one process run it).
#include "contimo_pool/ipopt_pool.hpp"
#include "contimo_service/warm_start_cache.hpp"
#include "contimo_wire/constrained_wire.hpp"
#include "handlers.hpp"

namespace contimo::service {
namespace {

// As ConstrainedIk's fallback: Newton's answer stands when it also keeps the constraints Newton does not know.
bool newton_answer_holds(const RobotModel& m, const Solution& s, const ConstrainedOptions& o) {
  if (s.status != Status::ok) return false;
  if (m.type() == RobotType::cdr && o.interference && tube_clearance(m, s).minCoeff() < 0.0) return false;
  if (o.interference && structural_interference(m, s).interferes()) return false;
  return !(o.min_singularity > 0.0) || s.singularity.min_b >= o.min_singularity;
}

class Constrained final : public ConstrainedHandler {
 public:
  explicit Constrained(HandlerContext c) : c_(c), warm_(c.config.warm_cache_capacity, c.config.warm_cache_idle) {
    if (c.config.ipopt_workers <= 0) return;
    pool::PoolConfig pc;
    pc.worker_path = c.config.ipopt_worker_path;
    pc.workers = c.config.ipopt_workers;
    pc.robot_dir = c.config.robot_dir;
    pc.allow_fault_injection = c.config.allow_fault_injection;
    pool_ = std::make_unique<pool::IpoptPool>(pc);  // throws when a worker cannot start: the daemon says why
  }

  Where where() const override { return Where::constrained; }

  std::optional<Refusal> validate(const Work& work) const override {
    if (!pool_) return Refusal{wire::Code::invalid_request,
                               "ik: constrained IK is off in this daemon (started with --ipopt-workers 0)"};
    if (!wire::constrained_fault(work.request).empty() && !c_.config.allow_fault_injection)
      return Refusal{wire::Code::invalid_request,
                     "ik: fault injection is off in this daemon (tests start it with --allow-fault-injection)"};
    return unknown_robot(work);
  }

  void handle(std::size_t, const Work& work, contimo_msgs::Reply& reply) override {
    const contimo_msgs::Request& r = work.request;
    const RobotModel& model = *work.robots->find(r.robot());
    reply.model(static_cast<int32_t>(r.model()));
    ConstrainedIkRequest q = wire::to_constrained(r);
    const auto t0 = Clock::now();
    if (q.policy == ConstrainedPolicy::fallback) {
      ConstrainedIkResult newton;
      newton.solution = model.ik(IkRequest{q.target, q.seed});
      if (newton_answer_holds(model, newton.solution, q.options)) {
        reply.solve_time_us(us_since(t0));
        wire::fill_reply(newton, reply);
        return;
      }
    }
    // The worker repeats Newton for the fallback policy (microseconds) and so answers exactly as ConstrainedIk.
    const std::string key = WarmStartCache::key(work.caller, r.robot());
    bool warm = false;
    if (r.warm_start())
      if (auto w = warm_.find(key)) {
        q.warm_start = std::move(*w);
        warm = true;
      }
    pool::PoolReply p = pool_->solve(r.robot(), q, work.deadline, wire::constrained_fault(r));
    if (p.status != Status::ok) {
      reply.status(static_cast<int32_t>(p.status));
      reply.message(p.message);
      return;
    }
    ConstrainedIkResult& res = p.result;
    const Status st = res.solution.status;
    if (r.warm_start() && res.used_ipopt() && !res.warm_start.empty() &&
        (st == Status::ok || st == Status::nearest_feasible))
      warm_.put(key, res.warm_start);
    if (warm && res.used_ipopt() && res.ipopt->warm_started) res.solution.seed_source = SeedSource::client_cache;
    reply.solve_time_us(us_since(t0));  // Newton, the pipe and the worker's solve: what the daemon spent
    wire::fill_reply(res, reply);
  }

  int ipopt_workers() const override { return pool_ ? pool_->size() : 0; }
  std::uint64_t ipopt_restarts() const override { return pool_ ? pool_->restarts() : 0; }
  void expire() override { warm_.expire(); }
  void reload_robots(const std::string& dir) override {
    if (pool_) pool_->reload_robots(dir);
  }
  void set_robot_dir(const std::string& dir) override {
    if (pool_) pool_->set_robot_dir(dir);
  }

 private:
  HandlerContext c_;
  WarmStartCache warm_;  // Ipopt's primal-dual state per (caller, robot): a separate kind of warm start
  std::unique_ptr<pool::IpoptPool> pool_;  // null with ipopt_workers 0: every request is refused
};

}  // namespace

std::unique_ptr<ConstrainedHandler> make_constrained_handler(HandlerContext c) {
  return std::make_unique<Constrained>(c);
}

}  // namespace contimo::service
