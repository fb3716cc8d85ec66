// The viewer's page (apps/web/), compiled into the program by apps/embed_assets.cmake.
#pragma once

#include <cstddef>

namespace collbing::app {

struct WebAsset {
  const char* name;          ///< File name, e.g. "viewer.js": served as "/viewer.js".
  const char* content_type;  ///< MIME type with charset.
  const unsigned char* data;
  std::size_t size;
};

extern const WebAsset kWebAssets[];
extern const std::size_t kWebAssetCount;

}  // namespace collbing::app
