#include "ratio_reporter.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include <unistd.h>

namespace kinsynth::bench {
namespace {

// The median over repetitions, so one disturbed repetition on a shared
// machine does not decide the ratio.
double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

// GetAdjustedCPUTime() is in the run's display unit.
double to_nanoseconds(double value, benchmark::TimeUnit unit) {
  switch (unit) {
    case benchmark::kNanosecond: return value;
    case benchmark::kMicrosecond: return value * 1e3;
    case benchmark::kMillisecond: return value * 1e6;
    case benchmark::kSecond: return value * 1e9;
  }
  return value;
}

// Colour only on a terminal, so that a saved report is plain text.
benchmark::ConsoleReporter::OutputOptions console_options() {
  return ::isatty(STDOUT_FILENO) ? benchmark::ConsoleReporter::OO_ColorTabular
                                    : benchmark::ConsoleReporter::OO_Tabular;
}

// What the code under test was compiled for: the ratios of a batch and of
// the 4-lane single-pose columns depend on the vector width, so a report
// without it cannot be compared with another.
std::string instruction_set() {
  std::string vectors =
#if defined(__AVX512F__)
      "AVX-512F";
#elif defined(__AVX2__)
      "AVX2";
#elif defined(__AVX__)
      "AVX";
#elif defined(__SSE2__)
      "SSE2";
#elif defined(__ARM_NEON)
      "NEON";
#else
      "no vector extension known to this report";
#endif
#if defined(__FMA__)
  vectors += ", FMA";
#endif
  const std::string march = KINSYNTH_BENCH_MARCH;
  return vectors + (march.empty() ? " (the compiler's default target)" : " (-march=" + march + ")");
}

}  // namespace

RatioReporter::RatioReporter(std::vector<SpeedupTarget> targets, std::vector<DerivedTime> derived)
    : ConsoleReporter(console_options()), targets_(std::move(targets)), derived_(std::move(derived)) {}

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& run : runs) {
    if (run.error_occurred) continue;
    // Single repetitions, or the median aggregate when only aggregates are
    // reported (--benchmark_report_aggregates_only).
    const bool repetition = run.run_type == Run::RT_Iteration;
    const bool median_aggregate = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
    if (!repetition && !median_aggregate) continue;
    // CPU time, not wall time: on a shared machine the wall clock also counts
    // the time other processes hold the core.
    const double per_iteration = to_nanoseconds(run.GetAdjustedCPUTime(), run.time_unit);
    // A batch benchmark evaluates "poses" poses per iteration; its time per
    // pose is what compares with a one-pose call. A cost benchmark times
    // "operations" operations (sincos calls, flops) per iteration.
    double per_pose = per_iteration;
    for (const char* count : {"poses", "operations"})
      if (const auto found = run.counters.find(count); found != run.counters.end())
        per_pose = per_iteration / found->second.value;
    (repetition ? nanoseconds_ : median_nanoseconds_)[run.run_name.function_name].push_back(per_pose);
  }
}

std::optional<double> RatioReporter::median_time(const std::string& benchmark) const {
  for (const DerivedTime& d : derived_) {
    if (d.name != benchmark) continue;
    double sum = 0;
    for (const auto& [term, weight] : d.terms) {
      const std::optional<double> t = measured_time(term);
      if (!t) return std::nullopt;
      sum += weight * *t;
    }
    return sum;
  }
  return measured_time(benchmark);
}

std::optional<double> RatioReporter::measured_time(const std::string& benchmark) const {
  if (const auto found = nanoseconds_.find(benchmark); found != nanoseconds_.end()) return median(found->second);
  if (const auto found = median_nanoseconds_.find(benchmark); found != median_nanoseconds_.end())
    return found->second.front();
  return std::nullopt;
}

void RatioReporter::Finalize() {
  ConsoleReporter::Finalize();
  std::FILE* out = stdout;
  std::fprintf(out, "\nSpeed-ups measured in this run (median CPU time per call, per pose for batches):\n");
  std::fprintf(out, "(ratio: baseline / candidate; for a target \"<= x\", candidate / baseline)\n");
  std::fprintf(out, "%-70s %12s %12s %9s %8s  %s\n", "comparison", "baseline ns", "candidate ns", "ratio",
               "target", "");
  for (const SpeedupTarget& t : targets_) {
    char target[32] = "-";
    if (t.within > 0)
      std::snprintf(target, sizeof target, "<=%.3gx", t.within);
    else if (t.at_least > 0)
      std::snprintf(target, sizeof target, "%.3gx", t.at_least);
    const std::optional<double> base_ns = median_time(t.baseline);
    const std::optional<double> cand_ns = median_time(t.candidate);
    if (!base_ns || !cand_ns) {
      std::fprintf(out, "%-70s %12s %12s %9s %8s  not measured\n", t.label.c_str(), "-", "-", "-", target);
      continue;
    }
    const double ratio = t.within != 0 ? *cand_ns / *base_ns : *base_ns / *cand_ns;
    const bool has_target = t.within > 0 || (t.within == 0 && t.at_least > 0);
    const bool met = t.within > 0 ? ratio <= t.within : ratio >= t.at_least;
    if (has_target) all_met_ = all_met_ && met;
    std::fprintf(out, "%-70s %12.1f %12.1f %8.2fx %8s  %s\n", t.label.c_str(), *base_ns, *cand_ns, ratio, target,
                 !has_target ? "" : met ? "met" : "NOT met");
  }
  std::fflush(out);
}

void initialize_interleaved(int& argc, char**& argv) {
  // Ahead of the user's arguments, so that theirs win (the last of a flag
  // counts). Static: benchmark keeps pointers into argv.
  static std::string interleave = "--benchmark_enable_random_interleaving=true";
  static std::vector<char*> arguments;
  arguments.assign(argv, argv + argc);
  arguments.insert(arguments.begin() + (argc > 0 ? 1 : 0), interleave.data());
  arguments.push_back(nullptr);
  argc = static_cast<int>(arguments.size()) - 1;
  argv = arguments.data();
  benchmark::Initialize(&argc, argv);
  benchmark::AddCustomContext("Compiled for", instruction_set());
}

}  // namespace kinsynth::bench
