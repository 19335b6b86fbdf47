#pragma once
//! What every contimo benchmark binary shares: a console reporter that remembers each run's times and
//! counters, so a binary can print ratios against a baseline measured in the same run, and the main loop.

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace contimo::test {

class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;

 protected:
  std::map<std::string, double> real_ns_;   //!< benchmark name -> adjusted real time per iteration
  std::map<std::string, double> cpu_ns_;    //!< benchmark name -> adjusted CPU time per iteration
  std::map<std::string, double> counters_;  //!< "name:counter" -> value
};

//! Prints "<name>: warm / cold" for every pair of benchmarks named <name>/warm and <name>/cold.
class WarmColdReporter : public RecordingReporter {
 public:
  void Finalize() override;
};

//! benchmark::Initialize, the run with `reporter`, Shutdown; the exit status for main.
int run_benchmarks(int argc, char** argv, benchmark::BenchmarkReporter& reporter);

}  // namespace contimo::test
