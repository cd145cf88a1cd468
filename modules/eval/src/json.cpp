// Strict JSON (RFC 8259) on nlohmann-json's SAX parser (its lexer checks the grammar, escapes and
// UTF-8), with natlm's bounds: depth, size, items, duplicate keys, finite numbers. See json.hpp.
#include "natlm/eval/json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace natlm::eval {

JsonError::JsonError(std::size_t offset, const std::string& message)
    : std::runtime_error("JSON: " + message + " at byte " + std::to_string(offset)), offset_(offset) {}

bool JsonValue::boolean() const {
  if (type_ != Type::kBool) throw std::logic_error("JsonValue: not a boolean");
  return bool_;
}
double JsonValue::number() const {
  if (type_ != Type::kNumber) throw std::logic_error("JsonValue: not a number");
  return number_;
}
const std::string& JsonValue::string() const {
  if (type_ != Type::kString) throw std::logic_error("JsonValue: not a string");
  return string_;
}
const std::vector<JsonValue>& JsonValue::array() const {
  if (type_ != Type::kArray) throw std::logic_error("JsonValue: not an array");
  if (items_.empty() && !numbers_.empty()) {
    items_.reserve(numbers_.size());
    for (double x : numbers_) items_.push_back(makeNumber(x));
  }
  return items_;
}
const std::vector<double>& JsonValue::numbers() const {
  if (!isNumberArray()) throw std::logic_error("JsonValue: not a number array");
  return numbers_;
}
std::size_t JsonValue::arraySize() const {
  if (type_ != Type::kArray) throw std::logic_error("JsonValue: not an array");
  return numbers_.empty() ? items_.size() : numbers_.size();
}
const std::vector<std::string>& JsonValue::keys() const {
  if (type_ != Type::kObject) throw std::logic_error("JsonValue: not an object");
  return keys_;
}
const std::vector<JsonValue>& JsonValue::values() const {
  if (type_ != Type::kObject) throw std::logic_error("JsonValue: not an object");
  return items_;
}
const JsonValue* JsonValue::find(std::string_view key) const {
  if (type_ != Type::kObject) return nullptr;
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] == key) return &items_[i];
  return nullptr;
}

JsonValue JsonValue::makeBool(bool b) {
  JsonValue v(Type::kBool);
  v.bool_ = b;
  return v;
}
JsonValue JsonValue::makeNumber(double x) {
  JsonValue v(Type::kNumber);
  v.number_ = x;
  return v;
}
JsonValue JsonValue::makeString(std::string s) {
  JsonValue v(Type::kString);
  v.string_ = std::move(s);
  return v;
}
JsonValue JsonValue::makeArray(std::vector<JsonValue> items) {
  JsonValue v(Type::kArray);
  v.items_ = std::move(items);
  return v;
}
JsonValue JsonValue::makeNumberArray(std::vector<double> items) {
  JsonValue v(Type::kArray);
  v.numbers_ = std::move(items);
  return v;
}
JsonValue JsonValue::makeObject(std::vector<std::string> keys, std::vector<JsonValue> values) {
  if (keys.size() != values.size()) throw std::logic_error("JsonValue: keys and values differ in size");
  JsonValue v(Type::kObject);
  v.keys_ = std::move(keys);
  v.items_ = std::move(values);
  return v;
}

namespace {

// A char iterator that counts what the lexer has read: the offset bound errors report.
struct CountingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* p = nullptr;
  std::size_t* read = nullptr;
  reference operator*() const { return *p; }
  CountingIterator& operator++() {
    ++p;
    ++*read;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p == o.p; }
  bool operator!=(const CountingIterator& o) const { return p != o.p; }
};

// Builds JsonValues from nlohmann's SAX events. A bound crossed throws JsonError at the last byte
// the lexer has read (the end of the token that crossed it).
class Builder {
 public:
  using json = nlohmann::json;
  Builder(const JsonLimits& lim, const std::size_t& read) : lim_(lim), read_(read) {}

