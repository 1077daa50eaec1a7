#pragma once
// Numbers that leave the program are exact: shortest round-trip text (the bytes std::to_chars
// writes, at half its cost), and parsing that is correctly rounded (fast path, else from_chars).
#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kin {

// Appends the shortest text that reads back to the same double ("inf", "-inf" too; every NaN
// is "nan", whatever its sign bit).
void append_number(std::string& out, double v);
void append_number(std::string& out, std::int64_t v);
std::string format_number(double v);

// Parses the whole of [first, last) as a decimal number into v; false on anything else (a
// leading '+' is accepted, as LAMMPS and strtod do). Exact: a short decimal (a mantissa
// below 2^53 and a small exponent, what "%g" and most dumps hold) is converted with
// one correctly rounded IEEE operation (Clinger's fast path); anything else goes through
// std::from_chars, so the result is always the correctly rounded double.
bool parse_real(const char* first, const char* last, double& v);

// Parses the whitespace-delimited field that starts at p (no leading blanks) and ends at a
// space, a tab or last, in one pass; returns the end of the field, or nullptr when the field
// is not a number. Same result as parse_real on the field.
const char* parse_real_field(const char* p, const char* last, double& v);
const char* parse_int_field(const char* p, const char* last, std::int64_t& v);

// Whole-token parses: nullopt unless every character of s is consumed.
std::optional<double> parse_double(std::string_view s);
std::optional<std::int64_t> parse_int(std::string_view s);

// "a,b,c": items, or numbers in shortest round-trip form, with a separator between them.
std::string join(const std::vector<std::string>& items, char separator = ',');
std::string join(const std::vector<double>& numbers, char separator = ',');

// A number as a message says it: six significant digits (%g), not the exact round-trip form.
std::string readable(double v);

}  // namespace kin
