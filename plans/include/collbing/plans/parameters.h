// Typed plan parameters. A plan declares the parameters it reads (name, type, required); the
// scenario loader checks at load time that the goal each plan achieves declares them (and, when
// the goal model gives a type, that it fits), and the plan receives them converted to their
// types when it starts. Task parameters travel as text between robots; this is where they
// become numbers.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "collbing/core/task.h"

namespace collbing::plans {

/// The type of a plan parameter.
enum class ParamType {
  kNumber,   ///< A finite decimal number ("3.500").
  kInteger,  ///< A whole number ("7", an object id or a counter).
  kText,     ///< Any text, as it is.
};

/// "number", "integer" or "text" (the names goal models use in <parameter type="...">).
std::string_view nameOf(ParamType t);
/// The type called `name`, if any.
std::optional<ParamType> paramTypeNamed(std::string_view name);
/// True when a goal parameter declared with type `goal_type` can feed a plan parameter of
/// type `plan_type`: the same type, an integer for a number, or anything for text.
bool feeds(ParamType goal_type, ParamType plan_type);

/// One parameter a plan reads.
struct ParamDecl {
  std::string name;
  ParamType type = ParamType::kText;
  bool required = true;  ///< False: the plan works without it.
  std::string description;
};

/// "object: integer, x: number, cell?: integer" (optional ones marked with ?).
std::string describe(const std::vector<ParamDecl>& decls);

/// A plan's parameters as it receives them: the declared ones the task carries, each converted
/// to its declared type. A declared parameter the task lacks, or whose text does not convert,
/// is absent (the loader's check makes that a run-time fault of whoever raised the event).
class PlanArgs {
 public:
  PlanArgs() = default;
  /// Converts the declared parameters of `params`; undeclared ones are ignored.
  PlanArgs(const std::vector<ParamDecl>& decls, const core::TaskParams& params);

  /// REQUIRES (asserted): `name` is declared with the type asked for.
  std::optional<double> number(std::string_view name) const;
  std::optional<std::int64_t> integer(std::string_view name) const;
  std::optional<std::string> text(std::string_view name) const;
  /// True when `name` arrived and converted.
  bool has(std::string_view name) const;
  /// "x='abc' is not a number" for every declared parameter that did not convert, in
  /// declaration order (missing ones are not listed).
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  using Value = std::variant<double, std::int64_t, std::string>;
  const Value* find(std::string_view name, ParamType type) const;
  std::map<std::string, ParamType, std::less<>> declared_;
  std::map<std::string, Value, std::less<>> values_;
  std::vector<std::string> problems_;
};

}  // namespace collbing::plans
