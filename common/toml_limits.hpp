#pragma once
// Bounds on a TOML text checked before toml++ parses it. The library builds one nested table per
// component of a dotted key and frees them recursively, so `a.a.a....a = 1` with tens of
// thousands of components overflowed the stack (exit 139); a text of gigabytes would exhaust
// memory. Both are refused here as bad input instead.
#include <cstddef>
#include <string>

namespace hscell {

// No hscell file comes near these: the largest scene (40 000 explicit grains) is about 8 MB and
// the deepest key has three components.
inline constexpr std::size_t kMaxTomlBytes = 64u << 20;
inline constexpr std::size_t kMaxTomlDepth = 64;

// Throws InputError ("source:line: ...") when `text` is larger than kMaxTomlBytes or nests
// tables (header components, dotted-key components, inline tables and arrays together) deeper
// than kMaxTomlDepth.
void check_toml_limits(const std::string& text, const std::string& source);

}  // namespace hscell
