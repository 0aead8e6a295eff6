#pragma once
// Shared by the libFuzzer targets: the input as text, and how a target reports a bug.
//
// The contract every loader is fuzzed against: any input either loads or throws
// hscell::InputError. Any other exception escapes the target (libFuzzer reports "uncaught
// exception" and saves the input); a broken invariant calls fail(), which aborts with a
// message; crashes, hangs, leaks and ASan/UBSan reports are caught by the sanitizers.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace hscell::fuzz {

// Inputs longer than this are skipped: the loaders are line-oriented and the interesting
// structure fits in a few KiB; longer inputs only make the run slower.
inline constexpr std::size_t kMaxInput = 16 * 1024;

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

[[noreturn]] inline void fail(const char* target, const std::string& what) {
  std::fprintf(stderr, "\n%s: INVARIANT BROKEN: %s\n", target, what.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace hscell::fuzz
