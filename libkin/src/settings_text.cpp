#include "kin/settings_text.hpp"

#include <cmath>
#include <sstream>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

// More widths than any REV curve needs (the paper's has 39).
constexpr int kMaxValues = 100000;

}  // namespace

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  for (const char c : text) {
    if (c == ',') {
      if (!item.empty()) out.push_back(item);
      item.clear();
    } else {
      item += c;
    }
  }
  if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<std::string> column_list(const std::string& text) {
  auto names = split_list(text);
  if (names.empty()) throw UsageError("names no column");
  // "a,,b" or "a," is a name left out (an unset shell variable), not a shorter list.
  if (text.front() == ',' || text.back() == ',' || text.find(",,") != std::string::npos) {
    throw UsageError("'" + text + "' has an empty name");
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    for (std::size_t j = 0; j < k; ++j) {
      if (names[j] == names[k]) throw UsageError("names '" + names[k] + "' twice");
    }
  }
  return names;
}

std::vector<double> parse_positive_numbers(const std::string& text) {
  std::vector<double> out;
  for (const auto& item : split_list(text)) {
    if (item.find(':') != std::string::npos) {
      std::vector<double> parts;
      std::stringstream s(item);
      std::string p;
      while (std::getline(s, p, ':')) {
        const auto v = parse_double(p);
        if (!v || !std::isfinite(*v)) throw UsageError("'" + item + "' is not FIRST:LAST:STEP");
        parts.push_back(*v);
      }
      if (parts.size() != 3 || !(parts[0] > 0.0) || !(parts[2] > 0.0) || parts[1] < parts[0]) {
        throw UsageError("'" + item + "' is not FIRST:LAST:STEP with 0 < FIRST <= LAST, STEP > 0");
      }
      if ((parts[1] - parts[0]) / parts[2] > kMaxValues) {
        throw UsageError("'" + item + "' makes over " + std::to_string(kMaxValues) + " values");
      }
      for (double w = parts[0]; w <= parts[1] * (1.0 + 1e-12); w += parts[2]) out.push_back(w);
      continue;
    }
    const auto v = parse_double(item);
    if (!v || !(*v > 0.0) || !std::isfinite(*v)) throw UsageError("'" + item + "' is not a positive number");
    out.push_back(*v);
  }
  if (out.empty()) throw UsageError("no values");
  return out;
}

}  // namespace kin
