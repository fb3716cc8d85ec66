#include "collbing/capabilities/agents_config.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

#include "collbing/capabilities/registry.h"
#include "collbing/configio/files.h"
#include "collbing/configio/text.h"
#include "collbing/configio/xml_reader.h"
#include "collbing/physics/grid_index.h"

namespace collbing::caps {
namespace {

using configio::Bounds;
using configio::XmlReader;

constexpr core::Turn kMaxTurns = 1'000'000;
/// Agents in one file (as many as `collbing scenario --robots` writes).
constexpr std::size_t kMaxAgents = 100000;
/// Agent types in one file (each is compared with the ones before it).
constexpr std::size_t kMaxAgentTypes = 1000;
/// Sensor reaches, m: rays longer than this cost Box2D's float ray casts their precision.
constexpr double kMaxSensorRange = 100.0;
constexpr double kMaxReach = 10.0;  ///< blob-finder tolerance, prod reach, noise

namespace limits = physics::limits;

/// `unknown capability 'X' (known: ...)` unless `registry` has `name`.
bool checkCapability(XmlReader& r, const pugi::xml_node& node, const CapabilityRegistry& registry,
                     const std::string& name) {
  if (registry.find(name) != nullptr) {
    return true;
  }
  r.error(node, "unknown capability '" + name + "' (known: " + registry.namesText(", ") + ")");
  return false;
}

/// <agentType name="NAME" capabilities="A B ..."/>.
std::optional<AgentType> readAgentType(XmlReader& r, const pugi::xml_node& node,
                                       const CapabilityRegistry& registry) {
  r.onlyAttributes(node, {"name", "capabilities"});
  AgentType t;
  t.line = r.line(node);
  const std::optional<std::string> name = r.text(node, "name");
  const std::optional<std::string> list = r.text(node, "capabilities");
  bool ok = name && list;
  if (list) {
    for (const std::string& cap : configio::splitList(*list)) {
      if (!checkCapability(r, node, registry, cap)) {
        ok = false;
      } else if (std::any_of(t.capabilities.begin(), t.capabilities.end(),
                             [&](const CapabilityScore& c) { return c.name == cap; })) {
        r.error(node, "capability '" + cap + "' listed twice");
        ok = false;
      } else {
        t.capabilities.push_back({cap, 1.0});
      }
    }
  }
  for (const pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_element) {
      r.error(child, "unknown element inside <agentType> (its capabilities are an attribute)");
      ok = false;
    }
  }
  if (!ok) {
    return std::nullopt;
  }
  t.name = *name;
  return t;
}

/// The agent types an <agent> may name: the file's, then the defaults it does not redeclare.
struct TypeTable {
  const std::vector<AgentType>& declared;
  std::span<const AgentType> defaults;

