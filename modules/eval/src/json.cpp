// Strict JSON parser (RFC 8259): recursive descent with an explicit depth bound. See json.hpp.
#include "natlm/eval/json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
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

class Parser {
 public:
  Parser(std::string_view text, const JsonLimits& limits) : s_(text), lim_(limits) {}

  JsonValue document() {
    if (s_.size() > lim_.max_bytes) fail(0, "text longer than " + std::to_string(lim_.max_bytes) + " bytes");
    skipSpace();
    JsonValue v = value(0);
    skipSpace();
    if (pos_ != s_.size()) fail(pos_, "unexpected data after the value");
    return v;
  }

 private:
  [[noreturn]] static void fail(std::size_t at, const std::string& msg) { throw JsonError(at, msg); }

  [[nodiscard]] bool atEnd() const { return pos_ >= s_.size(); }
  [[nodiscard]] char peek() const { return atEnd() ? '\0' : s_[pos_]; }

  void skipSpace() {
    while (!atEnd() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) ++pos_;
  }

  void expectWord(std::string_view w) {
    if (s_.substr(pos_, w.size()) != w) fail(pos_, "invalid literal (expected '" + std::string(w) + "')");
    pos_ += w.size();
  }

  JsonValue value(int depth) {
    if (atEnd()) fail(pos_, "unexpected end of input");
    const char c = s_[pos_];
    switch (c) {
      case '{': return object(depth + 1);
      case '[': return array(depth + 1);
      case '"': return JsonValue::makeString(string());
      case 't': expectWord("true"); return JsonValue::makeBool(true);
      case 'f': expectWord("false"); return JsonValue::makeBool(false);
      case 'n': expectWord("null"); return JsonValue::makeNull();
      default:
        if (c == '-' || (c >= '0' && c <= '9')) return JsonValue::makeNumber(number());
        fail(pos_, "unexpected character");
    }
  }

  void checkDepth(int depth) const {
    if (depth > lim_.max_depth) fail(pos_, "nesting deeper than " + std::to_string(lim_.max_depth));
  }

