#pragma once
// A small, strict JSON (RFC 8259) parser for the results and pose JSON Lines files.
// Why our own: Boost 1.74 as packaged here has no Boost.JSON and no other JSON library is a
// dependency. Hostile input is the normal case for a scorer (truncated runs, garbage, hand edits),
// so the parser is strict and bounded: a depth limit, a size limit, no NaN/Infinity literals,
// numbers that overflow a double are rejected, strings must be valid UTF-8, duplicate keys are errors.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace natlm::eval {

/// A parse error; `offset()` is the byte offset in the parsed text where it was found.
class JsonError : public std::runtime_error {
 public:
  JsonError(std::size_t offset, const std::string& message);
  [[nodiscard]] std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

class JsonValue {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  [[nodiscard]] Type type() const { return type_; }
  [[nodiscard]] bool isNull() const { return type_ == Type::kNull; }
  [[nodiscard]] bool isBool() const { return type_ == Type::kBool; }
  [[nodiscard]] bool isNumber() const { return type_ == Type::kNumber; }
  [[nodiscard]] bool isString() const { return type_ == Type::kString; }
  [[nodiscard]] bool isArray() const { return type_ == Type::kArray; }
  [[nodiscard]] bool isObject() const { return type_ == Type::kObject; }

  /// Accessors throw std::logic_error on the wrong type (callers check the type first).
  [[nodiscard]] bool boolean() const;
  [[nodiscard]] double number() const;
  [[nodiscard]] const std::string& string() const;
  /// Array items. A non-empty array of numbers only is stored compactly (see numbers()); array()
  /// then builds the generic form on first use.
  [[nodiscard]] const std::vector<JsonValue>& array() const;
  /// True for a non-empty array whose items are all numbers.
  [[nodiscard]] bool isNumberArray() const { return type_ == Type::kArray && !numbers_.empty(); }
  /// The items of a number array (isNumberArray()), 8 bytes each: the fast path for likelihoods.
  [[nodiscard]] const std::vector<double>& numbers() const;
  /// Number of items of an array (either form).
  [[nodiscard]] std::size_t arraySize() const;
  /// Object members in document order.
  [[nodiscard]] const std::vector<std::string>& keys() const;
  [[nodiscard]] const std::vector<JsonValue>& values() const;
  /// The member named `key`, or nullptr (objects only; nullptr for other types).
  [[nodiscard]] const JsonValue* find(std::string_view key) const;

  static JsonValue makeNull() { return JsonValue(Type::kNull); }
  static JsonValue makeBool(bool b);
  static JsonValue makeNumber(double x);
  static JsonValue makeString(std::string s);
  static JsonValue makeArray(std::vector<JsonValue> items);
  static JsonValue makeNumberArray(std::vector<double> items);
  static JsonValue makeObject(std::vector<std::string> keys, std::vector<JsonValue> values);

 private:
  explicit JsonValue(Type t) : type_(t) {}
  Type type_ = Type::kNull;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  mutable std::vector<JsonValue> items_;  // array items (built lazily from numbers_) or object values
  std::vector<double> numbers_;   // a number array's items (why: 8 instead of ~100 bytes per bin,
                                  // and no large reallocations per line)
  std::vector<std::string> keys_;  // object keys, parallel to items_
};

struct JsonLimits {
  int max_depth = 64;                       ///< nesting of arrays/objects
  std::size_t max_bytes = 64u << 20;        ///< text length, bytes
  std::size_t max_items = 1u << 20;         ///< elements of one array or members of one object
};

/// Parses exactly one JSON value (surrounding whitespace allowed, nothing else). Throws JsonError.
JsonValue parseJson(std::string_view text, const JsonLimits& limits = {});

}  // namespace natlm::eval
