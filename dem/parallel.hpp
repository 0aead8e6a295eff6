#pragma once
#include <cstddef>

namespace hscell::dem {

// Below this many particles a loop runs on one thread: waking a team costs more than it saves.
constexpr std::size_t kParallelMin = 2048;

}  // namespace hscell::dem
