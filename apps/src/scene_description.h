// An application's Appearance as the renderer takes it (render::SceneDescription): the frames of
// `collbing run --frames`, frame_bench and the render tests draw the legend from this one source.
// Needs collbing::render.
#pragma once

#include <cstdint>

#include "application.h"
#include "collbing/render/scene.h"

namespace collbing::app {

inline render::Colour colourOf(std::uint32_t rgb) {
  return {static_cast<std::uint8_t>(rgb >> 16), static_cast<std::uint8_t>(rgb >> 8),
          static_cast<std::uint8_t>(rgb)};
}

/// The legend of `appearance`: its kinds, agent types, progress word and cell word.
inline render::SceneDescription describe(const detail::Application::Appearance& appearance) {
  render::SceneDescription d;
  for (const auto& k : appearance.kinds) {
    d.kinds.push_back({k.name, k.letter, colourOf(k.rgb)});
  }
  for (const auto& t : appearance.agent_types) {
    d.agent_types.push_back({t.legend, colourOf(t.rgb)});
  }
  d.progress = appearance.progress;
  d.cell = appearance.cell;
  return d;
}

/// The legend of the application called `name` (ApplicationRegistry; e.g. "construction").
inline render::SceneDescription describeApplication(std::string_view name) {
  return describe(detail::makeApplication(name)->appearance());
}

}  // namespace collbing::app
