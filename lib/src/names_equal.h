// Whether two NUL-terminated names are equal: the lookup of the library's
// name tables (plants, agents, configuration fields), which must not pull
// in the C library's string functions. Internal to the library.
#pragma once

namespace nasdqn {

inline bool names_equal(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

}  // namespace nasdqn
