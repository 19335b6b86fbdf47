// Constrained-IK benchmarks: in-process solves against a bare tiny NLP measured in the same run (MUMPS's
// fixed cost per solve), pool throughput with 1 and 2 worker processes, and the CDR workspace at 5 mm.
// In-process Ipopt runs only in the benchmark's main thread; the pool benchmarks solve in worker processes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

#include "contimo_test/bench_main.hpp"
#include "contimo/constrained_ik.hpp"
#include "contimo/ipopt_process.hpp"
#include "contimo/robot_description.hpp"
#include "contimo/workspace.hpp"
#include "contimo_pool/ipopt_pool.hpp"
#include "ipopt_runner.hpp"

namespace {

using namespace contimo;
using Clock = std::chrono::steady_clock;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

const RobotModel& robot(const std::string& name) {
  static std::map<std::string, std::unique_ptr<RobotModel>> models;
  auto& m = models[name];
  if (!m) m = make_model(load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/" + name + ".json"));
  return *m;
}

// Targets 20-40 mm beyond the workspace edge along seed paths, so every solve ends nearest_feasible.
std::vector<Vec3> outside_targets(const std::string& name) {
  std::vector<Vec3> out;
  for (int k = 0; k < 24; ++k) {
    const double a = 15 * k * kDeg;
    if (name == "cdr") out.emplace_back(0.42 * std::cos(a), 0.42 * std::sin(a), -0.175);
    else out.emplace_back(0.2 * std::cos(a), 0.2 * std::sin(a), 0.0);
  }
  return out;
}

void percentiles(benchmark::State& state, std::vector<double>& us) {
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  state.counters["p50_ms"] = us[us.size() / 2] / 1000.0;
  state.counters["p90_ms"] = us[us.size() * 9 / 10] / 1000.0;
}

//! Runs the benchmark body in an untuned process (glibc malloc defaults, Ipopt's getrusage clock) when asked, and
//! restores the tuning main() set (contimo/ipopt_process.hpp) afterwards.
class ProcessTuning {
 public:
  explicit ProcessTuning(bool tuned) { constrained::configure_ipopt_process(tuned); }
  ~ProcessTuning() { constrained::configure_ipopt_process(true); }
};

void BM_ConstrainedIk(benchmark::State& state, const char* name, bool warm, bool tuned) {
  const ProcessTuning tuning(tuned);
  const RobotModel& m = robot(name);
  ConstrainedIk solver(m);
  const std::vector<Vec3> targets = outside_targets(name);
  std::size_t i = 0;
  WarmStart previous;
  std::vector<double> us;
  long iterations = 0, not_nearest = 0;
  for (auto _ : state) {
    ConstrainedIkRequest r;
    r.target = targets[i];
    r.policy = ConstrainedPolicy::always;
    if (warm) r.warm_start = previous;  // a client streaming along a path sends its previous answer back
    const auto t0 = Clock::now();
    ConstrainedIkResult res = solver.solve(r);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    iterations += res.ipopt ? res.ipopt->iterations : 0;
    not_nearest += res.solution.status != Status::nearest_feasible;
    previous = std::move(res.warm_start);
    i = (i + 1) % targets.size();
  }
  percentiles(state, us);
  state.counters["ipopt_iters"] = static_cast<double>(iterations) / static_cast<double>(state.iterations());
  state.counters["not_nearest"] = static_cast<double>(not_nearest);
}

// The smallest meaningful NLP: 2 variables, 1 inequality. Its time is Ipopt + MUMPS's fixed cost per solve.
class TinyNlp final : public constrained::NlpProblem {
 public:
  int n() const override { return 2; }
  int m() const override { return 1; }
  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl, Eigen::VectorXd& gu) const override {
    xl = Eigen::VectorXd::Constant(2, -10.0);
    xu = Eigen::VectorXd::Constant(2, 10.0);
    gl = Eigen::VectorXd::Constant(1, -1e20);
    gu = Eigen::VectorXd::Constant(1, 1.0);
  }
  Eigen::VectorXd start() const override { return Eigen::VectorXd::Zero(2); }
  double f(const Eigen::VectorXd& x) const override { return (x(0) - 1) * (x(0) - 1) + (x(1) - 2) * (x(1) - 2); }
  Eigen::VectorXd grad_f(const Eigen::VectorXd& x) const override {
    return Eigen::Vector2d(2 * (x(0) - 1), 2 * (x(1) - 2));
  }
  Eigen::VectorXd g(const Eigen::VectorXd& x) const override { return Eigen::VectorXd::Constant(1, x.squaredNorm()); }
  Eigen::MatrixXd jac(const Eigen::VectorXd& x) const override { return 2 * x.transpose(); }
  const std::vector<std::pair<int, int>>& structure() const override { return s_; }
  std::string variable_name(int) const override { return "x"; }
  std::string constraint_name(int) const override { return "disc"; }

 private:
  std::vector<std::pair<int, int>> s_{{0, 0}, {0, 1}};
};

void BM_BaselineTinyNlp(benchmark::State& state, bool tuned) {
  const ProcessTuning tuning(tuned);
  TinyNlp nlp;
  std::vector<double> us;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    constrained::IpoptOutcome o = constrained::run_ipopt(nlp, {}, nullptr);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    benchmark::DoNotOptimize(o.x);
  }
  percentiles(state, us);
}

