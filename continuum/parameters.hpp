#pragma once
// Checks on physical parameters. A violation is bad user input (InputError, exit code 2 in the
// CLI) and the message names the parameter, its value and the rule.
#include <string>

namespace hscell::continuum {

void require_positive(const std::string& name, double value);      // finite and > 0
void require_non_negative(const std::string& name, double value);  // finite and >= 0
void require_in_open_range(const std::string& name, double value, double lo, double hi);

}  // namespace hscell::continuum
