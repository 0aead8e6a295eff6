#pragma once
// Strings as gnuplot reads them: single-quoted, a quote written twice (figures.cpp's -e
// variables, side_view.cpp's frames.gp).
#include <string>

namespace hscell::campaign {

inline std::string gp_string(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace hscell::campaign
