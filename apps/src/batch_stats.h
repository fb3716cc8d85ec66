// `collbing summarize`: per-cell statistics of batch results (completion rate with a Wilson
// interval, completion time and distance travelled with Student-t intervals, messages per task,
// overlaps, ratios of time and distance to the
// allocator registry's baseline), the table, and gnuplot plots.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "batch_csv.h"

namespace collbing::app {

/// The p-quantile of Student's t distribution with `df` degrees of freedom (df > 0,
/// 0 < p < 1), from the regularized incomplete beta function, by bisection to 1e-12.
double studentTQuantile(double p, double df);

/// Median of the values (the mean of the middle two for an even count). REQUIRES: not empty.
double median(std::vector<double> values);

/// One cell of the sweep: every run with the same scenario, allocator, failure setting and loss.
struct CellStats {
  std::string scenario;
  std::string allocator;
  std::string failures;
  double loss = 0.0;
  int runs = 0;
  int completed = 0;
  double completion_rate = 0.0;  ///< completed / runs
  double rate_low = 0.0;         ///< Wilson score 95% interval of the rate.
  double rate_high = 0.0;
  /// Completion time in simulated seconds, over the completed runs only (none: nullopt).
  std::optional<double> median_time;
  std::optional<double> mean_time;
  /// Half-width of the 95% interval of the mean: t(0.975, n-1) * sd / sqrt(n), n completed runs;
  /// nullopt when n < 2.
  std::optional<double> time_ci;
  /// Sum of messages sent / sum of tasks achieved over all runs of the cell (nullopt: no tasks).
  std::optional<double> messages_per_task;
  double overlaps = 0.0;       ///< Mean overlap episodes per run (all runs).
  double overlap_turns = 0.0;  ///< Mean extra robot-turns in overlaps per run (all runs).
  /// Metres travelled by the whole team, mean over the completed runs (the distance it took to
  /// complete the mission; none completed: nullopt), with the 95% t half-width (n < 2: nullopt).
  std::optional<double> mean_distance;
  std::optional<double> distance_ci;
  /// mean_time / mean_time of the baseline allocator's cell (AllocatorRegistry::baseline())
  /// with the same scenario, failures and loss; only for other cells when both have completed
  /// runs.
  std::optional<double> time_ratio;
  /// mean_distance / mean_distance of that same baseline cell, under the same conditions.
  std::optional<double> distance_ratio;
};

/// Groups rows into cells (canonical order) and computes their statistics.
std::vector<CellStats> summarizeRows(const std::vector<ResultRow>& rows);

/// The table: aligned text, or Markdown when `markdown`. The scenario column appears only when
/// there are several scenarios, the ratio columns (time and distance) only when the registry's
/// baseline allocator is present.
std::string formatTable(const std::vector<CellStats>& cells, bool markdown);

/// The allocators side by side: one row per scenario, failure setting and loss; for each
/// allocator other than the registry's baseline its completion rate, time and distance over the
/// baseline's, messages per task and overlaps per run; then the baseline's completion rate,
/// mean time and distance. Empty when the cells hold no baseline or no other allocator.
std::string formatComparison(const std::vector<CellStats>& cells, bool markdown);

/// Writes `dir`/summary.dat and `dir`/plots.gp, and runs gnuplot on the script when
/// it is found: completion-time.png (mean completion time against loss, one line per failure
/// setting and allocator, 95% interval bars), completion-rate.png (with Wilson intervals) and
/// distance.png (mean metres travelled by the team in the completed runs, 95% interval bars).
struct PlotOutcome {
  bool rendered = false;
  std::vector<std::string> files;  ///< Every file written.
  std::string note;                ///< For the user: what was written or why plots were skipped.
};
PlotOutcome writePlots(const std::vector<CellStats>& cells, const std::string& dir,
                       const std::string& gnuplot = "gnuplot");

/// The gnuplot script for the cells (reads summary.dat from the current directory, writes
/// PNGs there) with the given terminal ("pngcairo" or "png").
std::string gnuplotScript(const std::vector<CellStats>& cells, const std::string& terminal);
/// The data file the script reads: one block per line of the plots.
std::string gnuplotData(const std::vector<CellStats>& cells);

}  // namespace collbing::app
