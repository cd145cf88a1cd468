#pragma once
// YAML data files natlm reads (ring files, dataset.yml) as a small tree, parsed by libyaml: an
// event parser with explicit stacks (no recursion) that always ends, on any input. The files
// OpenCV's FileStorage writes (first line "%YAML:1.0", tags such as !!opencv-matrix) and JSON read
// as they are. Configs are not read here: natlm::Config (config.hpp) refuses unknown keys.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace natlm {

struct YamlNode {
  enum class Kind { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  std::string scalar;             ///< a scalar's text as written (without quotes)
  bool quoted = false;            ///< a scalar written in quotes (never a number)
  long line = 0;                  ///< 1-based line where the node starts
  std::vector<std::string> keys;  ///< a map's keys, in the file's order
  std::vector<YamlNode> items;    ///< a map's values (one per key), or a sequence's items

  [[nodiscard]] bool isMap() const { return kind == Kind::Map; }
  [[nodiscard]] bool isSequence() const { return kind == Kind::Sequence; }
  [[nodiscard]] bool isScalar() const { return kind == Kind::Scalar; }
  /// A map's value for `key` (the first, when a key repeats); nullptr when absent or not a map.
  [[nodiscard]] const YamlNode* find(std::string_view key) const;
  /// An unquoted scalar that is a whole decimal number or a floating-point number (also .nan, .inf,
  /// as OpenCV writes them); nullopt otherwise.
  [[nodiscard]] std::optional<double> number() const;
};

/// Parses one YAML document of `text`. Throws InputError naming `origin` and the line on malformed
/// YAML, a second document, an alias or anchor, a key that is not a scalar, nesting deeper than
/// `max_depth`, or more than `max_nodes` nodes.
YamlNode parseYamlTree(const std::string& text, const std::string& origin, int max_depth = 32,
                       std::size_t max_nodes = std::size_t{1} << 24);

}  // namespace natlm