  const AgentType* find(std::string_view name) const {
    for (const AgentType& t : declared) {
      if (t.name == name) {
        return &t;
      }
    }
    for (const AgentType& t : defaults) {
      if (t.name == name) {
        return &t;
      }
    }
    return nullptr;
  }
  std::string namesText() const {
    std::vector<std::string_view> names;
    for (const AgentType& t : declared) {
      names.push_back(t.name);
    }
    for (const AgentType& t : defaults) {
      if (std::find(names.begin(), names.end(), t.name) == names.end()) {
        names.push_back(t.name);
      }
    }
    std::string out;
    for (const std::string_view n : names) {
      out += out.empty() ? "" : ", ";
      out += n;
    }
    return out.empty() ? std::string("none") : out;
  }
};

void readTiming(XmlReader& r, const pugi::xml_node& node, core::TimingConfig& t) {
  r.onlyAttributes(node, {"auctionTimeout", "bidTimeout", "confirmTimeout", "achievedTaskCycle",
                          "execMsgCycle", "commsTimeout", "achievedRelay"});
  t.auction_timeout = r.integer(node, "auctionTimeout", t.auction_timeout, 1, kMaxTurns);
  t.bid_timeout = r.integer(node, "bidTimeout", t.bid_timeout, 1, kMaxTurns);
  t.confirm_timeout = r.integer(node, "confirmTimeout", t.confirm_timeout, 1, kMaxTurns);
  t.achieved_task_cycle = r.integer(node, "achievedTaskCycle", t.achieved_task_cycle, 1, kMaxTurns);
  t.exec_msg_cycle = r.integer(node, "execMsgCycle", t.exec_msg_cycle, 1, kMaxTurns);
  t.comms_timeout = r.integer(node, "commsTimeout", t.comms_timeout, 1, kMaxTurns);
  if (const pugi::xml_attribute relay = node.attribute("achievedRelay")) {
    const std::string_view value = relay.value();
    if (value == core::nameOf(core::AchievedRelay::kEach)) {
      t.achieved_relay = core::AchievedRelay::kEach;
    } else if (value == core::nameOf(core::AchievedRelay::kBatched)) {
      t.achieved_relay = core::AchievedRelay::kBatched;
    } else {
      r.error(node, "attribute 'achievedRelay' = \"" + std::string(value) +
                        "\" is not a relay (known: each, batched)");
    }
  }
  for (const std::string& problem : core::validate(t)) {
    r.error(node, problem);
  }
}

void readRadio(XmlReader& r, const pugi::xml_node& node, RadioSettings& s) {
  r.onlyAttributes(node, {"range", "loss"});
  s.range = r.real(node, "range", s.range, Bounds::in(0.0, kMaxRadioRange));
  s.loss = r.real(node, "loss", s.loss, Bounds::unit());
}

void readSensors(XmlReader& r, const pugi::xml_node& node, SensorSettings& s) {
  r.onlyAttributes(node, {"sonarRays", "sonarRange", "blobFinderRange", "blobFinderTolerance",
                          "prodReach", "locationNoise", "headingNoise"});
  s.sonar_rays = static_cast<int>(r.integer(node, "sonarRays", s.sonar_rays, 1, 360));
  const Bounds range = Bounds::positiveUpTo(kMaxSensorRange);
  const Bounds reach = Bounds::in(0.0, kMaxReach);
  s.sonar_range = r.real(node, "sonarRange", s.sonar_range, range);
  s.blob_range = r.real(node, "blobFinderRange", s.blob_range, range);
  s.blob_tolerance =
      r.real(node, "blobFinderTolerance", s.blob_tolerance, Bounds::positiveUpTo(kMaxReach));
  s.prod_reach = r.real(node, "prodReach", s.prod_reach, reach);
  s.location_noise = r.real(node, "locationNoise", s.location_noise, reach);
  s.heading_noise = r.real(node, "headingNoise", s.heading_noise, reach);
}

std::optional<AgentDef> readAgent(XmlReader& r, const pugi::xml_node& node,
                                  const CapabilityRegistry& registry, const TypeTable& types) {
  r.onlyAttributes(node, {"name", "type", "x", "y", "heading"});
  AgentDef a;
  a.line = r.line(node);
  const std::optional<std::string> name = r.text(node, "name");
  const std::optional<std::string> type_name = r.text(node, "type");
  const AgentType* type = nullptr;
  if (type_name) {
    type = types.find(*type_name);
    if (type == nullptr) {
      r.error(node, "unknown agent type '" + *type_name + "' (known: " + types.namesText() + ")");
    }
  }
  const Bounds coordinate = Bounds::symmetric(limits::kMaxCoordinate);
  const std::optional<double> x = r.real(node, "x", coordinate);
  const std::optional<double> y = r.real(node, "y", coordinate);
  a.heading = r.real(node, "heading", 0.0, Bounds::symmetric(limits::kMaxAngle));
  if (type != nullptr) {
    a.capabilities = type->capabilities;
  }
  bool ok = name && type != nullptr && x && y;
  for (const pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) {
      continue;
    }
    if (std::string_view(child.name()) != "capability") {
      r.error(child, "unknown element inside <agent> (expected <capability>)");
      ok = false;
      continue;
    }
    r.onlyAttributes(child, {"name", "score"});
    const std::optional<std::string> cap = r.text(child, "name");
    const std::optional<double> score = [&]() -> std::optional<double> {
      if (!child.attribute("score")) {
        return 1.0;
      }
      return r.real(child, "score", Bounds::unit());
    }();
    if (!cap || !score) {
      ok = false;
      continue;
    }
    if (!checkCapability(r, child, registry, *cap)) {
      ok = false;
      continue;
    }
    auto it = std::find_if(a.capabilities.begin(), a.capabilities.end(),
                           [&](const CapabilityScore& c) { return c.name == *cap; });
    if (it != a.capabilities.end()) {
      it->score = *score;
    } else {
      a.capabilities.push_back({*cap, *score});
    }
  }
  if (!ok) {
    return std::nullopt;
  }
  a.name = *name;
  a.type = type->name;
  a.position = {*x, *y};
  return a;
}

}  // namespace

bool AgentDef::has(std::string_view capability) const {
  return score(capability).has_value();
}

std::optional<double> AgentDef::score(std::string_view capability) const {
  for (const CapabilityScore& c : capabilities) {
    if (c.name == capability) {
      return c.score;
    }
  }
  return std::nullopt;
}

