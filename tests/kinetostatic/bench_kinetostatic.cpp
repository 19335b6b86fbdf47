// Kinetostatic benchmarks: IK and FK of the CDR under a 1 kg payload, cold (constant-curvature seed, load stepping
// when needed) and warm (seeded by the previous target's state, as a client streaming along a path would be).
// Targets rotate through the CDR paper's 100 evaluation targets (§4.2). After the run, warm/cold ratios of this run are printed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <vector>

#include "contimo_test/allocations.hpp"
#include "contimo_test/bench_main.hpp"
#include "contimo/kinetostatic.hpp"
#include "contimo/loaded_robot_model.hpp"
#include "kinetostatic_solver.hpp"


namespace {

using namespace contimo;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

const KinetostaticModel& model() {
  static const KinetostaticModel m(load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/cdr.json"));
  return m;
}

// Baseline in the same run: the former integration, classical RK4 with 20 steps per joint (the default is
// Butcher's RK6 with 6, at least as accurate: test KinetostaticPhysics.IntegratorOrders).
const KinetostaticModel& rk4_model() {
  static const KinetostaticModel m(model().description(), [] {
    KinetostaticOptions o;
    o.integrator = Integrator::rk4;
    o.steps_per_joint = 20;
    return o;
  }());
  return m;
}
const KinetostaticModel& model_of(bool baseline) { return baseline ? rk4_model() : model(); }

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
  state.counters["allocs_per_solve"] = benchmark::Counter(static_cast<double>(test::allocation_count() - allocations_before) / n);
  state.counters["lm_iterations"] = benchmark::Counter(static_cast<double>(iterations) / n);
}

void BM_KinIk(benchmark::State& state, bool warm, bool baseline) {
  const Case& c = cases();
  std::size_t i = 0;
  long its = 0;
  const long before = test::allocation_count();
  for (auto _ : state) {
    const std::size_t prev = (i + c.pose.size() - 1) % c.pose.size();
    KinetostaticIkRequest r;
    r.target = c.pose[i];
    r.load = payload();
    if (warm) r.warm_start = c.state[prev];
    KinetostaticResult s = model_of(baseline).ik(r);
    benchmark::DoNotOptimize(s.actuation);
    its += s.iterations;
    i = (i + 1) % c.pose.size();
  }
  report(state, before, its);
}

void BM_KinFk(benchmark::State& state, bool warm, bool baseline) {
  const Case& c = cases();
  std::size_t i = 0;
  long its = 0;
  const long before = test::allocation_count();
  for (auto _ : state) {
    const std::size_t prev = (i + c.pose.size() - 1) % c.pose.size();
    KinetostaticFkRequest r;
    r.actuation = c.state[i].actuation;
    r.load = payload();
    if (warm) r.warm_start = c.state[prev];
    KinetostaticResult s = model_of(baseline).fk(r);
    benchmark::DoNotOptimize(s.pose);
    its += s.iterations;
    i = (i + 1) % c.pose.size();
  }
  report(state, before, its);
}

// One residual evaluation of the shooting problem (the three translators integrated once), in plain doubles and
// with the exact Jacobian (dual numbers): what every LM iteration costs.
void BM_KinEvaluate(benchmark::State& state, bool jacobian) {
  const Case& c = cases();
  const KinetostaticSolver solver(model().description(), KinetostaticOptions{});
  const kin::Loads loads = solver.loads(payload(), 1.0);
  kin::Vec15 R;
  kin::Mat15x18 J;
  std::size_t i = 0;
  for (auto _ : state) {
    kin::Vec18 X;
    X << c.state[i].rods, c.state[i].actuation, c.state[i].position;
    benchmark::DoNotOptimize(solver.evaluate(X, loads, R, jacobian ? &J : nullptr));
    benchmark::DoNotOptimize(R);
    i = (i + 1) % c.pose.size();
  }
}

// A plan under a 1 kg payload: the CDR paper's circle C2 (radius 150 mm, z = -175 mm) at 0.05 m/s, 20 ms samples
// (~950), every sample an IK warm-started from the previous one (LoadedRobotModel). Baseline in the same run: the
// same plan with the constant-curvature model. Counter s_per_sample: CPU time per sample (printed as 38u = 38 us).
MotionSpec circle_c2(bool loaded) {
  MotionSpec spec;
  spec.segments.push_back(arc(Eigen::Vector2d(0.0, 0.0), 0.15, 0.0, 2.0 * 3.14159265358979323846, -0.175, -0.175));
  spec.v_max = 0.05;
  spec.a_max = 0.25;
  if (loaded) {
    spec.model = MotionModel::kinetostatic;
    spec.load.force = Vec3(0.0, 0.0, -9.81);
  }
  return spec;
}

void BM_KinPlan(benchmark::State& state, bool loaded) {
  const MotionSpec spec = circle_c2(loaded);
  static const auto cc = make_model(model().description());
  std::size_t samples = 0;
  for (auto _ : state) {
    const Trajectory t = plan_with_model(*cc, model(), spec);
    if (t.status != Status::ok) state.SkipWithError(t.message.c_str());
    samples += t.samples.size();
    benchmark::DoNotOptimize(t.samples.data());
  }
  state.counters["s_per_sample"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(BM_KinPlan, circle_c2/cc, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinPlan, circle_c2/kinetostatic_1kg, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinEvaluate, cdr_1kg/plain, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinEvaluate, cdr_1kg/jacobian, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinIk, cdr_1kg/cold, false, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinIk, cdr_1kg/warm, true, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinFk, cdr_1kg/cold, false, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinFk, cdr_1kg/warm, true, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinIk, cdr_1kg_rk4_20/cold, false, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinIk, cdr_1kg_rk4_20/warm, true, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinFk, cdr_1kg_rk4_20/cold, false, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinFk, cdr_1kg_rk4_20/warm, true, true)->Unit(benchmark::kMicrosecond);

//! Console output, warm / cold ratios, and the ratios to the same run's baselines: the former integration
//! (RK4, 20 steps) and, for plans, the constant-curvature plan.
class RatioReporter : public contimo::test::WarmColdReporter {
 public:
  void Finalize() override {
    WarmColdReporter::Finalize();
    std::cout << "\nRK6 with 6 steps / RK4 with 20 steps (same run, CPU time):\n";
    for (const char* n : {"BM_KinIk/%s/cold", "BM_KinIk/%s/warm", "BM_KinFk/%s/cold", "BM_KinFk/%s/warm"}) {
      char now[64], base[64];
      std::snprintf(now, sizeof now, n, "cdr_1kg");
      std::snprintf(base, sizeof base, n, "cdr_1kg_rk4_20");
      if (cpu_ns_.count(now) && cpu_ns_.count(base))
        std::cout << "  " << now << ": " << cpu_ns_[now] / cpu_ns_[base] << "\n";
    }
    const char *loaded = "BM_KinPlan/circle_c2/kinetostatic_1kg", *cc = "BM_KinPlan/circle_c2/cc";
    if (cpu_ns_.count(loaded) && cpu_ns_.count(cc))
      std::cout << "plan under 1 kg / cc plan (same run, CPU time): " << cpu_ns_[loaded] / cpu_ns_[cc] << "\n";
  }
};


}  // namespace

int main(int argc, char** argv) {
  RatioReporter reporter;
  return contimo::test::run_benchmarks(argc, argv, reporter);
}
