# Per-target defaults shared by every collbing target: language level, warnings,
# determinism flags and optional sanitizers. Nothing here is set globally.

option(COLLBING_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(COLLBING_SANITIZE "" CACHE STRING
    "Comma-separated sanitizers for every collbing target, e.g. address,undefined")

function(collbing_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    # -ffp-contract=off: GCC contracts a*b+c into FMA by default, which would make
    # trajectories depend on -march. Golden completion times need the same bits everywhere.
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                             -Wnon-virtual-dtor -ffp-contract=off)
    if(COLLBING_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
    if(COLLBING_SANITIZE)
      target_compile_options(${target} PUBLIC -fsanitize=${COLLBING_SANITIZE}
                                              -fno-omit-frame-pointer -fno-sanitize-recover=all)
      target_link_options(${target} PUBLIC -fsanitize=${COLLBING_SANITIZE})
    endif()
    if(COLLBING_BUILD_FUZZERS)
      # Coverage for libFuzzer in every library a fuzz target links; the targets themselves
      # link the fuzzer's main (fuzz/CMakeLists.txt).
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                               -fno-omit-frame-pointer -fno-sanitize-recover=all)
      target_link_options(${target} PUBLIC -fsanitize=address,undefined)
    endif()
  endif()
endfunction()
