#pragma once
// The text forms of settings that the tools take as option values and a library user (the
// Python module) as strings: comma-separated lists, column lists, and lists of positive numbers
// with FIRST:LAST:STEP ranges ("2:40:1", REV widths). One parser, so that a setting given in
// either place means the same and a table records the same text. Errors are kin::UsageError
// with the message a tool prints after its option's name.
#include <string>
#include <vector>

namespace kin {

// "a,b,,c": the items, empty ones left out.
std::vector<std::string> split_list(const std::string& text);
// The items, at least one, none empty, none twice: "names no column", "'x,' has an empty
// name", "names 'x' twice".
std::vector<std::string> column_list(const std::string& text);
// Positive finite numbers; an item FIRST:LAST:STEP expands to FIRST, FIRST + STEP, ... up to
// LAST (inclusive, to round-off), at most 10^5 values an item.
std::vector<double> parse_positive_numbers(const std::string& text);

}  // namespace kin
