#include "vector_names.hpp"

namespace kin::formats {

std::vector<std::string> column_names(const std::string& property, int count) {
  if (count == 1) return {property};
  std::string prefix = property + "[";
  std::string suffix = "]";
  if (count <= 3) {
    if (property == "pos" || property == "position") {
      prefix = "";
    } else if (property == "velo" || property == "vel" || property == "velocities" || property == "velocity") {
      prefix = "v";
    } else if (property == "forces" || property == "force") {
      prefix = "f";
    } else if (property == "image") {
      prefix = "i";
    } else {
      prefix = property;
    }
    suffix = "";
  }
  std::vector<std::string> names;
  for (int k = 0; k < count; ++k) {
    names.push_back(suffix.empty() ? prefix + "xyz"[k] : prefix + std::to_string(k + 1) + suffix);
  }
  return names;
}

std::string vector_property(const std::string& prefix) {
  if (prefix.empty()) return "pos";
  if (prefix == "v") return "velo";
  if (prefix == "f") return "forces";
  return prefix;
}

}  // namespace kin::formats
