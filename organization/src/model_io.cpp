#include "collbing/organization/model_io.h"

#include <map>
#include <set>

#include <pugixml.hpp>

#include "collbing/configio/files.h"
#include "collbing/configio/numbers.h"
#include "collbing/configio/text.h"
#include "collbing/configio/xml_reader.h"

namespace collbing::org {

namespace {

/// Elements of one kind (goals, roles, capabilities, agent types) a model file may declare,
/// and how deep <goal> elements may nest: keeps the loaders' and GoalTree's recursion shallow.
constexpr std::size_t kMaxModelElements = 1000;
constexpr int kMaxGoalDepth = 100;
/// Goal preferences lie in [0, kMaxPreference].
constexpr double kMaxPreference = 1e6;

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

std::string trim(std::string_view s) {
  return std::string(configio::trimSpace(s));
}

using configio::rootElement;
using configio::splitList;

/// Shared parsing context: the text (for line numbers), the file name and the diagnostics.
struct Ctx {
  std::string_view text;
  std::string file;
  core::Diagnostics& diags;
  configio::XmlReader reader{text, file, diags};

  int line(const pugi::xml_node& n) const { return reader.line(n); }
  SourceRef at(const pugi::xml_node& n) const { return {file, line(n)}; }
  void error(const pugi::xml_node& n, std::string msg) { reader.report(n, std::move(msg)); }
  /// Reports attributes of `n` not in `allowed`.
  void onlyAttributes(const pugi::xml_node& n, std::initializer_list<std::string_view> allowed) {
    for (const auto& a : n.attributes()) {
      bool ok = false;
      for (auto name : allowed) {
        ok = ok || name == a.name();
      }
      if (!ok) {
        error(n, "unknown attribute " + quoted(a.name()) + " on <" + n.name() + ">");
      }
    }
  }
  /// The attribute's value; reports it when it is missing or empty.
  std::string required(const pugi::xml_node& n, const char* attr) {
    std::string v = trim(n.attribute(attr).value());
    if (v.empty()) {
      error(n, std::string("<") + n.name() + "> needs a non-empty " + attr + "=\"...\"");
    }
    return v;
  }
  bool boolean(const pugi::xml_node& n, const char* attr, bool fallback) {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a) {
      return fallback;
    }
    const std::string v = trim(a.value());
    if (v == "true") {
      return true;
    }
    if (v == "false") {
      return false;
    }
    error(n, std::string(attr) + "=" + quoted(v) + " must be true or false");
    return fallback;
  }
  double number(const pugi::xml_node& n, const char* attr, double fallback) {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a) {
      return fallback;
    }
    const std::string v = trim(a.value());
    if (v.empty()) {
      return fallback;
    }
    const std::optional<double> d = configio::parseReal(v);
    if (!d) {
      error(n, std::string(attr) + "=" + quoted(v) +
                   (configio::isNonFiniteReal(v) ? " is not a finite number" : " is not a number"));
      return fallback;
    }
    return *d;
  }
  /// A goal's preference: a finite number in [0, kMaxPreference].
  double preference(const pugi::xml_node& n) {
    const double p = number(n, "preference", 1.0);
    if (!(p >= 0.0 && p <= kMaxPreference)) {
      error(n, "preference=" + quoted(trim(n.attribute("preference").value())) +
                   " must be in [0, 1e6]");
      return 1.0;
    }
    return p;
  }
  /// Reports (at `root`) a file declaring more than kMaxModelElements elements `tag`, counted
  /// anywhere below `root`; true when within the limit.
  bool withinLimit(const pugi::xml_node& root, const char* tag, const char* what) {
    std::size_t count = 0;
    // Every element below root, in document order, without recursion.
    for (pugi::xml_node d = root.first_child(); d;) {
      count += d.type() == pugi::node_element && std::string_view(d.name()) == tag ? 1 : 0;
      if (d.first_child()) {
        d = d.first_child();
        continue;
      }
      while (d != root && !d.next_sibling()) {
        d = d.parent();
      }
      d = d == root ? pugi::xml_node() : d.next_sibling();
    }
    if (count > kMaxModelElements) {
      error(root, "more than " + std::to_string(kMaxModelElements) + " " + what + " (" +
                      std::to_string(count) + ")");
      return false;
    }
    return true;
  }
};

