// parseYamlTree: OpenCV's YAML and JSON read into a tree; malformed YAML ends with the line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "natlm/core/error.hpp"
#include "natlm/core/yaml_tree.hpp"
#include "refusals.hpp"

using natlm::InputError;
using natlm::parseYamlTree;
using natlm::YamlNode;

namespace {
std::string failure(const std::string& text) {
  try {
    (void)parseYamlTree(text, "f.yml");
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    return e.what();
  }
  return "parsed";
}
}  // namespace

TEST(YamlTree, ReadsWhatOpenCvWrites) {
  const YamlNode root = parseYamlTree(
      "%YAML:1.0\n---\nname: \"dev\"\nbins: 360\nm: !!opencv-matrix\n   rows: 1\n   cols: 3\n   dt: f\n"
      "   data: [ -44., 1.5e+02, .Nan ]\nempty:\n",
      "f.yml");
  ASSERT_TRUE(root.isMap());
  EXPECT_EQ(root.find("name")->scalar, "dev");
  EXPECT_TRUE(root.find("name")->quoted);
  EXPECT_EQ(root.find("bins")->number(), 360.0);
  EXPECT_EQ(root.find("bins")->line, 4);
  const YamlNode* data = root.find("m")->find("data");
  ASSERT_NE(data, nullptr);
  ASSERT_EQ(data->items.size(), 3u);
  EXPECT_EQ(data->items[0].number(), -44.0);
  EXPECT_EQ(data->items[1].number(), 150.0);
  EXPECT_TRUE(std::isnan(*data->items[2].number()));
  EXPECT_EQ(root.find("empty")->kind, YamlNode::Kind::Null);
  EXPECT_EQ(root.find("missing"), nullptr);
}

TEST(YamlTree, ReadsJson) {
  const YamlNode root = parseYamlTree("{\n  \"a\": [1, 2.5],\n  \"b\": {\"c\": \"x\"}\n}\n", "f.json");
  EXPECT_EQ(root.find("a")->items[1].number(), 2.5);
  EXPECT_EQ(root.find("b")->find("c")->scalar, "x");
}

TEST(YamlTree, NumbersAreUnquotedNumbersOnly) {
  const YamlNode root = parseYamlTree("a: \"5\"\nb: 5x\nc: 0x10\nd: +2\ne: -.inf\n", "f.yml");
  EXPECT_FALSE(root.find("a")->number());
  EXPECT_FALSE(root.find("b")->number());
  EXPECT_FALSE(root.find("c")->number());
  EXPECT_EQ(root.find("d")->number(), 2.0);
  EXPECT_EQ(root.find("e")->number(), -INFINITY);
}

TEST(YamlTree, RefusesNamingTheLine) {
  EXPECT_NE(failure("a: 1\nb: [1, 2\n").find("f.yml:"), std::string::npos);
  EXPECT_NE(failure("a: 1\n\tb: 2\n").find("malformed YAML"), std::string::npos);
  EXPECT_NE(failure("a: &x 1\nb: *x\n").find("anchor"), std::string::npos);
  EXPECT_NE(failure("a: 1\n---\na: 2\n").find("f.yml:2: more than one YAML document"), std::string::npos)
      << failure("a: 1\n---\na: 2\n");
  EXPECT_NE(failure("? [1]\n: 2\n").find("not a plain name"), std::string::npos);
  EXPECT_NE(failure(std::string(100, '[') + std::string(100, ']')).find("nested deeper than 32"),
            std::string::npos);
  EXPECT_NE(failure("").find("empty YAML document"), std::string::npos);
  EXPECT_NE(failure("a: \x01\n").find("f.yml:1:"), std::string::npos);
}
