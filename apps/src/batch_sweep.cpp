// Sweep expansion, sharding, per-seed failure choice and the experiment file loader.
#include "batch_sweep.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "collbing/app/allocators.h"
#include "collbing/configio/files.h"
#include "collbing/configio/numbers.h"
#include "collbing/configio/text.h"
#include "collbing/configio/xml_reader.h"
#include "collbing/core/random.h"

namespace collbing::app {

namespace {

using configio::XmlReader;

bool isCount(std::string_view label) {
  return !label.empty() && label.size() <= 9 &&
         std::all_of(label.begin(), label.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::weak_ordering compareFailureLabels(std::string_view a, std::string_view b) {
  const bool ca = isCount(a);
  const bool cb = isCount(b);
  if (ca != cb) {
    return ca ? std::weak_ordering::less : std::weak_ordering::greater;
  }
  if (ca) {
    const int va = std::stoi(std::string(a));
    const int vb = std::stoi(std::string(b));
    if (va != vb) {
      return va <=> vb;
    }
  }
  const int c = a.compare(b);
  return c < 0 ? std::weak_ordering::less
               : (c > 0 ? std::weak_ordering::greater : std::weak_ordering::equivalent);
}

std::weak_ordering compareStrings(const std::string& a, const std::string& b) {
  const int c = a.compare(b);
  return c < 0 ? std::weak_ordering::less
               : (c > 0 ? std::weak_ordering::greater : std::weak_ordering::equivalent);
}

using configio::splitList;

template <typename Int>
std::optional<Int> parseInt(std::string_view s) {
  Int v{};
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
    return std::nullopt;
  }
  return v;
}

bool setError(std::string* error, std::string message) {
  if (error != nullptr) {
    *error = std::move(message);
  }
  return false;
}

}  // namespace

std::weak_ordering compareKeys(const RunKey& a, const RunKey& b) {
  if (auto c = compareStrings(a.scenario, b.scenario); c != 0) {
    return c;
  }
  if (auto c = compareStrings(a.allocator, b.allocator); c != 0) {
    return c;
  }
  if (auto c = compareFailureLabels(a.failures, b.failures); c != 0) {
    return c;
  }
  if (a.loss != b.loss) {
    return a.loss < b.loss ? std::weak_ordering::less : std::weak_ordering::greater;
  }
  return a.seed <=> b.seed;
}

std::string describeKey(const RunKey& key) {
  return "scenario=" + key.scenario + " allocator=" + key.allocator + " failures=" + key.failures +
         " loss=" + formatReal(key.loss) + " seed=" + std::to_string(key.seed);
}

std::vector<RunSpec> expandSweep(const Sweep& sweep) {
  std::vector<RunSpec> runs;
  for (std::size_t s = 0; s < sweep.scenarios.size(); ++s) {
    for (const std::string& allocator : sweep.allocators) {
      for (std::size_t f = 0; f < sweep.failures.size(); ++f) {
        for (double loss : sweep.losses) {
          for (std::uint64_t seed : sweep.seeds) {
            RunSpec r;
            r.key = {sweep.scenarios[s].label, allocator, sweep.failures[f].label, loss, seed};
            r.scenario = s;
            r.failure = f;
            runs.push_back(std::move(r));
          }
        }
      }
    }
  }
  return runs;
}

std::optional<Shard> parseShard(std::string_view text, std::string* error) {
  const auto slash = text.find('/');
  const auto bad = [&](const std::string& why) -> std::optional<Shard> {
    setError(error, "--shard '" + std::string(text) + "': " + why);
    return std::nullopt;
  };
  if (slash == std::string_view::npos) {
    return bad("expected I/N, e.g. 3/16");
  }
  const auto i = parseInt<int>(text.substr(0, slash));
  const auto n = parseInt<int>(text.substr(slash + 1));
  if (!i || !n) {
    return bad("I and N must be whole numbers");
  }
  if (*n < 1) {
    return bad("N must be at least 1");
  }
  if (*i < 1 || *i > *n) {
    return bad("I must be in 1.." + std::to_string(*n) + " (shards are numbered from 1)");
  }
  return Shard{*i, *n};
}

std::vector<RunSpec> shardRuns(const std::vector<RunSpec>& runs, Shard shard) {
  std::vector<RunSpec> out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(shard.count)) == shard.index - 1) {
      out.push_back(runs[i]);
    }
  }
  return out;
}