bool parseXml(std::string_view text, const std::string& file, core::Diagnostics& diags,
              pugi::xml_document& doc) {
  return configio::XmlReader(text, file, diags).load(doc);
}

// --- collbing <goalModel> ---------------------------------------------------------------------

void parseOurGoal(Ctx& ctx, const pugi::xml_node& n, const std::string& parent, GoalModelBuilder& b,
                  int depth) {
  if (depth > kMaxGoalDepth) {
    ctx.error(n, "goals nest more than " + std::to_string(kMaxGoalDepth) + " levels deep");
    return;
  }
  ctx.onlyAttributes(n, {"name", "type", "auctioned", "preference"});
  const std::string name = ctx.required(n, "name");
  Decomposition d = Decomposition::kAnd;
  const std::string type = trim(n.attribute("type").value());
  if (type == "or") {
    d = Decomposition::kOr;
  } else if (!type.empty() && type != "and") {
    ctx.error(n, "type=" + quoted(type) + " of goal " + quoted(name) + " must be and or or");
  }
  const bool auctioned = ctx.boolean(n, "auctioned", true);
  const double preference = ctx.preference(n);
  std::vector<std::string> params;
  std::vector<pugi::xml_node> declared;  // the <parameter> of each entry of params
  for (const auto& c : n.children()) {
    if (c.type() != pugi::node_element) {
      continue;
    }
    const std::string tag = c.name();
    if (tag == "parameter") {
      ctx.onlyAttributes(c, {"name", "type"});
      std::string p = ctx.required(c, "name");
      if (!p.empty()) {
        params.push_back(p);
        declared.push_back(c);
      }
    }
  }
  if (!name.empty()) {
    b.addGoal(name, parent, d, params, ctx.at(n), auctioned, preference);
    for (std::size_t i = 0; i < params.size(); ++i) {
      b.setParameterType(name, params[i], trim(declared[i].attribute("type").value()),
                         ctx.at(declared[i]));
    }
  }
  for (const auto& c : n.children()) {
    if (c.type() != pugi::node_element) {
      continue;
    }
    const std::string tag = c.name();
    if (tag == "parameter" || tag == "description") {
      continue;
    }
    if (tag == "goal") {
      parseOurGoal(ctx, c, name, b, depth + 1);
    } else if (tag == "trigger" || tag == "negativeTrigger") {
      ctx.onlyAttributes(c, {"event", "target"});
      const std::string event = ctx.required(c, "event");
      const std::string target = ctx.required(c, "target");
      std::vector<std::string> eparams;
      for (const auto& p : c.children()) {
        if (p.type() != pugi::node_element) {
          continue;
        }
        if (std::string(p.name()) == "parameter") {
          ctx.onlyAttributes(p, {"name", "type"});
          std::string pn = ctx.required(p, "name");
          if (!pn.empty()) {
            eparams.push_back(pn);
          }
        } else {
          ctx.error(p, std::string("unexpected <") + p.name() + "> in <" + tag + ">");
        }
      }
      if (name.empty() || event.empty() || target.empty()) {
        continue;
      }
      if (tag == "trigger") {
        b.addTrigger(name, event, target, eparams, ctx.at(c));
      } else {
        b.addNegativeTrigger(name, event, target, eparams, ctx.at(c));
      }
    } else if (tag == "precedes") {
      ctx.onlyAttributes(c, {"target"});
      const std::string target = ctx.required(c, "target");
      if (!name.empty() && !target.empty()) {
        b.addPrecedes(name, target, ctx.at(c));
      }
    } else {
      ctx.error(c, "unexpected <" + tag + "> in <goal>");
    }
  }
}

