#pragma once
// Numbers that leave the program are exact: shortest round-trip text (the bytes std::to_chars
// writes, at half its cost), and parsing that is correctly rounded (fast path, else from_chars).
#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kin/decimal_field.hpp"

namespace kin {

// Appends the shortest text that reads back to the same double ("inf", "-inf" too; every NaN
// is "nan", whatever its sign bit).
void append_number(std::string& out, double v);
// The same text written at out, returning its end: up to 32 bytes are written there (the text,
// at most 25 characters, then scratch), for writers that lay out many numbers in one buffer.
char* write_number(char* out, double v);
void append_number(std::string& out, std::int64_t v);
std::string format_number(double v);

// Parses the whole of [first, last) as a decimal number into v; false on anything else (a
// leading '+' is accepted, as LAMMPS and strtod do). Exact: a short decimal (a mantissa
// below 2^53 and a small exponent, what "%g" and most dumps hold) is converted with
// one correctly rounded IEEE operation (Clinger's fast path); anything else goes through
// std::from_chars, so the result is always the correctly rounded double.
bool parse_real(const char* first, const char* last, double& v);

// parse_real_field(p, last, v) and parse_int_field(p, last, v), the one-pass parses of a
// field in a row: kin/decimal_field.hpp.

// Whole-token parses: nullopt unless every character of s is consumed.
std::optional<double> parse_double(std::string_view s);
std::optional<std::int64_t> parse_int(std::string_view s);

// "a,b,c": items, or numbers in shortest round-trip form, with a separator between them.
std::string join(const std::vector<std::string>& items, char separator = ',');
std::string join(const std::vector<double>& numbers, char separator = ',');

// A number as a message says it: six significant digits (%g), not the exact round-trip form.
std::string readable(double v);

}  // namespace kin
