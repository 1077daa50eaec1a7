#pragma once
// Numbers that leave the program are exact: shortest round-trip text (std::to_chars), and
// parsing through std::from_chars only.
#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace kin {

// Appends the shortest text that reads back to the same double ("nan", "inf", "-inf" too).
void append_number(std::string& out, double v);
void append_number(std::string& out, std::int64_t v);
std::string format_number(double v);

// Whole-token parses: nullopt unless every character of s is consumed.
std::optional<double> parse_double(std::string_view s);
std::optional<std::int64_t> parse_int(std::string_view s);

}  // namespace kin
