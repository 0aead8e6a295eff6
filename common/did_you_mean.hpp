#pragma once
#include <string>
#include <vector>

namespace hscell {

// The candidate closest to `name` by edit distance, or "" when none is close enough
// to be a plausible typo.
std::string closest_match(const std::string& name, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "".
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace hscell
