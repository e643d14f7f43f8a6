// One number in a printf format ("%.3g m"), for messages and reported inputs.
#pragma once

#include <cstdio>
#include <string>

namespace seaprop {

inline std::string format_number(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

}  // namespace seaprop
