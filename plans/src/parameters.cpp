#include "collbing/plans/parameters.h"

#include <cassert>
#include <charconv>
#include <cmath>

namespace collbing::plans {

std::string_view nameOf(ParamType t) {
  switch (t) {
    case ParamType::kNumber:
      return "number";
    case ParamType::kInteger:
      return "integer";
    case ParamType::kText:
      return "text";
  }
  return "?";
}

std::optional<ParamType> paramTypeNamed(std::string_view name) {
  for (ParamType t : {ParamType::kNumber, ParamType::kInteger, ParamType::kText}) {
    if (nameOf(t) == name) {
      return t;
    }
  }
  return std::nullopt;
}

bool feeds(ParamType goal_type, ParamType plan_type) {
  return goal_type == plan_type || plan_type == ParamType::kText ||
         (goal_type == ParamType::kInteger && plan_type == ParamType::kNumber);
}

std::string describe(const std::vector<ParamDecl>& decls) {
  std::string out;
  for (const auto& d : decls) {
    if (!out.empty()) {
      out += ", ";
    }
    out += d.name;
    out += d.required ? ": " : "?: ";
    out += nameOf(d.type);
  }
  return out;
}

PlanArgs::PlanArgs(const std::vector<ParamDecl>& decls, const core::TaskParams& params) {
  for (const auto& d : decls) {
    declared_.emplace(d.name, d.type);
    const auto it = params.find(d.name);
    if (it == params.end()) {
      continue;
    }
    const std::string& s = it->second;
    const char* end = s.data() + s.size();
    switch (d.type) {
      case ParamType::kNumber: {
        double v = 0.0;
        const auto r = std::from_chars(s.data(), end, v);
        if (r.ec == std::errc() && r.ptr == end && std::isfinite(v)) {
          values_.emplace(d.name, v);
        } else {
          problems_.push_back(d.name + "='" + s + "' is not a number");
        }
        break;
      }
      case ParamType::kInteger: {
        std::int64_t v = 0;
        const auto r = std::from_chars(s.data(), end, v);
        if (r.ec == std::errc() && r.ptr == end) {
          values_.emplace(d.name, v);
        } else {
          problems_.push_back(d.name + "='" + s + "' is not an integer");
        }
        break;
      }
      case ParamType::kText:
        values_.emplace(d.name, s);
        break;
    }
  }
}

const PlanArgs::Value* PlanArgs::find(std::string_view name, ParamType type) const {
  [[maybe_unused]] const auto d = declared_.find(name);
  assert(d != declared_.end() && d->second == type && "the plan reads a parameter it declares");
  (void)type;
  const auto it = values_.find(name);
  return it == values_.end() ? nullptr : &it->second;
}

std::optional<double> PlanArgs::number(std::string_view name) const {
  const Value* v = find(name, ParamType::kNumber);
  return v == nullptr ? std::nullopt : std::optional(std::get<double>(*v));
}

std::optional<std::int64_t> PlanArgs::integer(std::string_view name) const {
  const Value* v = find(name, ParamType::kInteger);
  return v == nullptr ? std::nullopt : std::optional(std::get<std::int64_t>(*v));
}

std::optional<std::string> PlanArgs::text(std::string_view name) const {
  const Value* v = find(name, ParamType::kText);
  return v == nullptr ? std::nullopt : std::optional(std::get<std::string>(*v));
}

bool PlanArgs::has(std::string_view name) const {
  return values_.find(name) != values_.end();
}

}  // namespace collbing::plans
