/// \file
/// "Did you mean" hints for misspelled names (plugin types, parameters, components, frames, levels).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace stride::core {

/// Edit distance between `a` and `b`: the fewest insertions, deletions, substitutions of one character or
/// swaps of two adjacent characters that turn one into the other (optimal string alignment).
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` when it is close enough to be a misspelling of it (at most one edit
/// per three characters of `word`, at least one edit; a candidate that differs only in letter case always
/// is), "" otherwise. The first of equally close candidates wins; `word` itself is never suggested.
std::string closestName(std::string_view word, const std::vector<std::string>& candidates);

/// `"; did you mean 'x'?"` with x = closestName(word, candidates), "" when there is none: appended to the
/// message of an error about an unknown name.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace stride::core