std::optional<GoalModel> parseOurGoals(Ctx& ctx, const pugi::xml_node& root) {
  const std::size_t start = ctx.diags.size();
  if (!ctx.withinLimit(root, "goal", "goals")) {
    return std::nullopt;
  }
  ctx.onlyAttributes(root, {"name", "root", "version"});
  GoalModelBuilder b(trim(root.attribute("name").value()));
  const std::string root_name = trim(root.attribute("root").value());
  if (!root_name.empty()) {
    b.setRoot(root_name, ctx.at(root));
  }
  bool any = false;
  for (const auto& c : root.children()) {
    if (c.type() != pugi::node_element) {
      continue;
    }
    const std::string tag = c.name();
    if (tag == "goal") {
      any = true;
      parseOurGoal(ctx, c, "", b, 1);
    } else if (tag != "description") {
      ctx.error(c, "unexpected <" + tag + "> in <goalModel>");
    }
  }
  if (!any) {
    ctx.error(root, "the goal model has no <goal>");
    return std::nullopt;
  }
  auto model = b.build(ctx.diags);
  if (ctx.diags.size() != start) {
    return std::nullopt;
  }
  return model;
}

// --- agentTool <GoalDiagram> ------------------------------------------------------------------

std::vector<std::string> childRefs(const pugi::xml_node& rel) {
  std::vector<std::string> out;
  for (const auto& c : rel.children("child")) {
    out.push_back(trim(c.text().get()));
  }
  return out;
}

std::optional<GoalModel> parseAgentToolGoals(Ctx& ctx, const pugi::xml_node& root) {
  const std::size_t start = ctx.diags.size();
  if (!ctx.withinLimit(root, "Goal", "goals") || !ctx.withinLimit(root, "child", "references")) {
    return std::nullopt;
  }
  GoalModelBuilder b(trim(root.attribute("name").value()));
  // Pass 1: ids -> names (ids are unique only within this file; references may point forward).
  std::map<std::string, std::string> name_of;
  for (const auto& g : root.children("Goal")) {
    const std::string id = ctx.required(g, "id");
    const std::string name = ctx.required(g, "name");
    if (id.empty() || name.empty()) {
      continue;
    }
    if (!name_of.emplace(id, name).second) {
      ctx.error(g, "goal id " + quoted(id) + " is used twice");
    }
  }
  auto lookup = [&](const pugi::xml_node& rel, const std::string& id) -> std::string {
    auto it = name_of.find(id);
    if (it == name_of.end()) {
      ctx.error(rel, std::string("<") + rel.name() + "> refers to unknown goal id " + quoted(id));
      return {};
    }
    return it->second;
  };
  // Pass 2: goals and relations.
  for (const auto& g : root.children("Goal")) {
    const std::string name = trim(g.attribute("name").value());
    if (name.empty() || trim(g.attribute("id").value()).empty()) {
      continue;
    }
    std::vector<std::string> params;
    std::vector<pugi::xml_node> declared;  // the <parameter> of each entry of params
    for (const auto& p : g.children("parameter")) {
      std::string pn = trim(p.attribute("name").value());
      if (pn.empty()) {
        ctx.error(p, "<parameter> of goal " + quoted(name) + " has no name");
      } else {
        params.push_back(pn);
        declared.push_back(p);
      }
    }
    const bool has_and = static_cast<bool>(g.child("and"));
    const bool has_or = static_cast<bool>(g.child("or"));
    if (has_and && has_or) {
      ctx.error(g, "goal " + quoted(name) + " has both <and> and <or> children");
    }
    b.addGoal(name, "", has_or ? Decomposition::kOr : Decomposition::kAnd, params, ctx.at(g), true,
              ctx.preference(g));
    for (std::size_t i = 0; i < params.size(); ++i) {
      b.setParameterType(name, params[i], trim(declared[i].attribute("type").value()),
                         ctx.at(declared[i]));
    }
    for (const auto& rel : g.children()) {
      if (rel.type() != pugi::node_element) {
        continue;
      }
      const std::string tag = rel.name();
      const bool is_trigger = tag == "triggers" || tag == "negative_triggers";
      if (tag != "and" && tag != "or" && tag != "precedes" && !is_trigger) {
        continue;  // parameters, layout
      }
      const auto refs = childRefs(rel);
      if (refs.empty()) {
        ctx.error(rel, "<" + tag + "> of goal " + quoted(name) + " has no <child>");
      }
      std::vector<std::string> eparams;
      for (const auto& p : rel.children("parameter")) {
        std::string pn = trim(p.attribute("name").value());
        if (!pn.empty()) {
          eparams.push_back(pn);
        }
      }
      const std::string event = trim(rel.attribute("name").value());
      if (is_trigger && event.empty()) {
        ctx.error(rel, "<" + tag + "> of goal " + quoted(name) + " has no event name");
      }
      for (const auto& ref : refs) {
        const std::string target = lookup(rel, ref);
        if (target.empty()) {
          continue;
        }
        if (tag == "and" || tag == "or") {
          b.addChild(name, target, ctx.at(rel));
        } else if (tag == "precedes") {
          b.addPrecedes(name, target, ctx.at(rel));
        } else if (!event.empty() && tag == "triggers") {
          b.addTrigger(name, event, target, eparams, ctx.at(rel));
        } else if (!event.empty()) {
          b.addNegativeTrigger(name, event, target, eparams, ctx.at(rel));
        }
      }
    }
  }
  if (name_of.empty() && ctx.diags.size() == start) {
    ctx.error(root, "the goal diagram has no <Goal>");
  }
  auto model = b.build(ctx.diags);
  if (ctx.diags.size() != start) {
    return std::nullopt;
  }
  return model;
}

