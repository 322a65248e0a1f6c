#pragma once
// Test names for the parametrized tests over the generated cases: gtest allows only letters,
// digits and underscores, so "sphere-box" becomes "sphere_box".
#include <string>

namespace vamir {

inline std::string case_test_name(std::string case_name) {
  for (char& c : case_name)
    if (c == '-') c = '_';
  return case_name;
}

}  // namespace vamir
