// The command line's numeric values are checked on their text (apps/src/option_values.h).
#include <doctest/doctest.h>

#include <string>

#include "option_values.h"

using namespace collbing::app;

TEST_CASE("a seed is decimal digits up to 2^64 - 1, so -1 is refused rather than wrapped") {
  std::string error;
  CHECK(parseSeedValue("0", &error) == 0u);
  CHECK(parseSeedValue("18446744073709551615", &error) == 18446744073709551615u);
  for (const char* bad : {"-1", "+1", "18446744073709551616", "1e3", " 7", "7 ", "", "0x10"}) {
    CAPTURE(bad);
    error.clear();
    CHECK_FALSE(parseSeedValue(bad, &error).has_value());
    CHECK(error ==
          "'" + std::string(bad) + "' is not a seed (a whole number in [0, 18446744073709551615])");
  }
  CHECK(checkSeedOption("-1") ==
        "'-1' is not a seed (a whole number in [0, 18446744073709551615])");
  CHECK(checkSeedOption("42").empty());
}

TEST_CASE("loss and range must be finite numbers within their intervals") {
  CHECK(checkLossOption("0.25").empty());
  CHECK(checkLossOption("1").empty());
  CHECK(checkLossOption("nan") == "'nan' is not a number in [0, 1]");
  CHECK(checkLossOption("inf") == "'inf' is not a number in [0, 1]");
  CHECK(checkLossOption("1.0000001") == "'1.0000001' is not a number in [0, 1]");
  CHECK(checkLossOption("-0.1") == "'-0.1' is not a number in [0, 1]");
  CHECK(checkRangeOption("0").empty());
  CHECK(checkRangeOption("1e6").empty());
  CHECK(checkRangeOption("1e308") == "'1e308' is not a number in [0, 1e+06]");
  CHECK(checkRangeOption("nan") == "'nan' is not a number in [0, 1e+06]");
  CHECK(parseRealIn("-0", 0.0, 1.0, nullptr) == 0.0);
}

TEST_CASE("a turn limit is a whole number from 1 to 10^8") {
  CHECK(checkMaxTurnsOption("1").empty());
  CHECK(checkMaxTurnsOption("100000000").empty());
  CHECK(checkMaxTurnsOption("0") == "'0' is not a whole number in [1, 100000000]");
  CHECK(checkMaxTurnsOption("100000001") == "'100000001' is not a whole number in [1, 100000000]");
  CHECK(checkMaxTurnsOption("1e3") == "'1e3' is not a whole number in [1, 100000000]");
  CHECK(checkMaxTurnsOption("99999999999999999999") ==
        "'99999999999999999999' is not a whole number in [1, 100000000]");
}

TEST_CASE("a long or unprintable bad value is cut and masked in the message") {
  const std::string bad = std::string(50, '9') + "\n";
  CHECK(checkSeedOption(bad) == "'" + std::string(40, '9') +
                                    "...' is not a seed (a whole number in [0, "
                                    "18446744073709551615])");
  CHECK(checkLossOption(std::string("0\x01", 2)) == "'0?' is not a number in [0, 1]");
}
