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
  [[nodiscard]] const std::vector<JsonValue>& array() const;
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
  static JsonValue makeObject(std::vector<std::string> keys, std::vector<JsonValue> values);

 private:
  explicit JsonValue(Type t) : type_(t) {}
  Type type_ = Type::kNull;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<JsonValue> items_;  // array items or object values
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
