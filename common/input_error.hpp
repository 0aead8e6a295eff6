#pragma once
// Bad input from a user: the CLI turns it into exit code 2 with this message.
#include <stdexcept>
#include <string>

namespace hscell {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// "where: what" with an optional place (file, file:line, key).
[[noreturn]] void throw_input_error(const std::string& where, const std::string& what);

}  // namespace hscell
