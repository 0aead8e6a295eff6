#pragma once
// Checks on command-line numbers whose messages say the accepted form: CLI11's own
// PositiveNumber prints "Value 0 not in range 0.000000 to 1.797693e+308", which names neither
// the rule nor what to write.
#include <CLI/CLI.hpp>

#include <charconv>
#include <string>

namespace hscell::cli {

// A whole number of at least 1, e.g. --threads or --jobs; `what` names it in the message.
inline CLI::Validator at_least_one(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        long long v = 0;
        auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec != std::errc() || end != text.data() + text.size() || v < 1)
          return "'" + text + "' is not a number of " + what + ": give a whole number, 1 or more";
        return {};
      },
      "N >= 1");
}

// A number above zero (seconds, tolerances).
inline CLI::Validator above_zero(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        try {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && v > 0.0) return {};
        } catch (const std::exception&) {
        }
        return "'" + text + "' is not " + what + ": give a number above 0";
      },
      "X > 0");
}

}  // namespace hscell::cli