AgentsLoad parseAgents(std::string_view xml, std::string_view filename,
                       const CapabilityRegistry& capabilities,
                       std::span<const AgentType> default_types) {
  AgentsLoad out;
  XmlReader r(xml, filename, out.diagnostics);
  pugi::xml_document doc;
  if (!r.load(doc)) {
    return out;
  }
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "agents") {
    r.error(root, "the root element must be <agents>");
    return out;
  }
  r.onlyAttributes(root, {});
  AgentsConfig config;
  // The types first: an <agent> may name one declared further down.
  for (const pugi::xml_node child : root.children("agentType")) {
    if (config.types.size() == kMaxAgentTypes) {
      r.error(child, "more than " + std::to_string(kMaxAgentTypes) + " agent types");
      break;
    }
    std::optional<AgentType> type = readAgentType(r, child, capabilities);
    if (!type) {
      continue;
    }
    const auto first = std::find_if(config.types.begin(), config.types.end(),
                                    [&](const AgentType& t) { return t.name == type->name; });
    if (first != config.types.end()) {
      r.error(child, "agent type '" + type->name + "' declared twice (first at line " +
                         std::to_string(first->line) + ")");
      continue;
    }
    config.types.push_back(std::move(*type));
  }
  const TypeTable types{config.types, default_types};
  std::map<std::string, int> names;  // name -> line of first use
  bool seen_timing = false;
  for (const pugi::xml_node child : root.children()) {
    if (child.type() != pugi::node_element) {
      continue;
    }
    const std::string_view name = child.name();
    if (name == "agentType") {
      continue;  // read above
    }
    if (name == "timing") {
      if (seen_timing) {
        r.error(child, "duplicate element");
      }
      seen_timing = true;
      readTiming(r, child, config.timing);
    } else if (name == "communication") {
      readRadio(r, child, config.radio);
    } else if (name == "sensors") {
      readSensors(r, child, config.sensors);
    } else if (name == "allocator") {
      AllocatorSettings a;
      a.line = r.line(child);
      if (const auto n = r.text(child, "name")) {
        a.name = *n;
        for (const pugi::xml_attribute attr : child.attributes()) {
          if (std::string_view(attr.name()) != "name") {
            a.values[attr.name()] = attr.value();
          }
        }
        const bool twice =
            std::any_of(config.allocators.begin(), config.allocators.end(),
                        [&](const AllocatorSettings& o) { return o.name == a.name; });
        if (twice) {
          r.error(child, "allocator '" + a.name + "' has settings twice");
        } else {
          config.allocators.push_back(std::move(a));
        }
      }
    } else if (name == "agent") {
      if (config.agents.size() == kMaxAgents) {
        r.error(child, "more than " + std::to_string(kMaxAgents) + " agents");
        break;
      }
      std::optional<AgentDef> agent = readAgent(r, child, capabilities, types);
      if (!agent) {
        continue;
      }
      const auto [it, inserted] = names.emplace(agent->name, agent->line);
      if (!inserted) {
        r.error(child, "duplicate agent name '" + agent->name + "' (first used at line " +
                           std::to_string(it->second) + ")");
        continue;
      }
      config.agents.push_back(std::move(*agent));
    } else {
      r.error(child, "unknown element");
    }
  }
  if (config.agents.empty() && out.diagnostics.ok()) {
    r.error(root, "no <agent> element");
  }
  if (out.diagnostics.ok()) {
    out.agents = std::move(config);
  }
  return out;
}

AgentsLoad loadAgents(const std::string& path, const CapabilityRegistry& capabilities,
                      std::span<const AgentType> default_types) {
  AgentsLoad out;
  const std::optional<std::string> text =
      configio::readTextFile(path, out.diagnostics, "agents file");
  if (!text) {
    return out;
  }
  return parseAgents(*text, path, capabilities, default_types);
}

core::Diagnostics checkAgainstEnvironment(const AgentsConfig& agents,
                                          const physics::EnvironmentDef& env,
                                          std::string_view filename) {
  core::Diagnostics d;
  const double radius = env.robots.radius;
  const std::string file(filename);
  // Binned by bounding boxes, so each robot is compared with the blocks and robots near it.
  const double cell = std::max({2.0 * radius, env.block_settings.size, 1e-3});
  physics::GridIndex blocks(cell);
  for (std::size_t k = 0; k < env.blocks.size(); ++k) {
    const physics::BlockDef& b = env.blocks[k];
    blocks.add(physics::GridIndex::around({b.position, env.block_settings.size, b.angle}),
               static_cast<std::uint32_t>(k));
  }
  physics::GridIndex earlier(cell);  // the agents before the one checked
  std::vector<std::uint32_t> near;
  for (std::size_t i = 0; i < agents.agents.size(); ++i) {
    const AgentDef& a = agents.agents[i];
    const core::Vec2 p = a.position;
    if (p.x - radius < 0.0 || p.y - radius < 0.0 || p.x + radius > env.arena_width ||
        p.y + radius > env.arena_height) {
      d.add(file, a.line, "<agent>: '" + a.name + "' starts outside the arena");
    }
    const physics::Rect disc = physics::GridIndex::around(p, radius);
    blocks.near(disc, near);
    for (const std::uint32_t k : near) {
      const physics::BlockDef& b = env.blocks[k];
      const physics::Square sq{b.position, env.block_settings.size, b.angle};
      if (physics::distanceToSquare(p, sq) < radius) {
        d.add(file, a.line,
              "<agent>: '" + a.name + "' starts on a block " + std::string(env.kindName(b.kind)) +
                  " at (" + configio::formatNumber(b.position.x) + ", " +
                  configio::formatNumber(b.position.y) + ")");
      }
    }
    earlier.near(disc, near);
    for (const std::uint32_t j : near) {
      const AgentDef& o = agents.agents[j];
      if (physics::dist(p, o.position) < 2.0 * radius) {
        d.add(file, a.line, "<agent>: '" + a.name + "' starts on '" + o.name + "'");
      }
    }
    earlier.add(disc, static_cast<std::uint32_t>(i));
  }
  return d;
}

}  // namespace collbing::caps
