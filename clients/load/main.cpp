// contimo-load: latency and throughput of contimod under load, against the transport floor (ping).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "contimo/constrained_ik.hpp"
#include "contimo/environment.hpp"
#include "contimo/exit_status.hpp"
#include "contimo/ipopt_process.hpp"
#include "contimo/kinetostatic.hpp"
#include "contimo/robot_registry.hpp"
#include "contimo_client/client.hpp"
#include "contimo_wire/wire.hpp"  // the operations (--mix) by their wire names
#include "one_shot.hpp"

namespace {

using namespace contimo;
using Clock = std::chrono::steady_clock;
using client::Code;

struct Options {
  int clients = 4;
  uint64_t requests = 100000;
  double duration_s = 60;
  double rate = 0;  // per client [1/s]; 0: closed loop
  std::string mix = "ik=4,ping=1";
  std::string robot = "cdr";
  int timeout_ms = 2000;
  int warmup = 2000;  // per client: enough for the DDS histories and pools to reach their steady size
  int domain = 0;
  std::string profile;
  bool json = false, warm_start = true;
  bool in_process = false;  // constrained: time the same solve in this process before each request
  uint64_t seed = 1;
  int daemon_pid = 0;
  std::string spread = "affinity";  // client::Spread by name
  int instances = 1;                // daemon instances every client waits for before the run
};

struct Op {
  std::string name;
  contimo_msgs::Operation op;
  double weight;
  bool constrained = false;  // "constrained": ik with the constrained section, Ipopt every time (policy always)
  bool kinetostatic = false;  // "kinetostatic": kinetostatic ik (the load-aware CDR model) under a 1 kg payload
};

struct Inputs {
  std::vector<Vec3> targets;    // reachable poses (FK of random actuations)
  std::vector<Vec3> actuation;  // the actuations that reach them
};

Inputs make_inputs(const std::string& robot, uint64_t seed) {
  const RobotRegistry reg = RobotRegistry::load_directory(default_robot_dir());
  const RobotModel* m = reg.find(robot);
  if (!m) throw std::runtime_error("unknown robot '" + robot + "' in the local robot files");
  double lo = 0, hi = 0;
  if (m->type() == RobotType::cdr) {
    lo = m->description().cdr().q_min;
    hi = m->description().cdr().q_max;
  } else {
    lo = m->description().planar().actuator.min;
    hi = m->description().planar().actuator.max;
  }
  std::mt19937_64 rng(seed);
  const double pad = 0.2 * (hi - lo);
  std::uniform_real_distribution<double> u(lo + pad, hi - pad);
  Inputs in;
  for (int tries = 0; tries < 20000 && in.targets.size() < 512; ++tries) {
    FkRequest fk;
    fk.input = Vec3(u(rng), u(rng), u(rng));
    const Solution s = m->fk(fk);
    if (s.status != Status::ok) continue;
    IkRequest ik;
    ik.target = s.pose;
    if (m->ik(ik).status != Status::ok) continue;
    in.targets.push_back(s.pose);
    in.actuation.push_back(fk.input);
  }
  if (in.targets.empty()) throw std::runtime_error("found no reachable pose for '" + robot + "'");
  return in;
}

std::vector<Op> parse_mix(const std::string& text) {
  std::vector<Op> ops;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    const std::string name = item.substr(0, eq);
    const double w = eq == std::string::npos ? 1.0 : std::stod(item.substr(eq + 1));
    if (name == "constrained" || name == "kinetostatic") {
      if (w > 0) ops.push_back({name, contimo_msgs::OP_IK, w, name == "constrained", name == "kinetostatic"});
      continue;
    }
    auto op = wire::parse_operation(name);
    if (!op) throw CLI::ValidationError("--mix", "unknown operation '" + name + "'");
    if (w > 0) ops.push_back({name, *op, w});
  }
  if (ops.empty()) throw CLI::ValidationError("--mix", "no operation with a positive weight");
  return ops;
}

