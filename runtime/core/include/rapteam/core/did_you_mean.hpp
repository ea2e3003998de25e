// "Did you mean ...?": the one rule for suggesting a known name in place of a misspelt one, used by
// every loader, checker and JSON reader, so that the same typo gets the same hint everywhere.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rapteam {

/// Edit distance with adjacent transpositions (optimal string alignment), case-insensitive: a
/// swapped pair ("Nmae") is one typo, not two. Memory O(min(|a|, |b|)).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The closest of `candidates` to `word` by edit_distance, if close enough to be a likely typo: at
/// most a third of the word changed, and never the whole of a short word ("did you mean
/// 'FightFire'?"). A difference in letter case alone ("and" for "AND") is a typo too. A candidate
/// whose length differs from the word's by more than that is not compared at all, so a 2 MB name
/// costs time linear in its length, not quadratic.
std::optional<std::string> did_you_mean(std::string_view word,
                                        const std::vector<std::string>& candidates);
std::optional<std::string> did_you_mean(std::string_view word,
                                        const std::vector<std::string_view>& candidates);

}  // namespace rapteam