// --- collbing <roleModel> ---------------------------------------------------------------------

std::optional<RoleModel> parseOurRoles(Ctx& ctx, const pugi::xml_node& root) {
  const std::size_t start = ctx.diags.size();
  if (!ctx.withinLimit(root, "role", "roles") ||
      !ctx.withinLimit(root, "capability", "capabilities") ||
      !ctx.withinLimit(root, "agent", "agent types")) {
    return std::nullopt;
  }
  ctx.onlyAttributes(root, {"name", "version"});
  RoleModelBuilder b(trim(root.attribute("name").value()));
  for (const auto& c : root.children()) {
    if (c.type() != pugi::node_element) {
      continue;
    }
    const std::string tag = c.name();
    if (tag == "description") {
      continue;
    }
    if (tag == "capability") {
      ctx.onlyAttributes(c, {"name"});
      b.addCapability(ctx.required(c, "name"), ctx.at(c));
      for (const auto& x : c.children()) {
        if (x.type() == pugi::node_element && std::string(x.name()) != "description") {
          ctx.error(x, std::string("unexpected <") + x.name() + "> in <capability>");
        }
      }
    } else if (tag == "role") {
      ctx.onlyAttributes(c, {"name", "extends"});
      const std::string name = ctx.required(c, "name");
      b.addRole(name, ctx.at(c));
      for (const auto& p : splitList(c.attribute("extends").value())) {
        b.addExtends(name, p, ctx.at(c));
      }
      for (const auto& x : c.children()) {
        if (x.type() != pugi::node_element) {
          continue;
        }
        const std::string xt = x.name();
        if (xt == "requires") {
          ctx.onlyAttributes(x, {"capability"});
          const std::string cap = ctx.required(x, "capability");
          if (!cap.empty()) {
            b.addRequires(name, cap, ctx.at(x));
          }
        } else if (xt == "achieves") {
          ctx.onlyAttributes(x, {"goal", "score"});
          const std::string goal = ctx.required(x, "goal");
          if (!goal.empty()) {
            b.addAchieves(name, goal, ctx.number(x, "score", 1.0), ctx.at(x));
          }
        } else if (xt != "description") {
          ctx.error(x, "unexpected <" + xt + "> in <role>");
        }
      }
    } else if (tag == "agent") {
      ctx.onlyAttributes(c, {"name", "extends"});
      const std::string name = ctx.required(c, "name");
      b.addAgent(name, ctx.at(c));
      for (const auto& p : splitList(c.attribute("extends").value())) {
        b.addAgentExtends(name, p, ctx.at(c));
      }
      for (const auto& x : c.children()) {
        if (x.type() != pugi::node_element) {
          continue;
        }
        const std::string xt = x.name();
        if (xt == "possesses") {
          ctx.onlyAttributes(x, {"capability", "score"});
          const std::string cap = ctx.required(x, "capability");
          if (!cap.empty()) {
            b.addPossesses(name, cap, ctx.number(x, "score", 1.0), ctx.at(x));
          }
        } else if (xt != "description") {
          ctx.error(x, "unexpected <" + xt + "> in <agent>");
        }
      }
    } else {
      ctx.error(c, "unexpected <" + tag + "> in <roleModel>");
    }
  }
  auto model = b.build(ctx.diags);
  if (ctx.diags.size() != start) {
    return std::nullopt;
  }
  return model;
}

