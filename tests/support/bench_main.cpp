#include "contimo_test/bench_main.hpp"

#include <iostream>

namespace contimo::test {

void RecordingReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& r : runs) {
    if (r.run_type != Run::RT_Iteration) continue;
    const std::string name = r.benchmark_name();
    real_ns_[name] = r.GetAdjustedRealTime();
    cpu_ns_[name] = r.GetAdjustedCPUTime();
    for (const auto& c : r.counters) counters_[name + ":" + c.first] = c.second.value;
  }
}

void WarmColdReporter::Finalize() {
  ConsoleReporter::Finalize();
  std::cout << "\nwarm / cold (same run):\n";
  for (const auto& kv : real_ns_) {
    const std::string& name = kv.first;
    const auto pos = name.rfind("/warm");
    if (pos == std::string::npos) continue;
    const auto cold = real_ns_.find(name.substr(0, pos) + "/cold");
    if (cold != real_ns_.end()) std::cout << "  " << name.substr(0, pos) << ": " << kv.second / cold->second << "\n";
  }
}

int run_benchmarks(int argc, char** argv, benchmark::BenchmarkReporter& reporter) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace contimo::test