long rss_kb(int pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

double pct(const std::vector<double>& v, double p) {
  if (v.empty()) return 0.0;
  const double rank = std::ceil(p * static_cast<double>(v.size()));
  const std::size_t i = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return v[std::min(i, v.size() - 1)];
}

struct PerOp {
  std::vector<double> latency_us;  // replies only (not timeouts)
  std::map<Code, uint64_t> codes;
  std::map<std::string, uint64_t> instances;  // answers per daemon instance ("" unaddressed)
  std::vector<double> in_process_us;  // --in-process: the same constrained solves in this process
  uint64_t differ = 0;                // --in-process: daemon answers not bit-equal to the in-process ones
  uint64_t ipopt_iterations = 0;      // --in-process: Ipopt iterations of those solves, in all
};

//! --in-process: each constrained request is first solved here, the way a worker of the daemon solves it (the
//! same process tuning, the same warm start: the previous answer's primal-dual point, kept by the same rule as
//! the daemon's per-client cache), so the daemon's round trip can be compared with the solve alone in one run.
class InProcessTwin {
 public:
  InProcessTwin(const std::string& robot, bool warm_start)
      : registry_(RobotRegistry::load_directory(default_robot_dir())), warm_start_(warm_start) {
    const RobotModel* m = registry_.find(robot);
    if (!m) throw std::runtime_error("unknown robot '" + robot + "' in the local robot files");
    ik_ = std::make_unique<ConstrainedIk>(*m);
    constrained::configure_ipopt_process(true);  // as contimo-ipopt-worker does
  }
  //! Solves `request` here; returns the wall time [us] and leaves the answer in `answer`.
  double solve(ConstrainedIkRequest request, ConstrainedIkResult& answer) {
    if (warm_start_) request.warm_start = warm_;
    const auto t0 = Clock::now();
    answer = ik_->solve(request);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    const Status st = answer.solution.status;
    if (warm_start_ && answer.used_ipopt() && !answer.warm_start.empty() &&
        (st == Status::ok || st == Status::nearest_feasible))
      warm_ = answer.warm_start;
    return us;
  }

 private:
  RobotRegistry registry_;
  bool warm_start_;
  std::unique_ptr<ConstrainedIk> ik_;
  WarmStart warm_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"contimo-load: N clients against contimod; latency percentiles, throughput, lost and misrouted\n"
               "replies, and each operation's latency relative to ping (the transport floor) in the same run."};
  Options o;
  app.add_option("--clients", o.clients, "Concurrent clients (threads, one DDS participant each)")
      ->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--requests", o.requests, "Total requests over all clients (after warm-up)")->capture_default_str();
  app.add_option("--duration", o.duration_s, "Stop after this many seconds at the latest")
      ->capture_default_str()->check(CLI::Range(0.1, 3600.0));
  app.add_option("--rate", o.rate, "Requests per second per client (0: closed loop, as fast as replies come)")
      ->capture_default_str();
  app.add_option("--mix", o.mix, "Operation weights, e.g. ik=4,fk=1,ping=1; `constrained`: ik with Ipopt every time\n"
                                  "(the constrained section, policy always); `kinetostatic`: kinetostatic ik of the\n"
                                  "CDR under a 1 kg payload")->capture_default_str();
  app.add_option("--robot", o.robot, "Robot for ik/fk/describe")->capture_default_str();
  app.add_option("--timeout-ms", o.timeout_ms, "A request with no reply by then is lost")->capture_default_str();
  app.add_option("--warmup", o.warmup, "Requests per client before measuring")->capture_default_str();
  app.add_option("--domain", o.domain, "DDS domain id (default: $CONTIMO_DOMAIN, else $ROS_DOMAIN_ID)")
      ->capture_default_str()->check(CLI::Range(0, 232))->envname(contimo::environment::domain_variable());
  app.add_option("--profile", o.profile, "Fast DDS XML profile (default: the loopback profile)");
  app.add_option("--spread", o.spread,
                 "Which daemon instance takes a call: affinity (one per client), round-robin, least-queued, "
                 "unaddressed (the daemon started with --unaddressed yes)")
      ->capture_default_str()->check(CLI::IsMember({"affinity", "round-robin", "least-queued", "unaddressed"}));
  app.add_option("--instances", o.instances, "Daemon instances each client waits for (10 s) before the run starts")
      ->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--seed", o.seed, "Random seed of the inputs and the operation mix")->capture_default_str();
  app.add_option("--daemon-pid", o.daemon_pid, "Report the daemon's RSS at start and end (reads /proc)");
  app.add_flag("!--no-warm-start", o.warm_start, "Ask the daemon not to seed from the last solution");
  app.add_flag("--json", o.json, "One JSON object instead of a table");
  app.add_flag("--in-process", o.in_process,
               "Solve each constrained request in this process first, as a daemon worker would, and report the\n"
               "daemon's p50 against it (needs --clients 1: Ipopt runs in one thread here)");
  load::OneShotOptions shot;
  shot.command = {"ik", "--robot", "cdr", "--position", "0.075,0,-0.175"};
  auto* one_shot = app.add_subcommand(
      "one-shot", "Time whole `contimo` processes asking once (spawn to exit), sequentially and several at once,\n"
                  "against the same command with --local in the same run");
  one_shot->add_option("--runs", shot.runs, "Sequential runs (each also runs the --local baseline)")
      ->capture_default_str()->check(CLI::Range(1, 100000));
  one_shot->add_option("--rounds", shot.rounds, "Rounds of --parallel processes started at once")
      ->capture_default_str()->check(CLI::Range(0, 10000));
  one_shot->add_option("--parallel", shot.parallel, "Processes per round")->capture_default_str()->check(CLI::Range(1, 64));
  one_shot->add_option("--run-timeout-ms", shot.timeout_ms, "A process still running then is killed (a failure)")
      ->capture_default_str()->check(CLI::Range(1, 600000));
  one_shot->add_option("--cli", shot.cli, "The contimo program (default: the one beside contimo-load)");
  // Everything after this subcommand's own options is contimo's command line (after --domain N).
  one_shot->prefix_command();
  one_shot->footer("After the options: contimo's arguments, e.g. `one-shot --runs 100 ping`\n"
                   "(default: ik --robot cdr --position 0.075,0,-0.175)");
  app.set_version_flag("--version", "contimo-load " CONTIMO_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return contimo::exit_status::of_parse(app, e);  // 0 for --help and --version, else 2
  }
  if (one_shot->parsed()) {
    shot.domain = o.domain;
    shot.duration_s = o.duration_s;
    shot.json = o.json;
    if (shot.cli.empty()) shot.cli = load::default_cli();
    if (!one_shot->remaining().empty()) shot.command = one_shot->remaining();
    try {
      return load::run_one_shot(shot);
    } catch (const std::exception& e) {
      std::cerr << "contimo-load: " << e.what() << "\n";
      return 2;
    }
  }

  std::vector<Op> ops;
  Inputs inputs;
  try {
    ops = parse_mix(o.mix);
    inputs = make_inputs(o.robot, o.seed);
  } catch (const std::exception& e) {
    std::cerr << "contimo-load: " << e.what() << "\n";
    return 2;
  }
  if (o.in_process && o.clients != 1) {
    std::cerr << "contimo-load: --in-process needs --clients 1 (Ipopt is not thread-safe)\n";
    return contimo::exit_status::usage;
  }
  std::vector<double> cumulative;
  double total_w = 0;
  for (const Op& op : ops) cumulative.push_back(total_w += op.weight);

  std::vector<std::unique_ptr<client::Client>> clients;
  try {
    for (int i = 0; i < o.clients; ++i)
    {
      client::ClientOptions co{o.domain, o.profile, ""};
      co.spread = client::parse_spread(o.spread);
      clients.push_back(std::make_unique<client::Client>(co));
    }
    for (auto& c : clients)
      if (!c->wait_for_instances(static_cast<std::size_t>(o.instances), client::Millis(10000)))
        throw std::runtime_error(o.instances > 1 ? std::to_string(o.instances) + " contimod instances not found within 10 s"
                                                 : std::string("contimod not found within 10 s"));
  } catch (const std::exception& e) {
    std::cerr << "contimo-load: " << e.what() << "\n";
    return contimo::exit_status::unavailable;
  }

  client::CallOptions call;
  call.timeout = client::Millis(o.timeout_ms);
  call.warm_start = o.warm_start;
  std::atomic<uint64_t> issued{0};
  std::atomic<int> warmed{0};
  std::vector<std::vector<PerOp>> results(static_cast<std::size_t>(o.clients), std::vector<PerOp>(ops.size()));
  std::atomic<bool> go{false};
  Clock::time_point t_start, t_end;
  long rss_start = 0, rss_peak = 0;

  std::unique_ptr<InProcessTwin> twin;
  if (o.in_process) twin = std::make_unique<InProcessTwin>(o.robot, o.warm_start);
  // One request; with --in-process a constrained one is solved here first (timed into `p` when given).
  auto one = [&](client::Client& c, const Op& op, std::size_t k, PerOp* p = nullptr) {
    if (op.constrained) {
      ConstrainedIkRequest r;
      r.target = inputs.targets[k];
      r.policy = ConstrainedPolicy::always;
      ConstrainedIkResult want;
      const double local_us = twin ? twin->solve(r, want) : 0.0;
      client::Result got = c.constrained_ik(o.robot, r, call);
      if (twin && p) {
        p->in_process_us.push_back(local_us);
        p->ipopt_iterations += want.ipopt ? static_cast<uint64_t>(want.ipopt->iterations) : 0;
        const ConstrainedIkResult g = client::constrained_of(got);
        if (got.code != Code::ok && got.code != Code::nearest_feasible) ++p->differ;
        else if (g.solution.pose != want.solution.pose || g.distance != want.distance) ++p->differ;
      }
      return got;
    }
    if (op.kinetostatic) {  // solver-bound: a shooting solve of some 0.2-0.5 ms where plain ik takes ~30 us
      KinetostaticIkRequest r;
      r.target = inputs.targets[k];
      r.load.force = Vec3(0, 0, -9.81);
      return c.kinetostatic_ik(o.robot, r, call);
    }
    switch (op.op) {
      case contimo_msgs::OP_IK: {
        IkRequest r;
        r.target = inputs.targets[k];
        return c.ik(o.robot, r, call);
      }
      case contimo_msgs::OP_FK: {
        FkRequest r;
        r.input = inputs.actuation[k];
        return c.fk(o.robot, r, call);
      }
      case contimo_msgs::OP_DESCRIBE: return c.describe(o.robot, call);
      default: return c.ping(call);
    }
  };

  std::vector<std::thread> threads;
  for (int i = 0; i < o.clients; ++i) {
    threads.emplace_back([&, i] {
      client::Client& c = *clients[static_cast<std::size_t>(i)];
      std::mt19937_64 rng(o.seed * 1000003u + static_cast<uint64_t>(i));
      std::uniform_real_distribution<double> pick(0.0, total_w);
      std::uniform_int_distribution<std::size_t> input(0, inputs.targets.size() - 1);
      auto choose = [&] {
        const double x = pick(rng);
        return static_cast<std::size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), x) - cumulative.begin());
      };
      for (int w = 0; w < o.warmup; ++w) one(c, ops[std::min(choose(), ops.size() - 1)], input(rng));
      warmed.fetch_add(1);
      while (!go.load()) std::this_thread::yield();
      auto& mine = results[static_cast<std::size_t>(i)];
      const auto stop_at = t_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.duration_s));
      auto next = Clock::now();
      const auto period = o.rate > 0 ? std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate))
                                     : Clock::duration::zero();
      while (issued.fetch_add(1) < o.requests && Clock::now() < stop_at) {
        if (o.rate > 0) {
          std::this_thread::sleep_until(next);
          next += period;
        }
        const std::size_t which = std::min(choose(), ops.size() - 1);
        PerOp& p = mine[which];
        const client::Result r = one(c, ops[which], input(rng), &p);
        ++p.codes[r.code];
        if (r.code != Code::timeout) ++p.instances[r.instance];
        if (r.code != Code::timeout) p.latency_us.push_back(r.round_trip_us);
      }
    });
  }
  while (warmed.load() < o.clients) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (o.daemon_pid > 0) rss_start = rss_peak = rss_kb(o.daemon_pid);
  t_start = Clock::now();
  go.store(true);
  std::atomic<bool> done{false};
  std::thread sampler([&] {
    while (!done.load() && o.daemon_pid > 0) {
      rss_peak = std::max(rss_peak, rss_kb(o.daemon_pid));
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  });
  for (auto& t : threads) t.join();
  t_end = Clock::now();
  done.store(true);
  sampler.join();
  const long rss_end = o.daemon_pid > 0 ? rss_kb(o.daemon_pid) : 0;
  const double elapsed = std::chrono::duration<double>(t_end - t_start).count();

  uint64_t lost = 0, misrouted = 0, late = 0, differ = 0;
  for (auto& c : clients) {
    const client::Counters k = c->counters();
    misrouted += k.misrouted;
    late += k.late;
  }
  nlohmann::json report;
  report["clients"] = o.clients;
  report["mix"] = o.mix;
  report["robot"] = o.robot;
  report["mode"] = o.rate > 0 ? "rate" : "closed_loop";
  report["elapsed_s"] = elapsed;
  double ping_p50 = 0;
  uint64_t total = 0;
  std::vector<std::pair<std::string, nlohmann::json>> per_op;
  std::map<std::string, uint64_t> answered_by;  // every operation's answers per instance
  for (std::size_t k = 0; k < ops.size(); ++k) {
    PerOp merged;
    for (auto& r : results) {
      merged.latency_us.insert(merged.latency_us.end(), r[k].latency_us.begin(), r[k].latency_us.end());
      merged.in_process_us.insert(merged.in_process_us.end(), r[k].in_process_us.begin(), r[k].in_process_us.end());
      merged.differ += r[k].differ;
      merged.ipopt_iterations += r[k].ipopt_iterations;
      for (auto& [code, n] : r[k].codes) merged.codes[code] += n;
      for (auto& [id, n] : r[k].instances) answered_by[id] += n;
    }
    std::sort(merged.latency_us.begin(), merged.latency_us.end());
    nlohmann::json j;
    uint64_t n = 0;
    nlohmann::json codes = nlohmann::json::object();
    for (auto& [code, cnt] : merged.codes) {
      codes[wire::to_string(code)] = cnt;
      n += cnt;
      if (code == Code::timeout) lost += cnt;
    }
    total += n;
    j["requests"] = n;
    j["statuses"] = codes;
    j["per_s"] = static_cast<double>(n) / elapsed;
    j["p50_us"] = pct(merged.latency_us, 0.5);
    j["p90_us"] = pct(merged.latency_us, 0.9);
    j["p99_us"] = pct(merged.latency_us, 0.99);
    j["p999_us"] = pct(merged.latency_us, 0.999);
    j["max_us"] = merged.latency_us.empty() ? 0.0 : merged.latency_us.back();
    if (!merged.in_process_us.empty()) {
      std::sort(merged.in_process_us.begin(), merged.in_process_us.end());
      const double local_p50 = pct(merged.in_process_us, 0.5);
      j["in_process_p50_us"] = local_p50;
      j["in_process_p99_us"] = pct(merged.in_process_us, 0.99);
      if (local_p50 > 0) j["p50_vs_in_process"] = j["p50_us"].get<double>() / local_p50;
      j["differ_from_in_process"] = merged.differ;
      j["in_process_ipopt_iterations"] =
          static_cast<double>(merged.ipopt_iterations) / static_cast<double>(merged.in_process_us.size());
      differ += merged.differ;
    }
    if (ops[k].op == contimo_msgs::OP_PING && !ops[k].constrained) ping_p50 = j["p50_us"];
    per_op.emplace_back(ops[k].name, j);
  }
  for (auto& [name, j] : per_op) {
    if (ping_p50 > 0) j["p50_vs_ping"] = j["p50_us"].get<double>() / ping_p50;
    report["operations"][name] = j;
  }
  report["requests"] = total;
  report["per_s"] = static_cast<double>(total) / elapsed;
  report["lost"] = lost;
  report["misrouted"] = misrouted;
  report["late"] = late;
  uint64_t resent = 0;
  for (auto& c : clients) resent += c->counters().resent;
  report["resent"] = resent;
  report["spread"] = o.spread;
  report["instances"] = nlohmann::json::object();
  for (auto& [id, n] : answered_by) report["instances"][id.empty() ? "(unaddressed)" : id] = n;
  if (o.in_process) report["differ_from_in_process"] = differ;
  if (o.daemon_pid > 0) {
    report["daemon_rss_kb"] = {{"start", rss_start}, {"end", rss_end}, {"peak", rss_peak},
                               {"change_percent", rss_start > 0 ? 100.0 * static_cast<double>(rss_end - rss_start) /
                                                                       static_cast<double>(rss_start) : 0.0}};
  }

  if (o.json) {
    std::cout << report.dump() << std::endl;
  } else {
    std::printf("contimo-load: %d clients, %s, mix %s, robot %s: %llu requests in %.2f s (%.0f/s)\n", o.clients,
                o.rate > 0 ? "fixed rate" : "closed loop", o.mix.c_str(), o.robot.c_str(),
                static_cast<unsigned long long>(total), elapsed, static_cast<double>(total) / elapsed);
    std::printf("%-9s %9s %9s %9s %9s %9s %9s %9s %8s  statuses\n", "op", "requests", "per s", "p50 us", "p90 us",
                "p99 us", "p99.9 us", "max us", "vs ping");
    for (auto& [name, j] : per_op) {
      std::string codes;
      for (auto& [c, n] : j["statuses"].items()) codes += c + "=" + std::to_string(n.get<uint64_t>()) + " ";
      std::printf("%-9s %9llu %9.0f %9.0f %9.0f %9.0f %9.0f %9.0f %8s  %s\n", name.c_str(),
                  static_cast<unsigned long long>(j["requests"].get<uint64_t>()), j["per_s"].get<double>(),
                  j["p50_us"].get<double>(), j["p90_us"].get<double>(), j["p99_us"].get<double>(),
                  j["p999_us"].get<double>(), j["max_us"].get<double>(),
                  j.contains("p50_vs_ping") ? (std::to_string(j["p50_vs_ping"].get<double>()).substr(0, 5) + "x").c_str() : "-",
                  codes.c_str());
    }
    std::printf("lost %llu, misrouted %llu, late %llu\n", static_cast<unsigned long long>(lost),
                static_cast<unsigned long long>(misrouted), static_cast<unsigned long long>(late));
    std::string by;
    for (auto& [id, n] : report["instances"].items()) by += " " + id + "=" + std::to_string(n.get<uint64_t>());
    std::printf("answered by instance (%s):%s; re-sent %llu\n", o.spread.c_str(), by.c_str(),
                static_cast<unsigned long long>(resent));
    for (auto& [name, j] : per_op)
      if (j.contains("in_process_p50_us"))
        std::printf("%s in this process: p50 %.0f us, p99 %.0f us, %.1f Ipopt iterations; daemon p50 %.3fx of it; "
                    "%llu answers differ\n",
                    name.c_str(), j["in_process_p50_us"].get<double>(), j["in_process_p99_us"].get<double>(),
                    j["in_process_ipopt_iterations"].get<double>(),
                    j.value("p50_vs_in_process", 0.0),
                    static_cast<unsigned long long>(j["differ_from_in_process"].get<uint64_t>()));
    if (o.daemon_pid > 0)
      std::printf("daemon RSS: %ld kB at start, %ld kB at end (%+.1f %%), peak %ld kB\n", rss_start, rss_end,
                  report["daemon_rss_kb"]["change_percent"].get<double>(), rss_peak);
  }
  return lost == 0 && misrouted == 0 && differ == 0 ? 0 : 1;
}
