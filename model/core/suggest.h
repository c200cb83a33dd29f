#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace lpg {

//! The candidate closest to `word` by edit distance if it is close enough to be a likely typo
//! ("duraton" → "duration"), else an empty string.
std::string closestMatch(std::string_view word, const std::vector<std::string_view>& candidates);

//! " (did you mean \"duration\"?)" or "".
std::string didYouMean(std::string_view word, const std::vector<std::string_view>& candidates);

} // namespace lpg