// --- agentTool <RoleDiagram> ------------------------------------------------------------------

std::optional<RoleModel> parseAgentToolRoles(Ctx& ctx, const pugi::xml_node& root) {
  const std::size_t start = ctx.diags.size();
  if (!ctx.withinLimit(root, "Role", "roles") ||
      !ctx.withinLimit(root, "Capability", "capabilities") ||
      !ctx.withinLimit(root, "child", "references")) {
    return std::nullopt;
  }
  RoleModelBuilder b(trim(root.attribute("name").value()));
  std::map<std::string, std::string> caps, goals, roles;  // file-scoped id -> name
  std::set<std::string> ids;
  // Pass 1, in document order: file-scoped ids of capabilities, goal stubs and roles.
  for (const auto& n : root.children()) {
    if (n.type() != pugi::node_element) {
      continue;
    }
    const std::string tag = n.name();
    std::map<std::string, std::string>* into = tag == "Capability" ? &caps
                                               : tag == "Goal"     ? &goals
                                               : tag == "Role"     ? &roles
                                                                   : nullptr;
    if (!into) {
      continue;  // Actor, layout
    }
    const std::string id = ctx.required(n, "id");
    const std::string name = ctx.required(n, "name");
    if (id.empty() || name.empty()) {
      continue;
    }
    if (!ids.insert(id).second) {
      ctx.error(n, "id " + quoted(id) + " is used twice");
      continue;
    }
    (*into)[id] = name;
    if (tag == "Capability") {
      b.addCapability(name, ctx.at(n));
    } else if (tag == "Goal") {
      b.addGoalName(name, ctx.at(n));
    } else {
      b.addRole(name, ctx.at(n));
    }
  }
  // Pass 2: role relations (references may point forward).
  for (const auto& r : root.children("Role")) {
    auto rit = roles.find(trim(r.attribute("id").value()));
    if (rit == roles.end()) {
      continue;
    }
    const std::string& role = rit->second;
    for (const auto& rel : r.children()) {
      if (rel.type() != pugi::node_element) {
        continue;
      }
      const std::string tag = rel.name();
      const std::map<std::string, std::string>* table = nullptr;
      const char* what = "";
      if (tag == "achieves") {
        table = &goals;
        what = "goal";
      } else if (tag == "requires") {
        table = &caps;
        what = "capability";
      } else if (tag == "inherits") {  // not observed in public files; best guess
        table = &roles;
        what = "role";
      } else {
        continue;  // protocol, layout
      }
      const auto refs = childRefs(rel);
      if (refs.empty()) {
        ctx.error(rel, "<" + tag + "> of role " + quoted(role) + " has no <child>");
      }
      for (const auto& ref : refs) {
        auto it = table->find(ref);
        if (it == table->end()) {
          ctx.error(rel, "<" + tag + "> of role " + quoted(role) + " refers to unknown " + what +
                             " id " + quoted(ref));
          continue;
        }
        if (tag == "achieves") {
          b.addAchieves(role, it->second, ctx.number(rel, "score", 1.0), ctx.at(rel));
        } else if (tag == "requires") {
          b.addRequires(role, it->second, ctx.at(rel));
        } else {
          b.addExtends(role, it->second, ctx.at(rel));
        }
      }
    }
  }
  auto model = b.build(ctx.diags);
  if (ctx.diags.size() != start) {
    return std::nullopt;
  }
  return model;
}

