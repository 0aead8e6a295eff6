#pragma once
// Bad input from a user: the CLI turns it into exit code 2 with this message.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace hscell {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// Longer places and reasons (an echoed value of megabytes) are cut in the middle to these.
inline constexpr std::size_t kMaxEchoedPlace = 300;
inline constexpr std::size_t kMaxEchoedMessage = 1200;

// "where: what" with an optional place (file, file:line, key).
[[noreturn]] void throw_input_error(const std::string& where, const std::string& what);

}  // namespace hscell
