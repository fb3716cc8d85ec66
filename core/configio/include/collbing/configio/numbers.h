// Locale-independent number parsing and formatting (std::from_chars / std::to_chars): a
// configuration reads the same under every locale, and a number written is read back exactly.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace collbing::configio {

/// All of `text` (spaces and tabs around it and one leading '+' allowed) as a finite decimal
/// number; nullopt for anything else (empty text, trailing characters, inf, nan, hex).
std::optional<double> parseReal(std::string_view text);

/// True when `text` is a decimal number that parseReal refuses only for its value: inf, nan, or
/// beyond the range of double (1e400). For "is not a finite number" messages.
bool isNonFiniteReal(std::string_view text);

/// All of `text` as a decimal integer (no blanks, no '+'); nullopt when it is not one or is out
/// of range.
std::optional<std::int64_t> parseInteger(std::string_view text);
std::optional<std::uint64_t> parseUnsigned(std::string_view text);

/// `v` as printf's "%g" would print it in the C locale (6 significant digits): for messages.
std::string formatNumber(double v);

/// The shortest decimal text that parseReal reads back as exactly `v`: for values written
/// into files and task parameters.
std::string formatExact(double v);

}  // namespace collbing::configio