  JsonValue array(int depth) {
    checkDepth(depth);
    ++pos_;  // '['
    std::vector<JsonValue> items;
    std::vector<double> nums;  // while every item so far is a number
    bool allNumbers = true;
    skipSpace();
    if (peek() == ']') {
      ++pos_;
      return JsonValue::makeArray(std::move(items));
    }
    for (;;) {
      skipSpace();
      JsonValue v = value(depth);
      if (allNumbers && v.isNumber()) {
        nums.push_back(v.number());
      } else {
        if (allNumbers) {  // the first non-number: switch to the generic form
          allNumbers = false;
          items.reserve(nums.size() + 1);
          for (double x : nums) items.push_back(JsonValue::makeNumber(x));
          nums.clear();
        }
        items.push_back(std::move(v));
      }
      if (items.size() + nums.size() > lim_.max_items) fail(pos_, "array has too many elements");
      skipSpace();
      if (atEnd()) fail(pos_, "unterminated array");
      if (s_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (s_[pos_] == ']') {
        ++pos_;
        return allNumbers ? JsonValue::makeNumberArray(std::move(nums)) : JsonValue::makeArray(std::move(items));
      }
      fail(pos_, "expected ',' or ']' in array");
    }
  }

  JsonValue object(int depth) {
    checkDepth(depth);
    ++pos_;  // '{'
    std::vector<std::string> keys;
    std::vector<JsonValue> values;
    skipSpace();
    if (peek() == '}') {
      ++pos_;
      return JsonValue::makeObject(std::move(keys), std::move(values));
    }
    for (;;) {
      skipSpace();
      if (peek() != '"') fail(pos_, atEnd() ? "unterminated object" : "expected a string key");
      const std::size_t keyAt = pos_;
      std::string key = string();
      for (const auto& k : keys)
        if (k == key) fail(keyAt, "duplicate key \"" + key + "\"");
      skipSpace();
      if (peek() != ':') fail(pos_, "expected ':' after key");
      ++pos_;
      skipSpace();
      values.push_back(value(depth));
      keys.push_back(std::move(key));
      if (keys.size() > lim_.max_items) fail(pos_, "object has too many members");
      skipSpace();
      if (atEnd()) fail(pos_, "unterminated object");
      if (s_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (s_[pos_] == '}') {
        ++pos_;
        return JsonValue::makeObject(std::move(keys), std::move(values));
      }
      fail(pos_, "expected ',' or '}' in object");
    }
  }

  unsigned hex4() {
    if (pos_ + 4 > s_.size()) fail(pos_, "truncated \\u escape");
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = s_[pos_++];
      v <<= 4;
      if (c >= '0' && c <= '9') v |= static_cast<unsigned>(c - '0');
      else if (c >= 'a' && c <= 'f') v |= static_cast<unsigned>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') v |= static_cast<unsigned>(c - 'A' + 10);
      else fail(pos_ - 1, "bad hex digit in \\u escape");
    }
    return v;
  }

  static void appendUtf8(std::string& o, unsigned cp) {
    if (cp < 0x80) {
      o.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      o.push_back(static_cast<char>(0xC0 | (cp >> 6)));
      o.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      o.push_back(static_cast<char>(0xE0 | (cp >> 12)));
      o.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      o.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      o.push_back(static_cast<char>(0xF0 | (cp >> 18)));
      o.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      o.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      o.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }

  // Copies one UTF-8 sequence starting at pos_, rejecting overlong forms, surrogates and > U+10FFFF.
  void utf8Char(std::string& o) {
    const auto b0 = static_cast<unsigned char>(s_[pos_]);
    int len = 0;
    unsigned cp = 0;
    if (b0 >= 0xC2 && b0 <= 0xDF) len = 2, cp = b0 & 0x1Fu;
    else if (b0 >= 0xE0 && b0 <= 0xEF) len = 3, cp = b0 & 0x0Fu;
    else if (b0 >= 0xF0 && b0 <= 0xF4) len = 4, cp = b0 & 0x07u;
    else fail(pos_, "invalid UTF-8 byte in string");
    if (pos_ + static_cast<std::size_t>(len) > s_.size()) fail(pos_, "truncated UTF-8 sequence");
    for (int i = 1; i < len; ++i) {
      const auto b = static_cast<unsigned char>(s_[pos_ + static_cast<std::size_t>(i)]);
      if ((b & 0xC0u) != 0x80u) fail(pos_, "invalid UTF-8 continuation byte");
      cp = (cp << 6) | (b & 0x3Fu);
    }
    const unsigned minCp = len == 2 ? 0x80u : len == 3 ? 0x800u : 0x10000u;
    if (cp < minCp || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) fail(pos_, "invalid UTF-8 code point");
    o.append(s_.substr(pos_, static_cast<std::size_t>(len)));
    pos_ += static_cast<std::size_t>(len);
  }

  std::string string() {
    const std::size_t start = pos_;
    ++pos_;  // opening quote
    std::string o;
    for (;;) {
      if (atEnd()) fail(start, "unterminated string");
      const auto c = static_cast<unsigned char>(s_[pos_]);
      if (c == '"') {
        ++pos_;
        return o;
      }
      if (c < 0x20) fail(pos_, "unescaped control character in string");
      if (c >= 0x80) {
        utf8Char(o);
        continue;
      }
      if (c != '\\') {
        o.push_back(static_cast<char>(c));
        ++pos_;
        continue;
      }
      ++pos_;
      if (atEnd()) fail(pos_, "truncated escape");
      const char e = s_[pos_++];
      switch (e) {
        case '"': o.push_back('"'); break;
        case '\\': o.push_back('\\'); break;
        case '/': o.push_back('/'); break;
        case 'b': o.push_back('\b'); break;
        case 'f': o.push_back('\f'); break;
        case 'n': o.push_back('\n'); break;
        case 'r': o.push_back('\r'); break;
        case 't': o.push_back('\t'); break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp <= 0xDBFF) {  // high surrogate: a low one must follow
            if (s_.substr(pos_, 2) != "\\u") fail(pos_, "unpaired surrogate in \\u escape");
            pos_ += 2;
            const unsigned lo = hex4();
            if (lo < 0xDC00 || lo > 0xDFFF) fail(pos_, "unpaired surrogate in \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
            fail(pos_, "unpaired surrogate in \\u escape");
          }
          appendUtf8(o, cp);
          break;
        }
        default: fail(pos_ - 1, "invalid escape");
      }
    }
  }

  // Order of magnitude of a grammatical JSON number (about log10 |x|), saturating; for out-of-range only.
  static long decimalMagnitude(std::string_view t) {
    std::size_t i = (t[0] == '-') ? 1 : 0;
    long mag = 0;
    bool seenNonZero = false;
    for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) {
      if (t[i] != '0') seenNonZero = true;
      if (seenNonZero && mag < 100000) ++mag;
    }
    if (i < t.size() && t[i] == '.') {
      for (++i; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) {
        if (t[i] != '0') seenNonZero = true;
        if (!seenNonZero && mag > -100000) --mag;
      }
    }
    long ex = 0;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
      ++i;
      const bool neg = i < t.size() && t[i] == '-';
      if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
      for (; i < t.size(); ++i) ex = std::min<long>(ex * 10 + (t[i] - '0'), 1000000);
      if (neg) ex = -ex;
    }
    return mag + ex;
  }

  // RFC 8259 number grammar: -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?
  double number() {
    const std::size_t start = pos_;
    auto digits = [&] {
      const std::size_t d0 = pos_;
      while (!atEnd() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
      return pos_ - d0;
    };
    if (peek() == '-') ++pos_;
    if (peek() == '0') {
      ++pos_;
    } else if (digits() == 0) {
      fail(pos_, "invalid number");
    }
    if (peek() == '.') {
      ++pos_;
      if (digits() == 0) fail(pos_, "digits expected after '.'");
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (digits() == 0) fail(pos_, "digits expected in exponent");
    }
    const char* b = s_.data() + start;
    const char* e = s_.data() + pos_;
    double x = 0.0;
    const auto r = std::from_chars(b, e, x);
    if (r.ec == std::errc::result_out_of_range) {
      // Underflow is harmless (the value is 0 to double precision); overflow is not a number we can
      // use. Tell them apart by the decimal magnitude: significant integer digits (or minus the zeros
      // after the point) plus the exponent.
      if (decimalMagnitude(std::string_view(b, static_cast<std::size_t>(e - b))) > 0)
        fail(start, "number out of range of a double");
      return (b[0] == '-') ? -0.0 : 0.0;
    }
    if (r.ec != std::errc() || r.ptr != e || !std::isfinite(x)) fail(start, "invalid number");
    return x;
  }

  std::string_view s_;
  JsonLimits lim_;
  std::size_t pos_ = 0;
};

}  // namespace

JsonValue parseJson(std::string_view text, const JsonLimits& limits) { return Parser(text, limits).document(); }

}  // namespace natlm::eval