// Pool throughput: 4 client threads share one pool; compare 1 and 2 worker processes.
void BM_PoolThroughput(benchmark::State& state) {
  static std::map<int, std::unique_ptr<pool::IpoptPool>> pools;
  static std::mutex mutex;
  const int workers = static_cast<int>(state.range(0));
  pool::IpoptPool* p = nullptr;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto& slot = pools[workers];
    if (!slot) {
      pool::PoolConfig c;
      c.workers = workers;
      c.robot_dir = CONTIMO_SOURCE_ROBOT_DIR;
      slot = std::make_unique<pool::IpoptPool>(c);
    }
    p = slot.get();
  }
  const std::vector<Vec3> targets = outside_targets("cdr");
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 5;
  long failed = 0;
  for (auto _ : state) {
    ConstrainedIkRequest r;
    r.target = targets[i % targets.size()];
    const pool::PoolReply rep = p->solve("cdr", r, Clock::now() + std::chrono::seconds(10));
    failed += rep.status != Status::ok;
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["failed"] = static_cast<double>(failed);
}

void BM_CdrWorkspace(benchmark::State& state) {
  const RobotModel& m = robot("cdr");
  WorkspaceRequest r;
  r.resolution = state.range(0) / 1000.0;
  r.threads = 2;
  r.interference = state.range(1) != 0;
  WorkspaceResult w;
  for (auto _ : state) w = analyse_workspace(m, r);
  state.counters["volume_mm3"] = w.measure * 1e9;
  state.counters["vs_seed"] = w.measure * 1e9 / 9.47e7;
}

// One design of the CDR design study at its 10 mm cells (alpha = 70 deg, L = 60 mm, structural interferences and
// the design cuboid on), one thread: the fast cell method and the reference it must agree with, in the same run.
void BM_CdrDesignCells(benchmark::State& state, bool reference) {
  RobotDescription d = robot("cdr").description();
  std::get<CdrParams>(d.params).interference.structural = true;
  std::get<CdrParams>(d.params).interference.workspace_box = true;
  const auto model = make_model(d);
  WorkspaceRequest r;
  r.resolution = 0.01;
  r.threads = 1;
  r.reference = reference;
  WorkspaceResult w;
  for (auto _ : state) w = analyse_workspace(*model, r);
  state.counters["volume_mm3"] = w.measure * 1e9;
  state.counters["cells_inside"] = static_cast<double>(w.count);
}

