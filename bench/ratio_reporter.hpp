// A console reporter that, after the usual table, prints how many times
// faster each candidate ran than its baseline, from the times of this very
// run (ratios across runs or machines would mean little).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

namespace kinsynth::bench {

// A comparison of two times of this run: by default "candidate at least
// `at_least` times faster than baseline" (ratio baseline/candidate); with
// `within` > 0, "candidate at most `within` times the baseline" (ratio
// candidate/baseline), the form of a target against a floor. at_least 0
// (and no `within`) shows the ratio without a target; `within` < 0 shows
// candidate/baseline without a target.
struct SpeedupTarget {
  std::string label;      // what is compared, for the report
  std::string baseline;   // benchmark or derived-time names
  std::string candidate;
  double at_least = 1.0;
  double within = 0.0;
};

// A time computed from measured ones: sum of weight x median time per call
// (per operation for a benchmark with an "operations" counter), e.g. a
// floor of n sincos plus m flops from the measured cost of each.
struct DerivedTime {
  std::string name;
  std::vector<std::pair<std::string, double>> terms;  // benchmark name, weight
};

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(std::vector<SpeedupTarget> targets, std::vector<DerivedTime> derived = {});
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

  // True when every target with both benchmarks measured is met.
  bool all_targets_met() const { return all_met_; }

 private:
  // The median CPU time per call (per pose for a batch, per operation for a
  // benchmark counting operations), in nanoseconds; or a derived time.
  std::optional<double> median_time(const std::string& benchmark) const;
  std::optional<double> measured_time(const std::string& benchmark) const;

  std::vector<SpeedupTarget> targets_;
  std::vector<DerivedTime> derived_;
  // CPU time per call, in nanoseconds, of every repetition, and the
  // library's median aggregates when only those are reported.
  std::map<std::string, std::vector<double>> nanoseconds_;
  std::map<std::string, std::vector<double>> median_nanoseconds_;
  bool all_met_ = true;
};

// benchmark::Initialize with random interleaving on unless the command line
// says otherwise: each repetition of every benchmark runs at a random place
// in the run, so that the machine's speed drifting during the run (by up to
// a third on a shared one) moves baseline and candidate alike, and their
// ratio does not depend on which ran first. The report's context then names
// the instruction set the program was compiled for.
void initialize_interleaved(int& argc, char**& argv);

}  // namespace kinsynth::bench
