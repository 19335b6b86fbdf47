#include "dds_backend.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "contimo_client/client.hpp"
#include "contimo_client/design.hpp"
#include "contimo_wire/wire.hpp"
#include "contimo_cli/status_json.hpp"
#include "contimo_cli/dds_errors.hpp"

namespace contimo::cli {
namespace {

using client::Code;

client::Millis millis(double s) { return client::Millis(static_cast<int64_t>(s * 1000.0)); }

//! A job call that failed: a refused goal reads as the local run's error, a service failure as the daemon's.
[[noreturn]] void throw_job_failure(Code code, const std::string& message) {
  if (code == Code::invalid_request) throw std::runtime_error(strip_op(message, "job_start"));
  client::Result failed;
  failed.code = code;
  failed.message = message;
  throw service_failure(failed);
}

class DdsBackend final : public Backend {
 public:
  explicit DdsBackend(const DdsOptions& o) : client_(client_options(o)), spreading_(o.instance.empty() && o.spread != "unaddressed") {
    call_.timeout = millis(o.timeout_s);
    call_.warm_start = false;  // answers as --local gives them (no daemon-side seed)
  }

  Timed ik(const std::string& robot, const IkRequest& r) override { return timed("ik", client_.ik(robot, r, call_)); }
  Timed fk(const std::string& robot, const FkRequest& r) override { return timed("fk", client_.fk(robot, r, call_)); }

  ConstrainedIkResult constrained_ik(const std::string& robot, const ConstrainedIkRequest& r, double& us) override {
    client::Result res = client_.constrained_ik(robot, r, call_);
    us = res.solve_time_us;
    timed("ik", res);  // throws on service statuses and unknown robots, as for ik
    return client::constrained_of(res);
  }

  WorkspaceResult workspace(const std::string& robot, const WorkspaceRequest& r, const WorkspaceProgressFn& progress,
                            const std::atomic<bool>* cancel) override {
    auto bar = [&](double fraction, double elapsed) {
      if (progress) progress({static_cast<std::size_t>(fraction * 1000.0 + 0.5), 1000, elapsed});
    };
    client::JobOutcome job = client::run_workspace_job(client_, robot, r, bar, cancel, call_);
    if (job.code != Code::ok) throw_job_failure(job.code, job.message);
    if (job.state == client::JobState::completed && job.workspace) return std::move(*job.workspace);
    WorkspaceResult w;
    w.status = job.state == client::JobState::cancelled ? Status::cancelled : Status::invalid_request;
    w.message = std::string("the daemon's job ") + (job.state ? wire::to_string(*job.state) : "unknown") +
                (job.message.empty() ? "" : ": " + job.message);
    return w;
  }

  DesignStudyResult design(const std::string& robot, const DesignStudyRequest& request, const DesignRemote& how,
                           const std::function<void(double, double)>& progress, const std::atomic<bool>* cancel,
                           DesignSlices* slices) override {
    if (spreading_ && how.instances > 0) {
      if (!client_.wait_for_instances(how.instances, client::Millis(10000))) {
        client::Result r;
        r.code = Code::timeout;
        r.message = "fewer than " + std::to_string(how.instances) + " contimod instances serve after 10 s (" +
                    std::to_string(client_.instances().size()) + " do)";
        throw service_failure(r);
      }
    } else if (spreading_) {
      // Every instance on the status topic (each publishes once a second) takes a slice: wait until each serves,
      // so that the study is not cut into fewer slices than there are daemons just because one answered first.
      // The first status sample, then a status period more (1 s, and a little) for the others to arrive.
      std::size_t seen = client_.status(call_.timeout).size();
      const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1200);
      while (seen > 0 && std::chrono::steady_clock::now() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        seen = std::max(seen, client_.status(client::Millis(0)).size());
      }
      client_.wait_for_instances(std::max<std::size_t>(seen, 1), call_.timeout);
    }
    wire::DesignGoal goal{request, how.alpha_shapes, how.alpha};
    goal.study.measure = nullptr;
    client::DesignOutcome job = client::run_design_job(client_, robot, goal, progress, cancel, call_);
    if (slices) *slices = {job.instances, job.designs};
    if (job.code != Code::ok) throw_job_failure(job.code, job.message);
    if (job.state == client::JobState::completed && job.study) return std::move(*job.study);
    if (job.state == client::JobState::cancelled) {
      DesignStudyResult r;
      r.status = Status::cancelled;
      r.message = job.message.empty() ? "cancelled" : job.message;
      return r;
    }
    throw std::runtime_error(std::string("the daemon's design job ") + (job.state ? wire::to_string(*job.state) : "unknown") +
                             (job.message.empty() ? "" : ": " + job.message));
  }

  RobotDescription describe(const std::string& robot) override {
    client::Result r = client_.describe(robot, call_);
    if (r.ok() && robot.empty()) {
      std::string known;
      for (const auto& n : nlohmann::json::parse(r.description)) known += (known.empty() ? "" : ", ") + n.get<std::string>();
      throw std::runtime_error("unknown robot '' (known: " + known + ")");
    }
    if (r.code == Code::invalid_request) throw std::runtime_error(strip_op(r.message, "describe"));
    if (!r.ok()) throw service_failure(r);
    return client::description_of(r);
  }

