# collbing_base: the vocabulary every collbing library shares (Vec2, Turn, Rng, Diagnostics,
# the FNV-1a hash, the named list the registries keep). Header-only, standard library only:
# DEMiR-CF (core), physics and render depend on it, and physics and render need nothing else
# of core.
add_library(collbing_base INTERFACE)
add_library(collbing::base ALIAS collbing_base)
set_target_properties(collbing_base PROPERTIES EXPORT_NAME base)
target_include_directories(collbing_base INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(collbing_base INTERFACE cxx_std_20)
