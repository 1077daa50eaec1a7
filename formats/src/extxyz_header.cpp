#include "extxyz_header.hpp"

#include "kin/name_index.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

// Reads a bare or quoted token starting at s[i]; stops at whitespace or, for keys, at '='.
std::optional<std::string> read_token(std::string_view s, std::size_t& i, bool key, std::string* error) {
  std::string out;
  if (i < s.size() && (s[i] == '"' || s[i] == '{')) {
    const char close = s[i] == '"' ? '"' : '}';
    ++i;
    while (i < s.size() && s[i] != close) {
      if (s[i] == '\\' && close == '"' && i + 1 < s.size()) ++i;
      out += s[i++];
    }
    if (i == s.size()) {
      *error = std::string("unterminated ") + (close == '"' ? "quote" : "brace") + " in the comment line";
      return std::nullopt;
    }
    ++i;
    return out;
  }
  while (i < s.size() && !is_space(s[i]) && !(key && s[i] == '=')) out += s[i++];
  return out;
}

}  // namespace

std::optional<KeyValues> parse_key_values(std::string_view s, std::string* error) {
  KeyValues kv;
  std::size_t i = 0;
  for (;;) {
    while (i < s.size() && is_space(s[i])) ++i;
    if (i == s.size()) return kv;
    auto key = read_token(s, i, true, error);
    if (!key) return std::nullopt;
    while (i < s.size() && is_space(s[i])) ++i;
    if (i < s.size() && s[i] == '=') {
      ++i;
      while (i < s.size() && is_space(s[i])) ++i;
      auto value = read_token(s, i, false, error);
      if (!value) return std::nullopt;
      kv.emplace_back(std::move(*key), std::move(*value));
    } else {
      if (key->empty()) {
        *error = "empty key in the comment line";
        return std::nullopt;
      }
      kv.emplace_back(std::move(*key), "T");
    }
  }
}

void append_key_value(std::string& out, std::string_view key, std::string_view value) {
  if (!out.empty()) out += ' ';
  out += key;
  out += '=';
  const bool quote = value.empty() || value.find_first_of(" \t\"=\\") != std::string_view::npos;
  if (!quote) {
    out += value;
    return;
  }
  out += '"';
  for (const char c : value) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
}

std::optional<std::vector<Property>> parse_properties(std::string_view value, std::string* error) {
  if (value.empty()) return std::vector<Property>{};  // a frame without columns
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (;;) {
    const auto colon = value.find(':', start);
    parts.push_back(value.substr(start, colon == std::string_view::npos ? colon : colon - start));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  if (parts.size() % 3 != 0) {
    *error = "Properties='" + std::string(value) + "' is not a list of name:type:count";
    return std::nullopt;
  }
  std::vector<Property> props;
  for (std::size_t k = 0; k < parts.size(); k += 3) {
    const auto type = parts[k + 1];
    const auto count = parse_int(parts[k + 2]);
    if (parts[k].empty() || type.size() != 1 || std::string_view("SRIL").find(type[0]) == std::string_view::npos ||
        !count || *count < 1 || *count > 64) {
      *error = "bad entry '" + std::string(parts[k]) + ":" + std::string(type) + ":" + std::string(parts[k + 2]) +
               "' in Properties";
      return std::nullopt;
    }
    props.push_back({std::string(parts[k]), type[0], static_cast<int>(*count)});
  }
  if (const auto twice = first_repeated(props, [](const Property& p) -> std::string_view { return p.name; })) {
    *error = "Properties names '" + props[*twice].name + "' twice";
    return std::nullopt;
  }
  return props;
}

}  // namespace kin::formats
