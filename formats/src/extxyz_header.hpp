#pragma once
// The comment line of an extended XYZ frame: key=value pairs, values bare or in double quotes
// (backslash escapes), bare keys meaning "T", as ASE and OVITO write them.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace kin::formats {

using KeyValues = std::vector<std::pair<std::string, std::string>>;

// Parses the comment line; nullopt (with a reason in *error) on an unterminated quote.
std::optional<KeyValues> parse_key_values(std::string_view line, std::string* error);

// Appends key=value, quoting the value when it holds spaces, quotes, '=' or is empty.
void append_key_value(std::string& out, std::string_view key, std::string_view value);

// One entry of Properties=name:type:count:...
struct Property {
  std::string name;
  char type;  // S, R, I or L
  int count;
};
std::optional<std::vector<Property>> parse_properties(std::string_view value, std::string* error);

}  // namespace kin::formats