BENCHMARK_CAPTURE(BM_CdrDesignCells, fast, false)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CdrDesignCells, reference, true)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ConstrainedIk, cdr/cold, "cdr", false, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ConstrainedIk, cdr/warm, "cdr", true, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ConstrainedIk, planar/cold, "planar", false, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ConstrainedIk, planar/warm, "planar", true, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ConstrainedIk, cdr/warm/untuned, "cdr", true, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BaselineTinyNlp, tuned, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BaselineTinyNlp, untuned, false)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PoolThroughput)->Arg(1)->Arg(2)->Threads(4)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CdrWorkspace)->Args({5, 1})->Args({5, 0})->Iterations(1)->Unit(benchmark::kSecond);

//! Console output plus, at the end, ratios of benchmarks measured in this run.
class RatioReporter : public contimo::test::RecordingReporter {
 public:
  void Finalize() override {
    ConsoleReporter::Finalize();
    const double base = counters_["BM_BaselineTinyNlp/tuned:p50_ms"];
    std::cout << "\nconstrained IK p50 / tiny-NLP baseline p50 (same run, baseline " << base << " ms):\n";
    for (const char* n : {"cdr/cold", "cdr/warm", "planar/cold", "planar/warm"}) {
      const double p50 = counters_[std::string("BM_ConstrainedIk/") + n + ":p50_ms"];
      if (p50 > 0 && base > 0) std::cout << "  " << n << ": " << p50 << " ms, ratio " << p50 / base << "\n";
    }
    const double untuned = counters_["BM_BaselineTinyNlp/untuned:p50_ms"];
    const double cdr_untuned = counters_["BM_ConstrainedIk/cdr/warm/untuned:p50_ms"];
    const double cdr_warm = counters_["BM_ConstrainedIk/cdr/warm:p50_ms"];
    if (untuned > 0 && base > 0)
      std::cout << "process tuning (contimo/ipopt_process.hpp), untuned / tuned p50: tiny NLP " << untuned / base
                << (cdr_untuned > 0 && cdr_warm > 0 ? ", cdr/warm " + std::to_string(cdr_untuned / cdr_warm) : "")
                << "\n";
    double one = 0, two = 0;
    for (const auto& kv : counters_) {
      if (kv.first.find("BM_PoolThroughput/1/") == 0 && kv.first.find(":items_per_second") != std::string::npos) one = kv.second;
      if (kv.first.find("BM_PoolThroughput/2/") == 0 && kv.first.find(":items_per_second") != std::string::npos) two = kv.second;
    }
    if (one > 0 && two > 0)
      std::cout << "pool throughput: 1 worker " << one << "/s, 2 workers " << two << "/s, ratio " << two / one << "\n";
    // By prefix: the names carry the fixed iteration counts.
    auto first = [](const std::map<std::string, double>& m, const std::string& prefix) {
      const auto it = m.lower_bound(prefix);
      return it != m.end() && it->first.compare(0, prefix.size(), prefix) == 0 ? it->second : 0.0;
    };
    // Wall time: the cells are computed on a worker thread (the calling one only watches), which the benchmark's
    // CPU clock of the calling thread does not see.
    auto volume = [&](const std::string& prefix) {
      for (const auto& kv : counters_)
        if (kv.first.compare(0, prefix.size(), prefix) == 0 && kv.first.find(":volume_mm3") != std::string::npos)
          return kv.second;
      return 0.0;
    };
    const double fast = first(real_ns_, "BM_CdrDesignCells/fast"), ref = first(real_ns_, "BM_CdrDesignCells/reference");
    if (fast > 0 && ref > 0)
      std::cout << "CDR design at 10 mm, one worker thread, wall time: fast cells " << fast << " ms, reference " << ref
                << " ms, reference / fast " << ref / fast << " (volumes "
                << volume("BM_CdrDesignCells/fast") << " and "
                << volume("BM_CdrDesignCells/reference") << " mm^3)\n";
  }
};

}  // namespace

int main(int argc, char** argv) {
  contimo::constrained::configure_ipopt_process();  // as in contimo-ipopt-worker
  RatioReporter reporter;
  return contimo::test::run_benchmarks(argc, argv, reporter);
}