core::Diagnostics checkSweep(const Sweep& sweep, std::string_view where) {
  core::Diagnostics d;
  const std::string file(where);
  const auto empty = [&](bool is_empty, const char* what) {
    if (is_empty) {
      d.add(file, 0, std::string("the sweep has no ") + what);
    }
  };
  empty(sweep.scenarios.empty(), "scenario");
  empty(sweep.allocators.empty(), "allocator");
  empty(sweep.failures.empty(), "failure setting");
  empty(sweep.losses.empty(), "loss rate");
  empty(sweep.seeds.empty(), "seed");
  std::set<std::string> labels;
  for (const auto& s : sweep.scenarios) {
    if (s.label.empty() || s.label.find_first_of(",\"\n\r") != std::string::npos) {
      d.add(file, s.line,
            "scenario label '" + s.label + "' must be non-empty, without commas or quotes");
    } else if (!labels.insert(s.label).second) {
      d.add(file, s.line, "scenario label '" + s.label + "' is used twice");
    }
  }
  std::set<std::string> allocators;
  for (const auto& a : sweep.allocators) {
    if (AllocatorRegistry::builtin().find(a) == nullptr) {
      d.add(file, 0,
            "unknown allocator '" + a + "' (expected " + AllocatorRegistry::builtin().namesText() +
                ")");
    } else if (!allocators.insert(a).second) {
      d.add(file, 0, "allocator '" + a + "' is listed twice");
    }
  }
  std::set<std::string> failure_labels;
  for (const auto& f : sweep.failures) {
    if (f.label.empty() || f.label.find_first_of(",\"\n\r ") != std::string::npos) {
      d.add(
          file, f.line,
          "failure setting '" + f.label + "' must be non-empty, without commas, spaces or quotes");
    } else if (!failure_labels.insert(f.label).second) {
      d.add(file, f.line, "failure setting '" + f.label + "' is listed twice");
    }
    if (f.isSchedule() && isCount(f.label)) {
      d.add(file, f.line,
            "schedule name '" + f.label + "' must not be a number (numbers are failure counts)");
    }
  }
  std::set<double> losses;
  for (double l : sweep.losses) {
    if (!(l >= 0.0 && l <= 1.0)) {
      d.add(file, 0, "loss " + formatReal(l) + " is not in [0, 1]");
    } else if (!losses.insert(l).second) {
      d.add(file, 0, "loss " + formatReal(l) + " is listed twice");
    }
  }
  std::set<std::uint64_t> seeds;
  for (auto s : sweep.seeds) {
    if (!seeds.insert(s).second) {
      d.add(file, 0, "seed " + std::to_string(s) + " is listed twice");
    }
  }
  if (sweep.window.from < 0 || sweep.window.to < sweep.window.from) {
    d.add(file, 0,
          "the failure window " + std::to_string(sweep.window.from) + "-" +
              std::to_string(sweep.window.to) + " is empty or negative");
  }
  if (sweep.max_turns && *sweep.max_turns < 1) {
    d.add(file, 0, "max turns must be at least 1");
  }
  // Every run is expanded into memory before the first one starts.
  constexpr double kMaxRuns = 1e6;
  const double runs =
      static_cast<double>(sweep.scenarios.size()) * static_cast<double>(sweep.allocators.size()) *
      static_cast<double>(sweep.failures.size()) * static_cast<double>(sweep.losses.size()) *
      static_cast<double>(sweep.seeds.size());
  if (runs > kMaxRuns) {
    const std::string count =
        runs < 1e18 ? std::to_string(static_cast<std::uint64_t>(runs)) : formatReal(runs);
    d.add(file, 0,
          "the sweep has " + count +
              " runs; at most 1000000 are allowed (split it into several "
              "experiments)");
  }
  return d;
}

