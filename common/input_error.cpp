#include "common/input_error.hpp"

namespace hscell {
namespace {

// A bad value is echoed in the message; a 50 MB one once was, whole. Its head and tail say
// enough.
std::string readable(const std::string& text, std::size_t max) {
  if (text.size() <= max) return text;
  const std::size_t keep = max / 2;
  return text.substr(0, keep) + " [... " + std::to_string(text.size() - 2 * keep) + " characters cut ...] " +
         text.substr(text.size() - keep);
}

}  // namespace

void throw_input_error(const std::string& where, const std::string& what) {
  const std::string reason = readable(what, kMaxEchoedMessage);
  throw InputError(where.empty() ? reason : readable(where, kMaxEchoedPlace) + ": " + reason);
}

}  // namespace hscell
