// The names of a registry (a name -> factory map) and their quoted list, for the
// "must be one of ..." part of error messages; shared by every registry.
#pragma once

#include <string>
#include <vector>

namespace enskog {

template <class Registry>
std::vector<std::string> names_of(const Registry& registry) {
  std::vector<std::string> names;
  names.reserve(registry.size());
  for (const auto& entry : registry) names.push_back(entry.first);
  return names;
}

// "a", "b", "c"
inline std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "\"" : ", \"") + n + "\"";
  return s;
}

}  // namespace enskog
