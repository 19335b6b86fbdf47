// Planning cost per sample (profile, IK, checks) for both robots, against a bare warm-started IK solve
// measured in the same run (the ratio says what the profile and checks add).
#include <benchmark/benchmark.h>

#include <iostream>
#include <map>

#include "contimo_test/bench_main.hpp"
#include "contimo/trajectory.hpp"

namespace {

using namespace contimo;
constexpr double kTwoPi = 6.283185307179586;

const RobotModel& robot(const std::string& name) {
  static std::map<std::string, std::unique_ptr<RobotModel>> models;
  auto& m = models[name];
  if (!m) m = make_model(load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/" + name + ".json"));
  return *m;
}

// The seeds' circles: planar 50 mm radius at 50 mm/s; CDR C2 (300 mm diameter at z = -175 mm) at 0.4 m/s.
MotionSpec circle(const std::string& name) {
  MotionSpec spec;
  spec.linking = Linking::continuous;
  if (name == "planar") {
    spec.segments = {arc({0.0, 0.0}, 0.05, 0.0, kTwoPi, 0.0, 0.0)};
    spec.v_max = 0.05;
    spec.a_max = 0.25;
  } else {
    spec.segments = {arc({0.0, 0.0}, 0.15, 0.0, kTwoPi, -0.175, -0.175)};
    spec.v_max = 0.4;
    spec.a_max = 2.0;
  }
  return spec;
}

void BM_PlanCircle(benchmark::State& state, const char* name) {
  const RobotModel& m = robot(name);
  const MotionSpec spec = circle(name);
  std::size_t samples = 0;
  for (auto _ : state) {
    Trajectory t = plan_trajectory(m, spec);
    if (t.status != Status::ok) state.SkipWithError(t.message.c_str());
    samples = t.samples.size();
    benchmark::DoNotOptimize(t.samples.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["per_sample"] = benchmark::Counter(static_cast<double>(samples),
                                                    benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_WarmIkAlongCircle(benchmark::State& state, const char* name) {
  const RobotModel& m = robot(name);
  const Segment seg = circle(name).segments[0];
  std::optional<Vec3> seed;
  int k = 0;
  for (auto _ : state) {
    Solution s = m.ik(IkRequest{seg.at((k++ % 500) / 500.0), seed});
    seed = s.actuation;
    benchmark::DoNotOptimize(s.actuation);
  }
}

BENCHMARK_CAPTURE(BM_PlanCircle, cdr, "cdr")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PlanCircle, planar, "planar")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_WarmIkAlongCircle, cdr, "cdr");
BENCHMARK_CAPTURE(BM_WarmIkAlongCircle, planar, "planar");

//! Console output, then per-sample planning cost over a warm IK solve, both measured in this run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      const std::string n = r.benchmark_name();
      const std::string robot_name = n.substr(n.rfind('/') + 1);
      if (n.rfind("BM_PlanCircle", 0) == 0) per_sample_[robot_name] = r.counters.at("per_sample").value;
      if (n.rfind("BM_WarmIk", 0) == 0) ik_[robot_name] = r.GetAdjustedCPUTime() * 1e-9;  // ns -> s, CPU like the rate
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::cout << "\nplanning cost per sample / warm IK solve (same run):\n";
    for (const auto& kv : per_sample_)
      if (ik_.count(kv.first))
        std::cout << "  " << kv.first << ": " << kv.second * 1e6 << " us per sample, " << kv.second / ik_[kv.first]
                  << " x a warm IK\n";
  }

 private:
  std::map<std::string, double> per_sample_, ik_;
};

}  // namespace

int main(int argc, char** argv) {
  RatioReporter reporter;
  return contimo::test::run_benchmarks(argc, argv, reporter);
}
