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

// Parses the whole of [first, last) as a decimal number into v; false on anything else (a
// leading '+' is accepted, as LAMMPS and strtod do). Exact: a short decimal (at most 15
// significant digits and a small exponent, what "%g" and most dumps hold) is converted with
// one correctly rounded IEEE operation (Clinger's fast path); anything else goes through
// std::from_chars, so the result is always the correctly rounded double.
bool parse_real(const char* first, const char* last, double& v);

// Whole-token parses: nullopt unless every character of s is consumed.
std::optional<double> parse_double(std::string_view s);
std::optional<std::int64_t> parse_int(std::string_view s);

}  // namespace kin