  //! The spec travels as JSON (exactly: the daemon plans the same spec --local would); same output as --local.
  Trajectory plan(const std::string& robot, const MotionSpec& spec) override {
    std::string text;
    try {
      text = motion_spec_to_json(spec);
    } catch (const std::invalid_argument& e) {  // NaN or infinity in a limit: refused as the planner would
      Trajectory t;
      t.status = Status::invalid_request;
      t.failure = CheckKind::invalid_spec;
      t.message = e.what();
      return t;
    }
    client::Result r = client_.plan(robot, text, call_);
    if (r.code == Code::invalid_request && r.message.find(": unknown robot '") != std::string::npos)
      throw std::runtime_error(strip_op(r.message, "plan"));
    if (static_cast<int>(r.code) >= 100) throw service_failure(r);
    return client::trajectory_of(r);
  }

 private:
  //! Service statuses and unknown robots become errors, as the local backend throws them.
  static Timed timed(const char* op, client::Result r) {
    if (r.code == Code::invalid_request && r.message.find(": unknown robot '") != std::string::npos)
      throw std::runtime_error(strip_op(r.message, op));
    if (static_cast<int>(r.code) >= 100) throw service_failure(r);
    return {std::move(r.solution), r.solve_time_us};
  }

  client::Client client_;
  const bool spreading_;  // no --instance and not unaddressed: a design study is cut into one slice per daemon
  client::CallOptions call_;
};

}  // namespace

std::unique_ptr<Backend> make_dds_backend(const DdsOptions& options) { return std::make_unique<DdsBackend>(options); }

client::ClientOptions client_options(const DdsOptions& options) {
  client::ClientOptions o{options.domain, options.profile, ""};
  o.spread = client::parse_spread(options.spread);
  o.instance = options.instance;
  return o;
}

std::string spread_error(const std::string& name) {
  try {
    client::parse_spread(name);
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

std::string instance_error(const std::string& id) {
  // The daemon's --instance-id rule (service/README.md, "Several daemons as one service").
  return wire::valid_client_id(id) ? "" : "an instance id is 1.." + std::to_string(wire::max_id_length) +
                                              " letters, digits, '.', '_' or '-'";
}

int run_status(const DdsOptions& options, bool json) {
  client::Client c(client_options(options));
  std::vector<client::ServiceStatus> all = c.status(millis(options.timeout_s));
  if (!options.instance.empty())
    all.erase(std::remove_if(all.begin(), all.end(),
                             [&](const client::ServiceStatus& st) { return st.instance_id != options.instance; }),
              all.end());
  if (all.empty()) {
    std::cerr << "contimo: no contimod status on domain " << options.domain
              << (options.instance.empty() ? "" : " from instance '" + options.instance + "'") << " within "
              << options.timeout_s << " s\n";
    return exit_status::unavailable;
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.instance_id < b.instance_id; });
  if (json) {
    // Always the same shape, one daemon or several, so a script reads `.instances[]` either way.
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& s : all) arr.push_back(status_json(s));
    std::cout << nlohmann::json{{"instances", arr}}.dump() << std::endl;
    return 0;
  }
  for (const auto& s : all) {
    std::string robots;
    for (const auto& r : s.robots) robots += (robots.empty() ? "" : ", ") + r;
    std::printf("contimod %s (version %s)%s\n", s.instance_id.c_str(), s.version.c_str(),
                s.shutting_down ? " SHUTTING DOWN" : "");
    std::printf("  uptime      %.1f s\n  robots      %s\n  workers     %d\n  queue       %d / %d\n"
                "  in flight   %d\n  received    %llu\n",
                s.uptime_s, robots.c_str(), s.workers, s.queue_depth, s.queue_capacity, s.in_flight,
                static_cast<unsigned long long>(s.received));
    std::printf("  ipopt       %d workers, %llu restarts\n  jobs        %d running, %d kept\n", s.ipopt_workers,
                static_cast<unsigned long long>(s.ipopt_restarts), s.jobs_running, s.jobs_kept);
    for (const auto& cnt : s.counts)
      std::printf("  %-10s %-18s %llu\n", cnt.op.c_str(), wire::to_string(cnt.status),
                  static_cast<unsigned long long>(cnt.count));
    for (const auto& l : s.latency)
      std::printf("  latency %-10s p50 %.0f us  p90 %.0f us  p99 %.0f us  max %.0f us  (%llu samples)\n",
                  l.op.c_str(), l.p50_us, l.p90_us, l.p99_us, l.max_us,
                  static_cast<unsigned long long>(l.samples));
  }
  return 0;
}

int run_ping(const DdsOptions& options, bool json) {
  client::Client c(client_options(options));
  client::CallOptions call;
  call.timeout = millis(options.timeout_s);
  const auto t0 = std::chrono::steady_clock::now();
  client::Result r = c.ping(call);
  const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (json)
    std::cout << nlohmann::json{{"status", wire::to_string(r.code)}, {"round_trip_us", r.round_trip_us},
                                {"total_ms", total_ms}}.dump()
              << std::endl;
  else if (r.ok())
    std::printf("contimod answered: round trip %.0f us (%.1f ms including discovery)\n", r.round_trip_us, total_ms);
  else
    std::fprintf(stderr, "contimo: no answer from contimod on domain %d: %s\n", options.domain,
                 wire::to_string(r.code));
  return r.ok() ? exit_status::ok : exit_status::unavailable;
}

}  // namespace contimo::cli
