#include "summary_columns.h"

#include <array>
#include <charconv>
#include <cstdio>

#include "batch_sweep.h"
#include "collbing/configio/numbers.h"

namespace collbing::app {

namespace {

const std::array<SummaryColumn, 16> kColumns = {{
    {"completed", &RunSummary::completed},
    {"turns", &RunSummary::turns},
    {"sim_seconds", &RunSummary::sim_seconds},
    {"tasks_achieved", &RunSummary::tasks_achieved},
    {"messages_sent", &RunSummary::messages_sent},
    {"messages_lost", &RunSummary::messages_lost},
    {"robots_failed", &RunSummary::robots_failed},
    {"overlaps", &RunSummary::overlaps},
    {"overlap_turns", &RunSummary::overlap_turns},
    {"distance_m", &RunSummary::distance_m},
    {"items_done", &RunSummary::items_done, false, true, "blocks_placed"},
    {"items_total", &RunSummary::items_total, false, true, "blocks_total"},
    {"wall_seconds", &RunSummary::wall_seconds, false, false},
    {"trace_hash", &RunSummary::trace_hash, true},
    {"world_hash", &RunSummary::world_hash, true},
    {"reason", &RunSummary::reason},
}};

std::string hex16(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

template <typename Int>
bool readInt(const std::string& s, Int& out, int base = 10) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out, base);
  return !s.empty() && ec == std::errc() && ptr == s.data() + s.size();
}

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

std::span<const SummaryColumn> summaryColumns() {
  return kColumns;
}

std::string formatField(const SummaryColumn& column, const RunSummary& s) {
  return std::visit(Overloaded{
                        [&](bool RunSummary::*f) { return std::string(s.*f ? "1" : "0"); },
                        [&](double RunSummary::*f) { return formatReal(s.*f); },
                        [&](std::string RunSummary::*f) { return s.*f; },
                        [&](std::uint64_t RunSummary::*f) {
                          return column.hex ? hex16(s.*f) : std::to_string(s.*f);
                        },
                        [&](auto f) { return std::to_string(s.*f); },
                    },
                    column.field);
}

std::string parseField(const SummaryColumn& column, const std::string& text, RunSummary& s) {
  return std::visit(
      Overloaded{
          [&](bool RunSummary::*f) -> std::string {
            if (text == "1" || text == "true") {
              s.*f = true;
            } else if (text == "0" || text == "false") {
              s.*f = false;
            } else {
              return "1 or 0";
            }
            return {};
          },
          [&](double RunSummary::*f) -> std::string {
            const auto v = configio::parseReal(text);
            if (!v || *v < 0.0) {
              return "a number >= 0";
            }
            s.*f = *v;
            return {};
          },
          [&](std::string RunSummary::*f) -> std::string {
            s.*f = text;
            return {};
          },
          [&](std::uint64_t RunSummary::*f) -> std::string {
            if (column.hex) {
              return text.size() == 16 && readInt(text, s.*f, 16) ? std::string() : "16 hex digits";
            }
            return readInt(text, s.*f) ? std::string() : "a whole number >= 0";
          },
          [&](auto f) -> std::string {
            return readInt(text, s.*f) && s.*f >= 0 ? std::string() : "a whole number >= 0";
          },
      },
      column.field);
}

bool sameField(const SummaryColumn& column, const RunSummary& a, const RunSummary& b) {
  return std::visit([&](auto f) { return a.*f == b.*f; }, column.field);
}

nlohmann::ordered_json summaryJson(const RunSummary& s) {
  nlohmann::ordered_json j;
  for (const auto& c : summaryColumns()) {
    std::visit(Overloaded{
                   [&](std::string RunSummary::*f) {
                     if (!(s.*f).empty()) {
                       j[std::string(c.name)] = s.*f;
                     }
                   },
                   [&](std::uint64_t RunSummary::*f) {
                     if (c.hex) {
                       j[std::string(c.name)] = hex16(s.*f);
                     } else {
                       j[std::string(c.name)] = s.*f;
                     }
                   },
                   [&](auto f) { j[std::string(c.name)] = s.*f; },
               },
               c.field);
  }
  j["allocator"] = s.allocator;
  j["seed"] = s.seed;
  return j;
}

}  // namespace collbing::app
