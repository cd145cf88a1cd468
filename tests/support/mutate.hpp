#pragma once
// Random edits of a text for the parser mutation tests: replace, delete a run, insert, truncate or
// put any byte. Deterministic for a given generator state, so a failing input reproduces.
#include <random>
#include <string>

namespace natlm::testsupport {

inline std::string mutate(std::string s, std::mt19937& rng, const std::string& alphabet, int max_edits = 4) {
  const int edits = 1 + static_cast<int>(rng() % static_cast<unsigned>(max_edits));
  for (int e = 0; e < edits; ++e) {
    if (s.empty()) return alphabet.substr(0, 1);
    const std::size_t at = rng() % s.size();
    switch (rng() % 5) {
      case 0:
        s[at] = alphabet[rng() % alphabet.size()];
        break;  // replace
      case 1:
        s.erase(at, 1 + rng() % 10);
        break;  // delete a run
      case 2:
        s.insert(at, 1, alphabet[rng() % alphabet.size()]);
        break;  // insert
      case 3:
        if (rng() % 4 == 0) s.resize(at);
        break;  // sometimes truncate
      default:
        s[at] = static_cast<char>(rng() % 256);
        break;  // any byte
    }
  }
  return s;
}

}  // namespace natlm::testsupport
