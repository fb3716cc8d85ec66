// Statistics, tables and plots of batch results.
#include "batch_stats.h"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>

#include "collbing/app/allocators.h"

namespace collbing::app {

namespace {

/// Continued fraction of the incomplete beta function (modified Lentz).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-15;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  d = std::abs(d) < kTiny ? kTiny : d;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 1000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + aa * d;
    d = std::abs(d) < kTiny ? kTiny : d;
    c = 1.0 + aa / c;
    c = std::abs(c) < kTiny ? kTiny : c;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + aa * d;
    d = std::abs(d) < kTiny ? kTiny : d;
    c = 1.0 + aa / c;
    c = std::abs(c) < kTiny ? kTiny : c;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps) {
      break;
    }
  }
  return h;
}

/// Regularized incomplete beta I_x(a, b).
double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) {
    return 0.0;
  }
  if (x >= 1.0) {
    return 1.0;
  }
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return front * betaContinuedFraction(a, b, x) / a;
  }
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

/// Student's t CDF.
double studentCdf(double t, double df) {
  const double tail = 0.5 * incompleteBeta(df / 2.0, 0.5, df / (df + t * t));
  return t >= 0 ? 1.0 - tail : tail;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string failureTitle(const std::string& label) {
  const bool count = !label.empty() && std::all_of(label.begin(), label.end(),
                                                   [](char c) { return c >= '0' && c <= '9'; });
  if (!count) {
    return label;
  }
  return label + (label == "1" ? " failure" : " failures");
}

/// The cell of the baseline allocator (the ratios' denominator).
bool isBaseline(const CellStats& c) {
  static const std::string baseline = AllocatorRegistry::builtin().baseline();
  return !baseline.empty() && c.allocator == baseline;
}

double meanOf(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

/// Half-width of the 95% Student-t interval of the mean; nullopt for fewer than two values.
std::optional<double> halfWidth95(const std::vector<double>& values) {
  if (values.size() < 2) {
    return std::nullopt;
  }
  const double n = static_cast<double>(values.size());
  const double mean = meanOf(values);
  double ss = 0.0;
  for (double v : values) {
    ss += (v - mean) * (v - mean);
  }
  return studentTQuantile(0.975, n - 1.0) * std::sqrt(ss / (n - 1.0)) / std::sqrt(n);
}

}  // namespace

double studentTQuantile(double p, double df) {
  if (p == 0.5) {
    return 0.0;
  }
  if (p < 0.5) {
    return -studentTQuantile(1.0 - p, df);
  }
  double lo = 0.0;
  double hi = 1.0;
  while (studentCdf(hi, df) < p && hi < 1e12) {
    hi *= 2.0;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentCdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<CellStats> summarizeRows(const std::vector<ResultRow>& input) {
  std::vector<ResultRow> rows = input;
  sortRows(rows);
  std::vector<CellStats> cells;
  std::size_t i = 0;
  while (i < rows.size()) {
    const RunKey& k = rows[i].key;
    std::size_t j = i;
    while (j < rows.size() && rows[j].key.scenario == k.scenario &&
           rows[j].key.allocator == k.allocator && rows[j].key.failures == k.failures &&
           rows[j].key.loss == k.loss) {
      ++j;
    }
    CellStats c;
    c.scenario = k.scenario;
    c.allocator = k.allocator;
    c.failures = k.failures;
    c.loss = k.loss;
    std::vector<double> times;
    std::vector<double> distances;
    double messages = 0.0;
    double tasks = 0.0;
    double overlaps = 0.0;
    double overlap_turns = 0.0;
    for (std::size_t r = i; r < j; ++r) {
      const RunSummary& s = rows[r].summary;
      ++c.runs;
      if (s.completed) {
        ++c.completed;
        times.push_back(s.sim_seconds);
        distances.push_back(s.distance_m);
      }
      messages += static_cast<double>(s.messages_sent);
      tasks += s.tasks_achieved;
      overlaps += s.overlaps;
      overlap_turns += s.overlap_turns;
    }
    const double n = c.runs;
    c.completion_rate = c.completed / n;
    // Wilson score interval, z = 1.959964.
    constexpr double z = 1.959963984540054;
    const double p = c.completion_rate;
    const double denom = 1.0 + z * z / n;
    const double centre = (p + z * z / (2 * n)) / denom;
    const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom;
    c.rate_low = std::max(0.0, centre - half);
    c.rate_high = std::min(1.0, centre + half);
    if (!times.empty()) {
      c.mean_time = meanOf(times);
      c.median_time = median(times);
      c.time_ci = halfWidth95(times);
      c.mean_distance = meanOf(distances);
      c.distance_ci = halfWidth95(distances);
    }
    if (tasks > 0) {
      c.messages_per_task = messages / tasks;
    }
    c.overlaps = overlaps / n;
    c.overlap_turns = overlap_turns / n;
    cells.push_back(std::move(c));
    i = j;
  }
  for (CellStats& c : cells) {
    if (isBaseline(c) || !c.mean_time) {
      continue;
    }
    for (const CellStats& b : cells) {
      if (!isBaseline(b) || b.scenario != c.scenario || b.failures != c.failures ||
          b.loss != c.loss || !b.mean_time) {
        continue;
      }
      if (*b.mean_time > 0) {
        c.time_ratio = *c.mean_time / *b.mean_time;
      }
      if (*b.mean_distance > 0) {
        c.distance_ratio = *c.mean_distance / *b.mean_distance;
      }
    }
  }
  return cells;
}

namespace {

/// `header` and `table` as Markdown or aligned text; the first `text_columns` are left-aligned.
std::string renderTable(const std::vector<std::string>& header,
                        const std::vector<std::vector<std::string>>& table,
                        std::size_t text_columns, bool markdown) {
  std::string out;
  if (markdown) {
    const auto line = [&](const std::vector<std::string>& r) {
      out += "|";
      for (const auto& f : r) {
        out += " " + f + " |";
      }
      out += "\n";
    };
    line(header);
    out += "|";
    for (std::size_t k = 0; k < header.size(); ++k) {
      out += k < text_columns ? "---|" : "---:|";
    }
    out += "\n";
    for (const auto& r : table) {
      line(r);
    }
    return out;
  }
  // Width in code points ("±" is two bytes in UTF-8).
  const auto width = [](const std::string& s) {
    return static_cast<std::size_t>(
        std::count_if(s.begin(), s.end(), [](char ch) { return (ch & 0xC0) != 0x80; }));
  };
  std::vector<std::size_t> widths(header.size());
  for (std::size_t k = 0; k < header.size(); ++k) {
    widths[k] = width(header[k]);
    for (const auto& r : table) {
      widths[k] = std::max(widths[k], width(r[k]));
    }
  }
  const auto line = [&](const std::vector<std::string>& r) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      const std::string pad(widths[k] - width(r[k]), ' ');
      out += k == 0 ? "" : "  ";
      out += k < text_columns ? r[k] + pad : pad + r[k];
    }
    while (!out.empty() && out.back() == ' ') {
      out.pop_back();
    }
    out += "\n";
  };
  line(header);
  for (const auto& r : table) {
    line(r);
  }
  return out;
}

}  // namespace

std::string formatTable(const std::vector<CellStats>& cells, bool markdown) {
  bool several_scenarios = false;
  bool with_baseline = false;
  for (const auto& c : cells) {
    several_scenarios = several_scenarios || c.scenario != cells.front().scenario;
    with_baseline = with_baseline || isBaseline(c);
  }
  std::vector<std::string> header;
  if (several_scenarios) {
    header.push_back("scenario");
  }
  header.insert(header.end(), {"allocator", "failures", "loss", "runs", "completed", "median s",
                               "mean s ± 95% CI", "msgs/task", "overlaps/run", "mean m"});
  if (with_baseline) {
    const std::string baseline = AllocatorRegistry::builtin().baseline();
    header.insert(header.end(), {"time / " + baseline, "distance / " + baseline});
  }
  std::vector<std::vector<std::string>> table;
  for (const auto& c : cells) {
    std::vector<std::string> row;
    if (several_scenarios) {
      row.push_back(c.scenario);
    }
    row.push_back(c.allocator);
    row.push_back(c.failures);
    row.push_back(formatReal(c.loss));
    row.push_back(std::to_string(c.runs));
    row.push_back(std::to_string(c.completed) + " (" + fixed(100.0 * c.completion_rate, 0) + "%)");
    row.push_back(c.median_time ? fixed(*c.median_time, 1) : "-");
    std::string mean = c.mean_time ? fixed(*c.mean_time, 1) : "-";
    if (c.time_ci) {
      mean += " ± " + fixed(*c.time_ci, 1);
    }
    row.push_back(mean);
    row.push_back(c.messages_per_task ? fixed(*c.messages_per_task, 0) : "-");
    row.push_back(fixed(c.overlaps, 2));
    row.push_back(c.mean_distance ? fixed(*c.mean_distance, 0) : "-");
    if (with_baseline) {
      row.push_back(c.time_ratio ? fixed(*c.time_ratio, 2) : "-");
      row.push_back(c.distance_ratio ? fixed(*c.distance_ratio, 2) : "-");
    }
    table.push_back(std::move(row));
  }
  return renderTable(header, table, several_scenarios ? 3 : 2, markdown);
}

std::string formatComparison(const std::vector<CellStats>& cells, bool markdown) {
  const std::string baseline = AllocatorRegistry::builtin().baseline();
  std::vector<std::string> others;
  bool several_scenarios = false;
  bool with_baseline = false;
  for (const auto& c : cells) {
    several_scenarios = several_scenarios || c.scenario != cells.front().scenario;
    with_baseline = with_baseline || isBaseline(c);
    if (!isBaseline(c) && std::find(others.begin(), others.end(), c.allocator) == others.end()) {
      others.push_back(c.allocator);
    }
  }
  // In registration order; names the registry does not know last.
  const auto rank = [](const std::string& name) {
    const auto& entries = AllocatorRegistry::builtin().entries();
    std::size_t k = 0;
    while (k < entries.size() && entries[k].name != name) {
      ++k;
    }
    return k;
  };
  std::stable_sort(others.begin(), others.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  if (!with_baseline || others.empty()) {
    return {};
  }
  std::vector<std::string> header;
  if (several_scenarios) {
    header.push_back("scenario");
  }
  header.insert(header.end(), {"failures", "loss"});
  for (const auto& a : others) {
    header.insert(header.end(),
                  {a + " done", a + " time / " + baseline, a + " distance / " + baseline,
                   a + " msgs/task", a + " overlaps/run"});
  }
  header.insert(header.end(), {baseline + " done", baseline + " mean s", baseline + " mean m"});
  const auto rate = [](const CellStats* c) {
    return c == nullptr ? std::string("-") : fixed(100.0 * c->completion_rate, 0) + "%";
  };
  const auto opt = [](const std::optional<double>& v, int digits) {
    return v ? fixed(*v, digits) : std::string("-");
  };
  // One row per condition (scenario, failures, loss), in the cells' order.
  std::vector<std::vector<std::string>> table;
  std::vector<const CellStats*> conditions;
  for (const auto& c : cells) {
    const bool seen = std::any_of(conditions.begin(), conditions.end(), [&](const CellStats* k) {
      return k->scenario == c.scenario && k->failures == c.failures && k->loss == c.loss;
    });
    if (!seen) {
      conditions.push_back(&c);
    }
  }
  std::sort(conditions.begin(), conditions.end(), [](const CellStats* a, const CellStats* b) {
    return std::tie(a->scenario, a->failures, a->loss) <
           std::tie(b->scenario, b->failures, b->loss);
  });
  for (const CellStats* k : conditions) {
    const auto find = [&](const std::string& allocator) -> const CellStats* {
      for (const auto& c : cells) {
        if (c.allocator == allocator && c.scenario == k->scenario && c.failures == k->failures &&
            c.loss == k->loss) {
          return &c;
        }
      }
      return nullptr;
    };
    std::vector<std::string> row;
    if (several_scenarios) {
      row.push_back(k->scenario);
    }
    row.push_back(k->failures);
    row.push_back(formatReal(k->loss));
    for (const auto& a : others) {
      const CellStats* c = find(a);
      row.push_back(rate(c));
      row.push_back(c == nullptr ? "-" : opt(c->time_ratio, 2));
      row.push_back(c == nullptr ? "-" : opt(c->distance_ratio, 2));
      row.push_back(c == nullptr ? "-" : opt(c->messages_per_task, 0));
      row.push_back(c == nullptr ? "-" : fixed(c->overlaps, 2));
    }
    const CellStats* b = find(baseline);
    row.push_back(rate(b));
    row.push_back(b == nullptr ? "-" : opt(b->mean_time, 1));
    row.push_back(b == nullptr ? "-" : opt(b->mean_distance, 0));
    table.push_back(std::move(row));
  }
  return renderTable(header, table, several_scenarios ? 2 : 1, markdown);
}

namespace {

/// A line of the plots: cells of one scenario, allocator and failure setting, by loss.
struct Series {
  std::string title;
  std::vector<const CellStats*> cells;
  bool baseline = false;  ///< Drawn dashed, so the baseline stands apart from the others.
};

std::vector<Series> seriesOf(const std::vector<CellStats>& cells) {
  bool several_scenarios = false;
  bool several_allocators = false;
  for (const auto& c : cells) {
    several_scenarios = several_scenarios || c.scenario != cells.front().scenario;
    several_allocators = several_allocators || c.allocator != cells.front().allocator;
  }
  std::vector<Series> out;
  std::map<std::string, std::size_t> index;
  for (const auto& c : cells) {  // canonical order: loss varies fastest within a series
    const std::string id = c.scenario + "\n" + c.allocator + "\n" + c.failures;
    auto it = index.find(id);
    if (it == index.end()) {
      std::string title = failureTitle(c.failures);
      if (several_allocators) {
        title = c.allocator + ", " + title;
      }
      if (several_scenarios) {
        title = c.scenario + ", " + title;
      }
      it = index.emplace(id, out.size()).first;
      out.push_back({title, {}, isBaseline(c)});
    }
    out[it->second].cells.push_back(&c);
  }
  return out;
}

std::string gnuplotString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out + "\"";
}

std::string number(std::optional<double> v) {
  return v ? formatReal(*v) : "NaN";
}

int runCommand(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1) {
    return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}

}  // namespace

std::string gnuplotData(const std::vector<CellStats>& cells) {
  std::string out;
  const auto series = seriesOf(cells);
  for (std::size_t s = 0; s < series.size(); ++s) {
    out += "# " + series[s].title + "\n";
    out +=
        "# loss mean_s ci_s median_s rate_pct rate_low_pct rate_high_pct runs completed mean_m "
        "ci_m\n";
    for (const CellStats* c : series[s].cells) {
      out += formatReal(c->loss) + " " + number(c->mean_time) + " " +
             number(c->mean_time ? std::optional<double>(c->time_ci.value_or(0.0)) : std::nullopt) +
             " " + number(c->median_time) + " " + formatReal(100.0 * c->completion_rate) + " " +
             formatReal(100.0 * c->rate_low) + " " + formatReal(100.0 * c->rate_high) + " " +
             std::to_string(c->runs) + " " + std::to_string(c->completed) + " " +
             number(c->mean_distance) + " " +
             number(c->mean_distance ? std::optional<double>(c->distance_ci.value_or(0.0))
                                     : std::nullopt) +
             "\n";
    }
    out += "\n\n";  // gnuplot: a new index
  }
  return out;
}

std::string gnuplotScript(const std::vector<CellStats>& cells, const std::string& terminal) {
  const auto series = seriesOf(cells);
  double max_loss = 0.0;
  for (const auto& c : cells) {
    max_loss = std::max(max_loss, c.loss);
  }
  const double spread = max_loss > 0 ? max_loss * 0.012 : 0.01;
  std::ostringstream g;
  g << "# Generated by collbing summarize; run in this folder: gnuplot plots.gp\n";
  g << "set terminal " << terminal << " size 900,600"
    << (terminal == "pngcairo" ? " enhanced font 'DejaVu Sans,11'" : "") << "\n";
  g << "set datafile missing 'NaN'\n";
  g << "set key outside right top box\n";
  g << "set grid\n";
  g << "set xlabel 'message loss probability (per receiver)'\n";
  g << "set xrange [" << formatReal(-0.05 * std::max(max_loss, 0.1)) << ":"
    << formatReal(max_loss + 0.05 * std::max(max_loss, 0.1)) << "]\n";
  const auto offset = [&](std::size_t s) {
    const double o = (static_cast<double>(s) - (series.size() - 1) / 2.0) * spread;
    return formatReal(o);
  };
  const bool none_completed = std::none_of(
      cells.begin(), cells.end(), [](const CellStats& c) { return c.mean_time.has_value(); });
  // A mean over the completed runs (time: columns 2:3, distance: 10:11) against loss. gnuplot
  // refuses a plot whose points are all undefined: series without a completed run are left
  // out, and a plot with none at all says so.
  const auto meanPlot = [&](const std::string& png, const std::string& title,
                            const std::string& ylabel, const std::string& columns) {
    g << "\nset output '" << png << "'\n";
    g << "set title '" << title << "'\n";
    g << "set ylabel '" << ylabel << "'\n";
    g << "set yrange [0:*]\n";
    if (none_completed) {
      g << "set yrange [0:1]\n";
      g << "set label 1 'no run completed' at graph 0.5,0.5 center\n";
    }
    bool any = false;
    g << "plot ";
    for (std::size_t s = 0; s < series.size(); ++s) {
      const bool has_mean =
          std::any_of(series[s].cells.begin(), series[s].cells.end(),
                      [](const CellStats* c) { return c->mean_time.has_value(); });
      if (!has_mean) {
        continue;
      }
      g << (any ? ", \\\n     " : "") << "'summary.dat' index " << s << " using ($1+" << offset(s)
        << "):" << columns << " with yerrorlines lw 2 pt 7" << (series[s].baseline ? " dt 2" : "")
        << " title " << gnuplotString(series[s].title);
      any = true;
    }
    if (!any) {
      g << "-1 notitle\n";
      g << "# (no run completed)\n";
    }
    g << "\nunset label 1\n";
  };
  meanPlot("completion-time.png", "Completion time of completed runs (mean, 95% t interval)",
           "simulated seconds", "2:3");
  g << "\nset output 'completion-rate.png'\n";
  g << "set title 'Runs that completed the mission (95% Wilson interval)'\n";
  g << "set ylabel 'completed runs (%)'\n";
  g << "set yrange [0:105]\n";
  g << "plot ";
  for (std::size_t s = 0; s < series.size(); ++s) {
    g << (s == 0 ? "" : ", \\\n     ") << "'summary.dat' index " << s << " using ($1+" << offset(s)
      << "):5:6:7 with yerrorlines lw 2 pt 7" << (series[s].baseline ? " dt 2" : "") << " title "
      << gnuplotString(series[s].title);
  }
  g << "\n";
  meanPlot("distance.png",
           "Distance travelled by the team in completed runs (mean, 95% t interval)",
           "metres (all robots)", "10:11");
  g << "unset output\n";
  return g.str();
}

PlotOutcome writePlots(const std::vector<CellStats>& cells, const std::string& dir,
                       const std::string& gnuplot) {
  namespace fs = std::filesystem;
  PlotOutcome out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    out.note = "plots skipped: cannot create " + dir + ": " + ec.message();
    return out;
  }
  const bool have_gnuplot = runCommand(shellQuote(gnuplot) + " --version >/dev/null 2>&1") == 0;
  std::string terminal = "pngcairo";
  if (have_gnuplot &&
      runCommand(shellQuote(gnuplot) + " -e 'set terminal pngcairo' >/dev/null 2>&1") != 0) {
    terminal = "png";
  }
  const fs::path data = fs::path(dir) / "summary.dat";
  const fs::path script = fs::path(dir) / "plots.gp";
  {
    std::ofstream f(data, std::ios::binary);
    f << gnuplotData(cells);
  }
  {
    std::ofstream f(script, std::ios::binary);
    f << gnuplotScript(cells, terminal);
    if (!f) {
      out.note = "plots skipped: cannot write " + script.string();
      return out;
    }
  }
  out.files = {data.string(), script.string()};
  if (!have_gnuplot) {
    out.note = "plots skipped: '" + gnuplot + "' was not found (install gnuplot-nox); wrote " +
               script.string() + " and " + data.string() + " to render later";
    return out;
  }
  const std::string command = "cd " + shellQuote(dir) + " && " + shellQuote(gnuplot) + " plots.gp";
  if (runCommand(command) != 0) {
    out.note = "plots failed: '" + command + "' did not succeed";
    return out;
  }
  for (const char* png : {"completion-time.png", "completion-rate.png", "distance.png"}) {
    out.files.push_back((fs::path(dir) / png).string());
  }
  out.rendered = true;
  out.note = "plots (" + terminal + "): " + (fs::path(dir) / "completion-time.png").string() +
             ", " + (fs::path(dir) / "completion-rate.png").string() + ", " +
             (fs::path(dir) / "distance.png").string();
  return out;
}

}  // namespace collbing::app
