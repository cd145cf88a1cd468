#pragma once
// The nearest spelling: "did you mean" for config keys and command names.
#include <string>
#include <string_view>
#include <vector>

namespace natlm {

/// Optimal string alignment distance: insertions, deletions, substitutions and transpositions of
/// two neighbouring characters each cost 1 ("defualt" is 1 from "default").
[[nodiscard]] int editDistance(std::string_view a, std::string_view b);

/// The candidate nearest to `word` by editDistance (the first of equals in `candidates`' order);
/// empty when there are no candidates.
[[nodiscard]] std::string nearestWord(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace natlm
