// A console reporter that, after the usual table, prints how many times
// faster each candidate ran than its baseline, from the times of this very
// run (ratios across runs or machines would mean little).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace kinsynth::bench {

struct SpeedupTarget {
  std::string label;      // what is compared, for the report
  std::string baseline;   // benchmark names, as registered
  std::string candidate;
  double at_least = 1.0;  // the required baseline/candidate time ratio
};

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(std::vector<SpeedupTarget> targets);
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

  // True when every target with both benchmarks measured is met.
  bool all_targets_met() const { return all_met_; }

 private:
  // The median CPU time per call (per pose for a batch), in nanoseconds.
  std::optional<double> median_time(const std::string& benchmark) const;

  std::vector<SpeedupTarget> targets_;
  // CPU time per call, in nanoseconds, of every repetition, and the
  // library's median aggregates when only those are reported.
  std::map<std::string, std::vector<double>> nanoseconds_;
  std::map<std::string, std::vector<double>> median_nanoseconds_;
  bool all_met_ = true;
};

}  // namespace kinsynth::bench
