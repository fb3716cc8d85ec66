#include "collbing/organization/render.h"

#include <functional>
#include <sstream>

namespace collbing::org {

namespace {

std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (const auto& s : items) {
    if (!out.empty()) {
      out += sep;
    }
    out += s;
  }
  return out;
}

std::string paramsText(const Params& p) {
  std::vector<std::string> parts;
  for (const auto& [k, v] : p) {
    parts.push_back(k + "=" + v);
  }
  return join(parts, ",");
}

std::string dotEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

}  // namespace

std::string specTreeText(const GoalModel& model) {
  std::ostringstream out;
  out << "goal model " << (model.name().empty() ? "(unnamed)" : model.name()) << "\n";
  std::function<void(SpecId, int)> visit = [&](SpecId s, int depth) {
    const auto& g = model.goal(s);
    out << std::string(static_cast<std::size_t>(depth) * 2, ' ') << g.name;
    if (!g.params.empty()) {
      out << "(" << join(g.params) << ")";
    }
    if (!g.isLeaf()) {
      out << (g.decomposition == Decomposition::kAnd ? " [AND]" : " [OR]");
    }
    if (!g.auctioned) {
      out << " [not auctioned]";
    }
    if (model.isTriggered(s)) {
      out << " [triggered]";
    }
    for (const auto& t : model.triggers()) {
      if (t.from == s) {
        out << (t.positive ? " --" : " --!") << t.event << "(" << join(t.params) << ")--> "
            << model.goal(t.to).name;
      }
    }
    for (const auto& p : model.precedes()) {
      if (p.from == s) {
        out << " precedes " << model.goal(p.to).name;
      }
    }
    out << "\n";
    for (SpecId c : g.children) {
      visit(c, depth + 1);
    }
  };
  visit(model.root(), 1);
  return out.str();
}

std::string specTreeDot(const GoalModel& model) {
  std::ostringstream out;
  out << "digraph \"" << dotEscape(model.name()) << "\" {\n  node [shape=box];\n";
  for (SpecId s = 0; s < model.size(); ++s) {
    const auto& g = model.goal(s);
    std::string label = g.name;
    if (!g.params.empty()) {
      label += "(" + join(g.params) + ")";
    }
    label = dotEscape(label);
    if (!g.isLeaf()) {
      label += g.decomposition == Decomposition::kAnd ? "\\n<<and>>" : "\\n<<or>>";
    }
    out << "  g" << s << " [label=\"" << label << "\"" << (g.isLeaf() ? ", style=rounded" : "")
        << "];\n";
  }
  for (SpecId s = 0; s < model.size(); ++s) {
    for (SpecId c : model.goal(s).children) {
      out << "  g" << s << " -> g" << c << ";\n";
    }
  }
  for (const auto& t : model.triggers()) {
    out << "  g" << t.from << " -> g" << t.to << " [style=dashed, label=\""
        << (t.positive ? "" : "not ") << dotEscape(t.event) << "(" << dotEscape(join(t.params))
        << ")\"];\n";
  }
  for (const auto& p : model.precedes()) {
    out << "  g" << p.from << " -> g" << p.to << " [style=dotted, label=\"precedes\"];\n";
  }
  out << "}\n";
  return out.str();
}

std::string instanceTreeText(const GoalTree& tree) {
  std::ostringstream out;
  if (!tree.initialized()) {
    return "(not initialized)\n";
  }
  std::function<void(InstanceId, int)> visit = [&](InstanceId i, int depth) {
    const auto& g = tree.instance(i);
    out << std::string(static_cast<std::size_t>(depth) * 2, ' ') << tree.label(i);
    if (!g.params.empty()) {
      out << "(" << paramsText(g.params) << ")";
    }
    out << " " << toString(g.state) << "\n";
    for (InstanceId c : g.children) {
      visit(c, depth + 1);
    }
  };
  visit(0, 0);
  return out.str();
}

std::string instanceTreeDot(const GoalTree& tree) {
  auto color = [](GoalState s) {
    switch (s) {
      case GoalState::kTriggered:
        return "lightyellow";
      case GoalState::kActive:
        return "lightblue";
      case GoalState::kAchieved:
        return "palegreen";
      case GoalState::kFailed:
        return "salmon";
      case GoalState::kObviated:
        return "lightgray";
      case GoalState::kRemoved:
        return "gray";
    }
    return "white";
  };
  std::ostringstream out;
  out << "digraph instances {\n  node [shape=box, style=filled];\n";
  for (const auto& g : tree.instances()) {
    std::string label = dotEscape(tree.label(g.id));
    if (!g.params.empty()) {
      label += "\\n" + dotEscape(paramsText(g.params));
    }
    label += "\\n" + std::string(toString(g.state));
    out << "  i" << g.id << " [label=\"" << label << "\", fillcolor=" << color(g.state) << "];\n";
  }
  for (const auto& g : tree.instances()) {
    for (InstanceId c : g.children) {
      out << "  i" << g.id << " -> i" << c << ";\n";
    }
  }
  out << "}\n";
  return out.str();
}

std::string roleModelText(const RoleModel& model) {
  std::ostringstream out;
  out << "role model " << (model.name().empty() ? "(unnamed)" : model.name()) << "\n";
  out << "  capabilities: " << join(model.capabilities()) << "\n";
  for (const auto& r : model.roles()) {
    out << "  role " << r.name;
    if (!r.extends.empty()) {
      out << " extends " << join(r.extends);
    }
    out << "\n    requires: " << join(model.requiredCapabilities(r.name)) << "\n";
    std::vector<std::string> goals;
    for (const auto& [g, score] : r.achieves) {
      goals.push_back(g);
    }
    out << "    achieves: " << join(goals) << "\n";
  }
  for (const auto& a : model.agents()) {
    std::vector<std::string> caps;
    for (const auto& [c, s] : model.possesses(a.name)) {
      std::ostringstream cs;
      cs << c;
      if (s != 1.0) {
        cs << "=" << s;
      }
      caps.push_back(cs.str());
    }
    out << "  agent " << a.name << ": " << join(caps) << "\n";
  }
  return out.str();
}

}  // namespace collbing::org
