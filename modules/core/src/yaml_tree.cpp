// parseYamlTree (yaml_tree.hpp): libyaml's events folded into a YamlNode tree.
#include "natlm/core/yaml_tree.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include <yaml.h>

#include "natlm/core/error.hpp"

namespace natlm {

const YamlNode* YamlNode::find(std::string_view key) const {
  if (kind != Kind::Map) return nullptr;
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == key) return &items[i];
  return nullptr;
}

std::optional<double> YamlNode::number() const {
  if (kind != Kind::Scalar || quoted || scalar.empty()) return std::nullopt;
  std::string_view s = scalar;
  const bool negative = s.front() == '-';
  if (s.front() == '+' || negative) s.remove_prefix(1);
  if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == ".Nan")
    return std::numeric_limits<double>::quiet_NaN();
  if (s == ".inf" || s == ".Inf" || s == ".INF")
    return negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '.'))
    return std::nullopt;
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return negative ? -v : v;
}

namespace {

struct Parser {
  yaml_parser_t p{};
  Parser() { yaml_parser_initialize(&p); }
  ~Parser() { yaml_parser_delete(&p); }
  Parser(const Parser&) = delete;
  Parser& operator=(const Parser&) = delete;
};

struct Event {
  yaml_event_t e{};
  bool set = false;
  ~Event() {
    if (set) yaml_event_delete(&e);
  }
};

struct Frame {
  YamlNode node;
  bool want_key = true;  // (maps: the next scalar is a key)
  std::string key;
};

}  // namespace

YamlNode parseYamlTree(const std::string& text, const std::string& origin, int max_depth,
                       std::size_t max_nodes) {
  // OpenCV writes "%YAML:1.0", which YAML's grammar does not know (it is "%YAML 1.0"): that first
  // line is skipped, and the lines counted from the second.
  std::string_view input = text;
  long first_line = 1;
  if (input.substr(0, 6) == "%YAML:") {
    const std::size_t eol = input.find('\n');
    input.remove_prefix(eol == std::string_view::npos ? input.size() : eol + 1);
    first_line = 2;
  }
  Parser parser;
  yaml_parser_set_input_string(&parser.p, reinterpret_cast<const unsigned char*>(input.data()), input.size());
  auto fail = [&](long line, const std::string& why) -> InputError {
    return InputError(origin, line, "", why);
  };

  std::vector<Frame> stack;
  YamlNode root;
  bool documents = false;
  std::size_t nodes = 0;
  auto attach = [&](YamlNode&& n) {
    if (stack.empty()) {
      root = std::move(n);
      return;
    }
    Frame& top = stack.back();
    if (top.node.kind == YamlNode::Kind::Map) {
      top.node.keys.push_back(std::move(top.key));
      top.node.items.push_back(std::move(n));
      top.want_key = true;
    } else {
      top.node.items.push_back(std::move(n));
    }
  };
  // Every event consumes input, so the events are fewer than the bytes (plus the stream's own).
  const std::size_t max_events = input.size() + 8;
  for (std::size_t count = 0; count <= max_events; ++count) {
    Event ev;
    if (!yaml_parser_parse(&parser.p, &ev.e)) {
      // (a reader error, such as bytes that are not UTF-8, has a byte offset rather than a mark)
      const std::size_t offset = std::min(parser.p.problem_offset, input.size());
      const long line =
          parser.p.error == YAML_READER_ERROR
              ? first_line + static_cast<long>(
                                 std::count(input.begin(), input.begin() + static_cast<long>(offset), '\n'))
              : static_cast<long>(parser.p.problem_mark.line) + first_line;
      std::string why = "malformed YAML: ";
      why += parser.p.problem != nullptr ? parser.p.problem : "unreadable";
      if (parser.p.context != nullptr) why += std::string(" (") + parser.p.context + ")";
      throw fail(line, why);
    }
    ev.set = true;
    const long line = static_cast<long>(ev.e.start_mark.line) + first_line;
    switch (ev.e.type) {
      case YAML_STREAM_END_EVENT:
        if (!documents) throw fail(line, "empty YAML document");
        return root;
      case YAML_DOCUMENT_START_EVENT:
        if (documents) throw fail(line, "more than one YAML document in the file");
        documents = true;
        break;
      case YAML_ALIAS_EVENT:
        throw fail(line, "a YAML alias (*name) is not accepted here");
      case YAML_SCALAR_EVENT:
      case YAML_SEQUENCE_START_EVENT:
      case YAML_MAPPING_START_EVENT: {
        const yaml_char_t* anchor = ev.e.type == YAML_SCALAR_EVENT           ? ev.e.data.scalar.anchor
                                    : ev.e.type == YAML_SEQUENCE_START_EVENT ? ev.e.data.sequence_start.anchor
                                                                             : ev.e.data.mapping_start.anchor;
        if (anchor != nullptr) throw fail(line, "a YAML anchor (&name) is not accepted here");
        if (++nodes > max_nodes) throw fail(line, "more than " + std::to_string(max_nodes) + " YAML nodes");
        const bool is_key =
            !stack.empty() && stack.back().node.kind == YamlNode::Kind::Map && stack.back().want_key;
        if (ev.e.type == YAML_SCALAR_EVENT) {
          std::string value(reinterpret_cast<const char*>(ev.e.data.scalar.value), ev.e.data.scalar.length);
          if (is_key) {
            stack.back().key = std::move(value);
            stack.back().want_key = false;
            break;
          }
          YamlNode n;
          n.line = line;
          n.quoted = ev.e.data.scalar.style != YAML_PLAIN_SCALAR_STYLE;
          // An unquoted empty value ("key:" with nothing after it) or "~" / "null": no value.
          const bool null =
              !n.quoted && (value.empty() || value == "~" || value == "null" || value == "Null");
          n.kind = null ? YamlNode::Kind::Null : YamlNode::Kind::Scalar;
          n.scalar = std::move(value);
          attach(std::move(n));
          break;
        }
        if (is_key) throw fail(line, "a key that is not a plain name (a map or a list used as a key)");
        if (static_cast<int>(stack.size()) >= max_depth)
          throw fail(line, "nested deeper than " + std::to_string(max_depth) + " levels");
        Frame f;
        f.node.kind = ev.e.type == YAML_SEQUENCE_START_EVENT ? YamlNode::Kind::Sequence : YamlNode::Kind::Map;
        f.node.line = line;
        stack.push_back(std::move(f));
        break;
      }
      case YAML_SEQUENCE_END_EVENT:
      case YAML_MAPPING_END_EVENT: {
        if (stack.empty()) throw fail(line, "malformed YAML: an end without a start");
        YamlNode n = std::move(stack.back().node);
        stack.pop_back();
        attach(std::move(n));
        break;
      }
      default:  // (stream start, document end, no event)
        break;
    }
  }
  throw fail(0, "malformed YAML: the parser did not come to an end");
}

}  // namespace natlm
