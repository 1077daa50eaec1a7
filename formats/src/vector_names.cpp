#include "vector_names.hpp"

namespace kin::formats {

namespace {

// The prefix of a 3-vector's component columns (component letter appended).
std::string component_prefix(const std::string& property) {
  if (property == "pos" || property == "position") return "";
  if (property == "velo" || property == "vel" || property == "velocities" || property == "velocity") return "v";
  if (property == "forces" || property == "force") return "f";
  if (property == "image") return "i";
  return property;
}

}  // namespace

std::vector<std::string> column_names(const std::string& property, int count) {
  if (count == 1) return {property};
  std::vector<std::string> names;
  for (int k = 0; k < count; ++k) {
    std::string name;
    if (count <= 3) {
      name = component_prefix(property);
      name += "xyz"[k];
    } else {
      name = property;
      name += '[';
      name += std::to_string(k + 1);
      name += ']';
    }
    names.push_back(std::move(name));
  }
  return names;
}

bool tensor_row(const std::string& x_component) {
  if (x_component.size() < 2) return false;
  const char axis = x_component[x_component.size() - 2];
  return axis == 'x' || axis == 'y' || axis == 'z';
}

std::string vector_property(const std::string& prefix) {
  if (prefix.empty()) return "pos";
  if (prefix == "v") return "velo";
  if (prefix == "f") return "forces";
  return prefix;
}

}  // namespace kin::formats