namespace {

/// Agents still alive, by index, whose type has another living agent.
std::vector<std::size_t> eligible(const caps::AgentsConfig& agents, const std::vector<bool>& dead) {
  std::map<std::string, int> alive;
  for (std::size_t i = 0; i < agents.agents.size(); ++i) {
    if (!dead[i]) {
      ++alive[agents.agents[i].type];
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < agents.agents.size(); ++i) {
    if (!dead[i] && alive[agents.agents[i].type] >= 2) {
      out.push_back(i);
    }
  }
  return out;
}

}  // namespace

int maxFailures(const caps::AgentsConfig& agents) {
  std::map<std::string, int> per_type;
  for (const auto& a : agents.agents) {
    ++per_type[a.type];
  }
  int n = 0;
  for (const auto& [type, count] : per_type) {
    n += count - 1;
  }
  return n;
}

std::optional<std::vector<FailureSpec>> chooseFailures(const caps::AgentsConfig& agents, int count,
                                                       std::uint64_t seed, FailureWindow window,
                                                       std::string* error) {
  core::Rng rng(core::Rng::deriveSeed(seed, "failures"));
  std::vector<bool> dead(agents.agents.size(), false);
  std::vector<FailureSpec> out;
  for (int k = 0; k < count; ++k) {
    const auto candidates = eligible(agents, dead);
    if (candidates.empty()) {
      setError(error, std::to_string(count) + " failures: at most " +
                          std::to_string(maxFailures(agents)) +
                          " robots of this team can fail while every agent type keeps a living "
                          "robot");
      return std::nullopt;
    }
    const std::size_t pick = candidates[rng.below(candidates.size())];
    dead[pick] = true;
    const auto span = static_cast<std::uint64_t>(window.to - window.from + 1);
    const core::Turn turn = window.from + static_cast<core::Turn>(rng.below(span));
    out.push_back({agents.agents[pick].name, turn, std::nullopt});
  }
  std::sort(out.begin(), out.end(), [](const FailureSpec& a, const FailureSpec& b) {
    return a.turn != b.turn ? a.turn < b.turn : a.robot < b.robot;
  });
  return out;
}

void shuffleStarts(caps::AgentsConfig& agents, std::uint64_t seed) {
  core::Rng rng(core::Rng::deriveSeed(seed, "placement"));
  auto& list = agents.agents;
  for (std::size_t i = list.size(); i > 1; --i) {
    const std::size_t j = rng.below(i);
    std::swap(list[i - 1].position, list[j].position);
    std::swap(list[i - 1].heading, list[j].heading);
  }
}

std::string formatSchedule(const std::vector<FailureSpec>& schedule) {
  std::string out;
  for (const auto& f : schedule) {
    if (!out.empty()) {
      out += ';';
    }
    out += f.robot + "@" + std::to_string(f.turn);
    if (f.recover) {
      out += "-" + std::to_string(*f.recover);
    }
  }
  return out;
}

std::string formatReal(double value) {
  return configio::formatExact(value);
}

std::optional<std::vector<double>> parseLossList(std::string_view text, std::string_view option,
                                                 std::string* error) {
  std::vector<double> out;
  for (const auto& piece : splitList(text)) {
    const auto v = configio::parseReal(piece);
    if (!v || *v < 0.0 || *v > 1.0) {
      setError(error, std::string(option) + ": '" + piece + "' is not a number in [0, 1]");
      return std::nullopt;
    }
    out.push_back(*v);
  }
  if (out.empty()) {
    setError(error, std::string(option) + ": empty list");
    return std::nullopt;
  }
  return out;
}

std::optional<std::vector<int>> parseCountList(std::string_view text, std::string_view option,
                                               std::string* error) {
  std::vector<int> out;
  for (const auto& piece : splitList(text)) {
    const auto v = parseInt<int>(piece);
    if (!v || *v < 0 || *v > 1000) {
      setError(error, std::string(option) + ": '" + piece + "' is not a whole number in [0, 1000]");
      return std::nullopt;
    }
    out.push_back(*v);
  }
  if (out.empty()) {
    setError(error, std::string(option) + ": empty list");
    return std::nullopt;
  }
  return out;
}

std::optional<std::vector<std::uint64_t>> parseSeedList(std::string_view text,
                                                        std::string_view option,
                                                        std::string* error) {
  std::vector<std::uint64_t> out;
  for (const auto& piece : splitList(text)) {
    const auto v = parseInt<std::uint64_t>(piece);
    if (!v) {
      setError(error, std::string(option) + ": '" + piece + "' is not an unsigned integer");
      return std::nullopt;
    }
    out.push_back(*v);
  }
  if (out.empty()) {
    setError(error, std::string(option) + ": empty list");
    return std::nullopt;
  }
  return out;
}

std::optional<FailureWindow> parseWindow(std::string_view text, std::string* error) {
  const auto dash = text.find('-');
  std::optional<core::Turn> from, to;
  if (dash != std::string_view::npos) {
    from = parseInt<core::Turn>(text.substr(0, dash));
    to = parseInt<core::Turn>(text.substr(dash + 1));
  }
  if (!from || !to || *from < 0 || *to < *from) {
    setError(error, "--failure-window '" + std::string(text) +
                        "': expected FROM-TO, whole turns with 0 <= FROM <= TO");
    return std::nullopt;
  }
  return FailureWindow{*from, *to};
}

std::vector<std::uint64_t> firstSeeds(int count) {
  std::vector<std::uint64_t> out;
  for (int i = 1; i <= count; ++i) {
    out.push_back(static_cast<std::uint64_t>(i));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Experiment files.

namespace {

/// A list attribute of reals; reports the first bad piece.
std::optional<std::vector<double>> readLosses(XmlReader& r, const pugi::xml_node& node) {
  const auto text = r.text(node, "values");
  if (!text) {
    return std::nullopt;
  }
  std::string error;
  auto v = parseLossList(*text, "values", &error);
  if (!v) {
    r.error(node, error);
  }
  return v;
}

std::string resolve(const std::string& base_dir, const std::string& path) {
  if (path.empty() || base_dir.empty() || std::filesystem::path(path).is_absolute()) {
    return path;
  }
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

}  // namespace

namespace {

/// A <generate> child of <scenario>: the generator's options (collbing/app/construction/generator.h).
void readGenerate(XmlReader& r, const pugi::xml_node& scenario, ScenarioSpec& s) {
  for (const pugi::xml_node g : scenario.children()) {
    if (g.type() != pugi::node_element) {
      continue;
    }
    if (std::string_view(g.name()) != "generate") {
      r.error(g, "unknown element inside <scenario> (expected <generate>)");
      continue;
    }
    if (s.generate) {
      r.error(g, "may appear only once in a <scenario>");
      continue;
    }
    if (!s.files.environment.empty() || !s.files.agents.empty()) {
      r.error(g, "a generated scenario has no 'environment' or 'agents' file");
    }
    r.onlyAttributes(
        g, {"robots", "team", "blocks", "arena", "layout", "placement", "obstacles", "seed"});
    GeneratorOptions o;
    const bool has_robots = static_cast<bool>(g.attribute("robots"));
    if (has_robots) {
      o.robots = static_cast<int>(r.integer(g, "robots", 6, 1, 100000));
    }
    if (const auto a = g.attribute("team")) {
      o.team = parseCounts(a.value());
      if (!o.team) {
        r.error(g, "attribute 'team' = \"" + std::string(a.value()) +
                       "\" must be SEARCHERS,AC,B (e.g. 4,4,4)");
      } else if (has_robots && (*o.team)[0] + (*o.team)[1] + (*o.team)[2] != o.robots) {
        r.error(g, "'team' and 'robots' disagree on the team size");
      }
    } else if (!has_robots) {
      r.error(g, "give 'robots' or 'team'");
    }
    if (const auto a = g.attribute("blocks")) {
      o.blocks = parseCounts(a.value());
      if (!o.blocks) {
        r.error(g, "attribute 'blocks' = \"" + std::string(a.value()) +
                       "\" must be A,B,C block counts (e.g. 6,4,4)");
      }
    }
    if (const auto a = g.attribute("arena")) {
      o.arena = parseArenaSize(a.value());
      if (!o.arena) {
        r.error(g, "attribute 'arena' = \"" + std::string(a.value()) +
                       "\" must be WIDTHxHEIGHT in m (e.g. 30x25)");
      }
    }
    if (const auto a = g.attribute("layout")) {
      if (auto l = parseLayout(a.value())) {
        o.layout = *l;
      } else {
        r.error(g, "attribute 'layout' = \"" + std::string(a.value()) +
                       "\" must be row, middle or scattered");
      }
    }
    if (const auto a = g.attribute("placement")) {
      if (auto p = parsePlacement(a.value())) {
        o.placement = *p;
      } else {
        r.error(
            g, "attribute 'placement' = \"" + std::string(a.value()) + "\" must be rows or random");
      }
    }
    if (g.attribute("obstacles")) {
      o.obstacles = static_cast<int>(r.integer(g, "obstacles", 0, 0, 10000));
    }
    if (g.attribute("seed")) {
      o.seed = static_cast<std::uint64_t>(r.integer(g, "seed", 1, 0, std::int64_t{1} << 62));
      s.generate_seed = true;
    }
    s.generate = o;
  }
}

}  // namespace

SweepLoad parseExperiment(std::string_view xml, std::string_view filename,
                          const std::string& base_dir) {
  SweepLoad out;
  XmlReader r(xml, filename, out.diagnostics);
  pugi::xml_document doc;
  if (!r.load(doc)) {
    return out;
  }
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "experiment") {
    r.error(root, "the root element must be <experiment>");
    return out;
  }
  r.onlyAttributes(root, {"name", "maxTurns", "range"});
  Sweep sweep;
  sweep.source = std::string(filename);
  sweep.scenarios.clear();
  if (const auto a = root.attribute("name")) {
    sweep.name = a.value();
  }
  if (root.attribute("maxTurns")) {
    sweep.max_turns = r.integer(root, "maxTurns", kBaseMaxTurns, 1, 100000000);
  }
  if (root.attribute("range")) {
    sweep.range = r.real(root, "range", 0.0, configio::Bounds::in(0.0, caps::kMaxRadioRange));
  }
  bool seen_loss = false, seen_seeds = false, seen_allocators = false, seen_failures = false;
  const auto once = [&](const pugi::xml_node& node, bool& seen) {
    if (seen) {
      r.error(node, "may appear only once");
    }
    seen = true;
  };
  for (const pugi::xml_node child : root.children()) {
    if (child.type() != pugi::node_element) {
      continue;
    }
    const std::string_view name = child.name();
    if (name == "scenario") {
      r.onlyAttributes(
          child, {"label", "environment", "agents", "costs", "goals", "roles", "shuffleRobots"});
      ScenarioSpec s;
      s.line = r.line(child);
      if (const auto a = child.attribute("label")) {
        s.label = a.value();
      }
      s.files.environment = resolve(base_dir, child.attribute("environment").value());
      s.files.agents = resolve(base_dir, child.attribute("agents").value());
      s.files.costs = resolve(base_dir, child.attribute("costs").value());
      s.files.goals = resolve(base_dir, child.attribute("goals").value());
      s.files.roles = resolve(base_dir, child.attribute("roles").value());
      if (const auto a = child.attribute("shuffleRobots")) {
        const std::string_view v = a.value();
        if (v == "true" || v == "1") {
          s.shuffle_robots = true;
        } else if (v != "false" && v != "0") {
          r.error(child,
                  "attribute 'shuffleRobots' = \"" + std::string(v) + "\" must be true or false");
        }
      }
      readGenerate(r, child, s);
      sweep.scenarios.push_back(std::move(s));
    } else if (name == "loss") {
      once(child, seen_loss);
      r.onlyAttributes(child, {"values"});
      if (auto v = readLosses(r, child)) {
        sweep.losses = *v;
      }
    } else if (name == "seeds") {
      once(child, seen_seeds);
      r.onlyAttributes(child, {"count", "first", "values"});
      const bool has_values = static_cast<bool>(child.attribute("values"));
      const bool has_count = static_cast<bool>(child.attribute("count"));
      if (has_values == has_count) {
        r.error(child, "give either 'count' (with optional 'first') or 'values'");
      } else if (has_values) {
        std::string error;
        if (auto v = parseSeedList(child.attribute("values").value(), "values", &error)) {
          sweep.seeds = *v;
        } else {
          r.error(child, error);
        }
      } else {
        const auto count = r.integer(child, "count", 1, 1000000);
        const auto first = r.integer(child, "first", 1, 0, std::int64_t{1} << 62);
        if (count) {
          sweep.seeds.clear();
          for (std::int64_t i = 0; i < *count; ++i) {
            sweep.seeds.push_back(static_cast<std::uint64_t>(first + i));
          }
        }
      }
    } else if (name == "allocators") {
      once(child, seen_allocators);
      r.onlyAttributes(child, {"values"});
      if (const auto text = r.text(child, "values")) {
        sweep.allocators = splitList(*text);
        for (const auto& a : sweep.allocators) {
          if (AllocatorRegistry::builtin().find(a) == nullptr) {
            r.error(child, "unknown allocator '" + a + "' (expected " +
                               AllocatorRegistry::builtin().namesText() + ")");
          }
        }
      }
    } else if (name == "failures") {
      once(child, seen_failures);
      r.onlyAttributes(child, {"counts", "from", "to"});
      if (const auto text = r.text(child, "counts")) {
        std::string error;
        if (auto v = parseCountList(*text, "counts", &error)) {
          for (int c : *v) {
            FailureSetting f;
            f.label = std::to_string(c);
            f.count = c;
            f.line = r.line(child);
            sweep.failures.push_back(std::move(f));
          }
        } else {
          r.error(child, error);
        }
      }
      sweep.window.from = r.integer(child, "from", sweep.window.from, 0, 100000000);
      sweep.window.to = r.integer(child, "to", sweep.window.to, 0, 100000000);
      if (sweep.window.to < sweep.window.from) {
        r.error(child, "'to' must not be smaller than 'from'");
      }
    } else if (name == "schedule") {
      r.onlyAttributes(child, {"name"});
      FailureSetting f;
      f.line = r.line(child);
      if (const auto n = r.text(child, "name")) {
        f.label = *n;
      }
      for (const pugi::xml_node fail : child.children()) {
        if (fail.type() != pugi::node_element) {
          continue;
        }
        if (std::string_view(fail.name()) != "fail") {
          r.error(fail, "unknown element inside <schedule> (expected <fail>)");
          continue;
        }
        r.onlyAttributes(fail, {"robot", "turn", "recover"});
        const auto robot = r.text(fail, "robot");
        const auto turn = r.integer(fail, "turn", 0, 100000000);
        std::optional<core::Turn> recover;
        if (fail.attribute("recover")) {
          recover = r.integer(fail, "recover", 0, 100000000);
          if (recover && turn && *recover <= *turn) {
            r.error(fail, "'recover' must be after 'turn'");
          }
        }
        if (robot && turn) {
          f.schedule.push_back({*robot, *turn, recover});
        }
      }
      if (f.schedule.empty()) {
        r.error(child, "a schedule needs at least one <fail robot=... turn=...>");
      }
      sweep.failures.push_back(std::move(f));
    } else {
      r.error(child,
              "unknown element (expected scenario, loss, seeds, allocators, failures or "
              "schedule)");
    }
  }
  if (sweep.scenarios.empty()) {
    sweep.scenarios.push_back(ScenarioSpec{});
  }
  if (sweep.allocators.empty()) {
    sweep.allocators = {AllocatorRegistry::builtin().entries().front().name};
  }
  if (sweep.failures.empty()) {
    sweep.failures.push_back(FailureSetting{"0", 0, {}, 0});
  }
  if (sweep.losses.empty()) {
    sweep.losses = {0.0};
  }
  if (sweep.seeds.empty() && !seen_seeds) {
    sweep.seeds = {1};
  }
  if (out.diagnostics.ok()) {
    out.diagnostics.append(checkSweep(sweep, filename));
  }
  if (out.diagnostics.ok()) {
    out.sweep = std::move(sweep);
  }
  return out;
}

SweepLoad loadExperiment(const std::string& path) {
  SweepLoad out;
  const std::optional<std::string> text =
      configio::readTextFile(path, out.diagnostics, "experiment file");
  if (!text) {
    return out;
  }
  const std::string base = std::filesystem::path(path).parent_path().string();
  return parseExperiment(*text, path, base);
}

}  // namespace collbing::app
