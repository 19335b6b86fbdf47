// Kinetostatic benchmarks: IK and FK of the CDR under a 1 kg payload, cold (constant-curvature seed, load stepping
// when needed) and warm (seeded by the previous target's state, as a client streaming along a path would be).
// Targets rotate through seed 000's 100 evaluation targets. After the run, warm/cold ratios of this run are printed.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <new>
#include <vector>

#include "contimo/kinetostatic.hpp"

namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace contimo;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

const KinetostaticModel& model() {
  static const KinetostaticModel m(load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/cdr.json"));
  return m;
}

Load payload() {
  Load l;
  l.force = Vec3(0.0, 0.0, -9.81);
  return l;
}

struct Case {
  std::vector<Vec3> pose;
  std::vector<ShootingState> state;
};
const Case& cases() {
  static Case c;
  if (c.pose.empty()) {
    for (double d : {0.150, 0.300})
      for (double z : {-0.175, -0.225})
        for (int k = 0; k < 24; ++k) {
          const Vec3 t(0.5 * d * std::cos(15 * k * kDeg), 0.5 * d * std::sin(15 * k * kDeg), z);
          KinetostaticIkRequest r;
          r.target = t;
          r.load = payload();
          const KinetostaticResult s = model().ik(r);
          if (s.status != Status::ok) continue;
          c.pose.push_back(t);
          c.state.push_back(s.state);
        }
  }
  return c;
}

void report(benchmark::State& state, long allocations_before, long iterations) {
  const double n = static_cast<double>(state.iterations());
  state.counters["allocs_per_solve"] = benchmark::Counter(static_cast<double>(g_allocations.load() - allocations_before) / n);
  state.counters["lm_iterations"] = benchmark::Counter(static_cast<double>(iterations) / n);
}

void BM_KinIk(benchmark::State& state, bool warm) {
  const Case& c = cases();
  std::size_t i = 0;
  long its = 0;
  const long before = g_allocations.load();
  for (auto _ : state) {
    const std::size_t prev = (i + c.pose.size() - 1) % c.pose.size();
    KinetostaticIkRequest r;
    r.target = c.pose[i];
    r.load = payload();
    if (warm) r.warm_start = c.state[prev];
    KinetostaticResult s = model().ik(r);
    benchmark::DoNotOptimize(s.actuation);
    its += s.iterations;
    i = (i + 1) % c.pose.size();
  }
  report(state, before, its);
}

void BM_KinFk(benchmark::State& state, bool warm) {
  const Case& c = cases();
  std::size_t i = 0;
  long its = 0;
  const long before = g_allocations.load();
  for (auto _ : state) {
    const std::size_t prev = (i + c.pose.size() - 1) % c.pose.size();
    KinetostaticFkRequest r;
    r.actuation = c.state[i].actuation;
    r.load = payload();
    if (warm) r.warm_start = c.state[prev];
    KinetostaticResult s = model().fk(r);
    benchmark::DoNotOptimize(s.pose);
    its += s.iterations;
    i = (i + 1) % c.pose.size();
  }
  report(state, before, its);
}

BENCHMARK_CAPTURE(BM_KinIk, cdr_1kg/cold, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinIk, cdr_1kg/warm, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinFk, cdr_1kg/cold, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinFk, cdr_1kg/warm, true)->Unit(benchmark::kMicrosecond);

//! Console output plus, at the end, warm/cold time ratios of benchmarks measured in this run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration) times_[r.benchmark_name()] = r.GetAdjustedRealTime();
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::cout << "\nwarm / cold (same run):\n";
    for (const auto& kv : times_) {
      const std::string& name = kv.first;
      const auto pos = name.rfind("/warm");
      if (pos == std::string::npos) continue;
      const auto cold = times_.find(name.substr(0, pos) + "/cold");
      if (cold != times_.end())
        std::cout << "  " << name.substr(0, pos) << ": " << kv.second / cold->second << "\n";
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
