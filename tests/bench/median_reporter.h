#pragma once
// A console reporter that also keeps each benchmark's median (or, without repetitions, its last
// plain run) by name, so a benchmark can print its ratios against the baselines of the same run
// after Google Benchmark's own table.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace pcl_ibs_bench {

class MedianReporter : public benchmark::ConsoleReporter {
public:
  struct Result {
    double ms = 0.0;     // real time per iteration
    double cpu_ms = 0.0; // CPU time per iteration (of every thread with MeasureProcessCPUTime)
    benchmark::UserCounters counters;
    bool median = false;
  };

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (r.error_occurred || (!median && r.run_type != Run::RT_Iteration))
        continue;
      Result& e = results_[baseName(r.benchmark_name())];
      if (e.median && !median)
        continue; // a median beats single runs
      e = {r.GetAdjustedRealTime() * toMs(r.time_unit), r.GetAdjustedCPUTime() * toMs(r.time_unit),
           r.counters, median};
    }
  }

  /** The result of the benchmark named `name` (with its arguments, e.g. "SCF/teapot/1"), or
   * nullptr if it did not run. */
  const Result* find(const std::string& name) const {
    const auto it = results_.find(name);
    return it == results_.end() ? nullptr : &it->second;
  }
  /** "median" if the figures are medians, else "single run". */
  const char* statistic() const {
    for (const auto& kv : results_)
      if (kv.second.median)
        return "median";
    return "single run";
  }

private:
  /** "SCF/0/1/process_time/real_time_median" -> "SCF/0/1". */
  static std::string baseName(std::string name) {
    for (const char* suffix : {"_median", "/real_time", "/process_time"})
      if (const auto at = name.rfind(suffix); at != std::string::npos)
        name.erase(at);
    return name;
  }
  static double toMs(benchmark::TimeUnit unit) {
    switch (unit) {
    case benchmark::kNanosecond:
      return 1e-6;
    case benchmark::kMicrosecond:
      return 1e-3;
    case benchmark::kMillisecond:
      return 1.0;
    default:
      return 1e3;
    }
  }
  std::map<std::string, Result> results_;
};

} // namespace pcl_ibs_bench