ModelFormat formatOf(const pugi::xml_node& root) {
  const std::string tag = root.name();
  if (tag == "goalModel") {
    return ModelFormat::kGoalModel;
  }
  if (tag == "roleModel") {
    return ModelFormat::kRoleModel;
  }
  if (tag == "GoalDiagram") {
    return ModelFormat::kAgentToolGoals;
  }
  if (tag == "RoleDiagram") {
    return ModelFormat::kAgentToolRoles;
  }
  return ModelFormat::kUnknown;
}

}  // namespace

std::string_view toString(ModelFormat format) {
  switch (format) {
    case ModelFormat::kGoalModel:
      return "goal model";
    case ModelFormat::kRoleModel:
      return "role model";
    case ModelFormat::kAgentToolGoals:
      return "agentTool goal diagram";
    case ModelFormat::kAgentToolRoles:
      return "agentTool role diagram";
    case ModelFormat::kUnknown:
      break;
  }
  return "unknown";
}

ModelFormat detectFormat(std::string_view xml_text) {
  pugi::xml_document doc;
  if (!doc.load_buffer(xml_text.data(), xml_text.size())) {
    return ModelFormat::kUnknown;
  }
  return formatOf(rootElement(doc));
}

std::optional<std::string> readTextFile(const std::filesystem::path& path,
                                        core::Diagnostics& diags) {
  return configio::readTextFile(path, diags);
}

std::optional<GoalModel> parseGoalModel(std::string_view text, const std::string& file,
                                        core::Diagnostics& diags) {
  pugi::xml_document doc;
  if (!parseXml(text, file, diags, doc)) {
    return std::nullopt;
  }
  Ctx ctx{text, file, diags};
  const pugi::xml_node root = rootElement(doc);
  switch (formatOf(root)) {
    case ModelFormat::kGoalModel:
      return parseOurGoals(ctx, root);
    case ModelFormat::kAgentToolGoals:
      return parseAgentToolGoals(ctx, root);
    case ModelFormat::kRoleModel:
    case ModelFormat::kAgentToolRoles:
      ctx.error(root, std::string("<") + root.name() +
                          "> is a role model, but a goal model (<goalModel> or <GoalDiagram>) "
                          "was expected");
      return std::nullopt;
    case ModelFormat::kUnknown:
      break;
  }
  if (!root) {
    diags.add(file, 0, "no XML element");
  } else {
    ctx.error(root, std::string("unknown root element <") + root.name() +
                        ">; expected <goalModel> or <GoalDiagram>");
  }
  return std::nullopt;
}

std::optional<GoalModel> loadGoalModel(const std::filesystem::path& path,
                                       core::Diagnostics& diags) {
  auto text = readTextFile(path, diags);
  if (!text) {
    return std::nullopt;
  }
  return parseGoalModel(*text, path.string(), diags);
}

std::optional<RoleModel> parseRoleModel(std::string_view text, const std::string& file,
                                        core::Diagnostics& diags) {
  pugi::xml_document doc;
  if (!parseXml(text, file, diags, doc)) {
    return std::nullopt;
  }
  Ctx ctx{text, file, diags};
  const pugi::xml_node root = rootElement(doc);
  switch (formatOf(root)) {
    case ModelFormat::kRoleModel:
      return parseOurRoles(ctx, root);
    case ModelFormat::kAgentToolRoles:
      return parseAgentToolRoles(ctx, root);
    case ModelFormat::kGoalModel:
    case ModelFormat::kAgentToolGoals:
      ctx.error(root, std::string("<") + root.name() +
                          "> is a goal model, but a role model (<roleModel> or <RoleDiagram>) "
                          "was expected");
      return std::nullopt;
    case ModelFormat::kUnknown:
      break;
  }
  if (!root) {
    diags.add(file, 0, "no XML element");
  } else {
    ctx.error(root, std::string("unknown root element <") + root.name() +
                        ">; expected <roleModel> or <RoleDiagram>");
  }
  return std::nullopt;
}

std::optional<RoleModel> loadRoleModel(const std::filesystem::path& path,
                                       core::Diagnostics& diags) {
  auto text = readTextFile(path, diags);
  if (!text) {
    return std::nullopt;
  }
  return parseRoleModel(*text, path.string(), diags);
}

}  // namespace collbing::org
