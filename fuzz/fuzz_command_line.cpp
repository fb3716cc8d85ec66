// Fuzzes the command-line value parsers: --fail NAME@TURN[-TURN] and the checks of --seed,
// --loss, --range and --max-turns. Every input is accepted or refused with a message.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "collbing/app/simulation.h"
#include "option_values.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace collbing::app;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  const auto failure = parseFailure(text, &error);
  if (failure.has_value() == !error.empty()) {
    __builtin_trap();  // a message exactly when refused
  }
  if (failure && failure->recover && *failure->recover <= failure->turn) {
    __builtin_trap();
  }
  for (auto check : {checkSeedOption, checkLossOption, checkRangeOption, checkMaxTurnsOption}) {
    (void)check(text);
  }
  if (const auto loss = parseRealIn(text, 0.0, 1.0, nullptr);
      loss && !(*loss >= 0.0 && *loss <= 1.0)) {
    __builtin_trap();
  }
  return 0;
}
