// Calibration and backlash costs: the planar two-step calibration of the paper's 189 poses over all 13 Table I
// families (step 1 for every family, step 2 for the chosen one, the before/after figures), the CDR's geometric
// fit, and the eq. 10 backlash map at 2 mm. The data are generated once, outside the timed loop.
#include <benchmark/benchmark.h>

#include "contimo/backlash.hpp"
#include "contimo/calibration.hpp"
#include "contimo/calibration_sample.hpp"
#include "contimo_test/bench_main.hpp"

namespace {

using namespace contimo;

RobotDescription robot(const std::string& name) {
  return load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/" + name + ".json");
}

void BM_CalibratePlanar189Poses13Functions(benchmark::State& state) {
  const RobotDescription nominal = robot("planar");
  SampleOptions o;
  o.seed = 7;
  const Measurements data = calibration_sample(nominal, o);
  int iterations = 0;
  for (auto _ : state) {
    const CalibrationResult r = calibrate(nominal, data, CalibrationOptions{});
    if (r.status != Status::ok || r.functions.size() != 13) state.SkipWithError(r.message.c_str());
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.after_test.position_rms);
  }
  state.counters["rows"] = static_cast<double>(data.planar.size());
  state.counters["solver_iterations"] = iterations;
}
BENCHMARK(BM_CalibratePlanar189Poses13Functions)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CalibrateCdr(benchmark::State& state) {
  const RobotDescription nominal = robot("cdr");
  SampleOptions o;
  o.seed = 7;
  const Measurements data = calibration_sample(nominal, o);
  for (auto _ : state) {
    const CalibrationResult r = calibrate(nominal, data, CalibrationOptions{});
    if (r.status != Status::ok) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r.after_test.position_rms);
  }
  state.counters["rows"] = static_cast<double>(data.cdr.size());
}
BENCHMARK(BM_CalibrateCdr)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BacklashMap2mm(benchmark::State& state) {
  RobotDescription d = robot("planar");
  std::get<PlanarParams>(d.params).motor = MotorParams{2048, {6, 8, 10}};
  const auto model = make_model(d);
  BacklashOptions o;
  o.resolution = 0.002;
  std::size_t cells = 0;
  for (auto _ : state) {
    const BacklashMap m = backlash_map(*model, o);
    cells = m.cells.size();
    benchmark::DoNotOptimize(m.worst);
  }
  state.counters["cells"] = static_cast<double>(cells);
}
BENCHMARK(BM_BacklashMap2mm)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  contimo::test::RecordingReporter reporter;
  return contimo::test::run_benchmarks(argc, argv, reporter);
}