  bool null() { return put(JsonValue::makeNull()); }
  bool boolean(bool b) { return put(JsonValue::makeBool(b)); }
  bool number_integer(json::number_integer_t x) { return number(static_cast<double>(x)); }
  bool number_unsigned(json::number_unsigned_t x) { return number(static_cast<double>(x)); }
  bool number_float(json::number_float_t x, const json::string_t&) { return number(x); }
  bool string(json::string_t& s) { return put(JsonValue::makeString(std::move(s))); }
  bool binary(json::binary_t&) { return fail("binary values are not JSON"); }
  bool start_object(std::size_t) { return open(true); }
  bool key(json::string_t& k) {
    Frame& f = stack_.back();
    if (std::find(f.keys.begin(), f.keys.end(), k) != f.keys.end())
      return fail("duplicate key \"" + k + "\"");
    if (f.keys.size() >= lim_.max_items) return fail("object has too many members");
    f.keys.push_back(std::move(k));
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(false); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    // (nlohmann's message names the token and what was expected; position counts from 1)
    std::string what = e.what();
    if (const auto at = what.find("- "); at != std::string::npos) what = what.substr(at + 2);
    throw JsonError(position > 0 ? position - 1 : 0, what);
  }

  JsonValue take() { return std::move(root_); }

 private:
  struct Frame {
    bool object = false;
    std::vector<std::string> keys;
    std::vector<JsonValue> items;
    std::vector<double> numbers;  // an array of numbers only, stored compactly
  };

  bool fail(const std::string& why) { throw JsonError(read_ > 0 ? read_ - 1 : 0, why); }
  bool number(double x) {
    if (!std::isfinite(x)) return fail("number out of range of a double");
    if (!stack_.empty() && !stack_.back().object && stack_.back().items.empty()) {
      Frame& f = stack_.back();
      if (f.numbers.size() >= lim_.max_items) return fail("array has too many elements");
      f.numbers.push_back(x);
      return true;
    }
    return put(JsonValue::makeNumber(x));
  }
  bool open(bool object) {
    if (static_cast<int>(stack_.size()) >= lim_.max_depth)
      return fail("nesting deeper than " + std::to_string(lim_.max_depth));
    stack_.push_back(Frame{object, {}, {}, {}});
    return true;
  }
  bool close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.object) return put(JsonValue::makeObject(std::move(f.keys), std::move(f.items)));
    if (!f.numbers.empty()) return put(JsonValue::makeNumberArray(std::move(f.numbers)));
    return put(JsonValue::makeArray(std::move(f.items)));
  }
  bool put(JsonValue v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return true;
    }
    Frame& f = stack_.back();
    if (!f.object && !f.numbers.empty()) {  // a number array that turns out mixed: the generic form
      for (double x : f.numbers) f.items.push_back(JsonValue::makeNumber(x));
      f.numbers.clear();
    }
    if (!f.object && f.items.size() >= lim_.max_items) return fail("array has too many elements");
    f.items.push_back(std::move(v));
    return true;
  }

  const JsonLimits& lim_;
  const std::size_t& read_;  // bytes the lexer has read
  std::vector<Frame> stack_;
  JsonValue root_ = JsonValue::makeNull();
};

}  // namespace

JsonValue parseJson(std::string_view text, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw JsonError(limits.max_bytes, "text longer than " + std::to_string(limits.max_bytes) + " bytes");
  std::size_t read = 0;
  Builder b(limits, read);
  // (strict: no comments, the whole text one value; the lexer rejects invalid UTF-8 and escapes)
  const CountingIterator first{text.data(), &read}, last{text.data() + text.size(), &read};
  nlohmann::json::sax_parse(first, last, &b, nlohmann::json::input_format_t::json, true, false);
  return b.take();
}

}  // namespace natlm::eval
