#include "contimo_service/engine.hpp"

#include <algorithm>
#include <thread>

#include "handlers/handlers.hpp"

namespace contimo::service {
namespace {

double us_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

}  // namespace

Engine::Engine(EngineConfig config, ReplySink& sink)
    : config_(std::move(config)), sink_(sink), robots_(RobotSet::load(config_.robot_dir)),
      cache_(config_.warm_cache_capacity, config_.warm_cache_idle) {
  jobs_ = std::make_unique<JobManager>(config_.jobs, [this](const Route& rt, contimo_msgs::Reply& r) {
    sink_.send(rt, r);
  });
  handlers_ = make_handlers(HandlerContext{config_, cache_, *jobs_});
  constrained_ = static_cast<ConstrainedHandler*>(&handler(HandlerId::constrained));
  if (constrained_->ipopt_workers() > 0) {
    // Running workers loaded --robot-dir just now, as the set did; a replacement loads the set's own copies.
    try {
      constrained_->set_robot_dir(snapshots_.take(*robots_));
    } catch (const std::exception&) {  // no temporary directory: replacements read --robot-dir as before
    }
  }

  const auto serve = [this](std::size_t thread, const Work& w, contimo_msgs::Reply& r) {
    handler(w.handler).handle(thread, w, r);
  };
  const auto finish = [this](const Work& w, contimo_msgs::Reply& r) { this->finish(w, r); };
  Lane::Config solver;
  solver.queue_name = "request queue";
  solver.items = "requests";
  solver.capacity = config_.queue_capacity;
  solver.per_caller = config_.client_queue;
  solver.heavy_per_caller = config_.client_heavy;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  solver.threads = config_.workers > 0 ? static_cast<std::size_t>(config_.workers) : cores;
  solver.drain_budget = config_.drain_budget;
  const auto delay = config_.test_solve_delay;
  solver_ = std::make_unique<Lane>(
      solver,
      [serve, delay](std::size_t thread, const Work& w, contimo_msgs::Reply& r) {
        if (delay.count() > 0 && w.handler != HandlerId::ping) std::this_thread::sleep_for(delay);
        serve(thread, w, r);
      },
      finish, in_flight_);
  if (constrained_->ipopt_workers() > 0) {
    Lane::Config lane;
    lane.queue_name = "constrained-IK queue";
    lane.items = "constrained requests";
    lane.capacity = config_.constrained_queue_capacity;
    lane.per_caller = std::max<std::size_t>(1, config_.constrained_queue_capacity / 2);
    lane.threads = static_cast<std::size_t>(constrained_->ipopt_workers());
    lane.drain_budget = config_.drain_budget;  // runs alongside the solver lane's
    constrained_lane_ = std::make_unique<Lane>(lane, serve, finish, in_flight_);
  }
}

Engine::~Engine() { stop(); }

void Engine::start() {
  if (stopping_.load()) return;
  solver_->start();
  if (constrained_lane_) constrained_lane_->start();
}

std::shared_ptr<const RobotSet> Engine::robot_set() const {
  std::lock_guard<std::mutex> lock(robots_mutex_);
  return robots_;
}

Engine::Reload Engine::reload_robots() {
  std::lock_guard<std::mutex> serial(reload_mutex_);
  Reload out;
  std::shared_ptr<const RobotSet> fresh;
  try {
    fresh = RobotSet::load(config_.robot_dir);  // off the lock: admission goes on with the old set meanwhile
  } catch (const std::exception& e) {  // RobotFileError names the file and the problem
    ++reload_failures_;
    out.message = e.what();
    out.robots = robot_set()->names();
    return out;
  }
  {
    std::lock_guard<std::mutex> lock(robots_mutex_);
    robots_ = fresh;  // the old set lives on in the Work of requests and jobs still holding it
  }
  try {
    constrained_->reload_robots(snapshots_.take(*fresh));
  } catch (const std::exception& e) {  // no copy: the workers keep the previous robots; the daemon says so
    out.message = std::string("the Ipopt workers keep the previous robots (no copy of the new files: ") + e.what() + ")";
  }
  ++reloads_;
  out.ok = true;
  out.robots = fresh->names();
  return out;
}

Lane* Engine::lane_of(const Handler& h) const {
  switch (h.where()) {
    case Where::intake: return nullptr;
    case Where::solver: return solver_.get();
    case Where::constrained: return constrained_lane_.get();  // the handler refuses when the lane is off
  }
  return nullptr;
}

void Engine::finish(const Work& work, contimo_msgs::Reply& reply) {
  const contimo_msgs::Request& request = work.request;
  reply.client_id(request.client_id());
  reply.request_id(request.request_id());
  reply.op(request.op());
  reply.sent_ns(request.sent_ns());
  sink_.send(work.route, reply);
  metrics_.record(request.op(), reply.status(), us_between(work.received, Clock::now()));
}

void Engine::refuse(const Work& work, wire::Code code, std::string message) {
  contimo_msgs::Reply reply;
  reply.status(static_cast<int32_t>(code));
  reply.message(std::move(message));
  finish(work, reply);
}

void Engine::submit(contimo_msgs::Request&& request, const Route& route, Clock::time_point received) {
  metrics_.received();
  Work work{std::move(request), route, received, received, {}, HandlerId::count, nullptr};
  if (auto problem = wire::validate(work.request)) {
    refuse(work, wire::Code::invalid_request, std::move(*problem));
    return;
  }
  if (stopping_.load()) {
    refuse(work, wire::Code::shutting_down, "the service is shutting down");
    return;
  }
  work.handler = handler_for(work.request);
  if (work.handler == HandlerId::count) {  // cannot happen: wire::validate refuses unknown operations
    refuse(work, wire::Code::invalid_request,
           std::string(wire::to_string(work.request.op())) + ": this daemon does not serve it");
    return;
  }
  work.robots = robot_set();
  Handler& h = handler(work.handler);
  if (auto refusal = h.validate(work)) {
    refuse(work, refusal->code, std::move(refusal->message));
    return;
  }
  Lane* lane = lane_of(h);
  if (!lane) {  // intake: cheap, never blocking
    contimo_msgs::Reply reply;
    h.handle(0, work, reply);
    finish(work, reply);
    return;
  }
  const uint64_t asked = work.request.deadline_ns();
  auto budget = asked == 0 ? config_.default_deadline
                           : std::chrono::duration_cast<std::chrono::microseconds>(
                                 std::chrono::nanoseconds(std::min<uint64_t>(asked, uint64_t{1} << 62)));
  work.deadline = received + std::min(budget, config_.max_deadline);
  work.caller = caller_key(route, work.request.client_id());
  lane->submit(std::move(work), h.heavy());
}

int Engine::ipopt_workers() const { return constrained_->ipopt_workers(); }

std::uint64_t Engine::ipopt_restarts() const { return constrained_->ipopt_restarts(); }

void Engine::expire_caches() {
  cache_.expire();
  constrained_->expire();
  jobs_->expire();
}

void Engine::participant_gone(const eprosima::fastrtps::rtps::GuidPrefix_t& participant) {
  jobs_->cancel_owned_by(participant_hex(participant));
}

void Engine::stop() {
  stopping_.store(true);
  // Both lanes stop admitting and drain at once, each within the drain budget; then their threads are joined.
  solver_->stop(false);
  if (constrained_lane_) constrained_lane_->stop(false);
  solver_->stop(true);
  if (constrained_lane_) constrained_lane_->stop(true);
  jobs_->stop();  // running jobs are cancelled and send their final feedback
}

}  // namespace contimo::service
