// The strict JSON parser: valid documents, escapes, and hostile input.
#include <gtest/gtest.h>

#include <string>

#include "natlm/eval/json.hpp"
#include "refusals.hpp"

namespace natlm::eval {
namespace {

TEST(Json, ParsesScalarsArraysObjects) {
  const JsonValue v =
      parseJson(R"( {"a": [1, -2.5e2, 0.125, true, false, null], "b": {"c": "x"}, "d": []} )");
  ASSERT_TRUE(v.isObject());
  ASSERT_EQ(v.keys().size(), 3u);
  const auto& a = v.find("a")->array();
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(a[0].number(), 1.0);
  EXPECT_EQ(a[1].number(), -250.0);
  EXPECT_EQ(a[2].number(), 0.125);
  EXPECT_TRUE(a[3].boolean());
  EXPECT_FALSE(a[4].boolean());
  EXPECT_TRUE(a[5].isNull());
  EXPECT_EQ(v.find("b")->find("c")->string(), "x");
  EXPECT_TRUE(v.find("d")->array().empty());
  EXPECT_EQ(v.find("zz"), nullptr);
}

TEST(Json, DecodesEscapesAndUtf8) {
  const JsonValue v = parseJson(R"("q\" b\\ s\/ \b\f\n\r\t \u0041\u00e9\u20ac\ud83d\ude00")");
  EXPECT_EQ(v.string(), "q\" b\\ s/ \b\f\n\r\t A\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80");
  EXPECT_EQ(parseJson("\"caf\xC3\xA9\"").string(), "caf\xC3\xA9");  // raw UTF-8 passes through
}

TEST(Json, RejectsBadEscapesAndStrings) {
  EXPECT_THROW(parseJson(R"("\x")"), JsonError);
  EXPECT_THROW(parseJson(R"("\u12")"), JsonError);
  EXPECT_THROW(parseJson(R"("\ud83d")"), JsonError);       // lone high surrogate
  EXPECT_THROW(parseJson(R"("\ude00")"), JsonError);       // lone low surrogate
  EXPECT_THROW(parseJson("\"tab\there\""), JsonError);     // raw control character
  EXPECT_THROW(parseJson("\"\xC0\xAF\""), JsonError);      // overlong UTF-8
  EXPECT_THROW(parseJson("\"\xED\xA0\x80\""), JsonError);  // UTF-8 surrogate
  EXPECT_THROW(parseJson("\"\xFF\xFE\""), JsonError);      // garbage bytes
  EXPECT_THROW(parseJson("\"abc"), JsonError);             // unterminated
}

TEST(Json, RejectsNonJsonNumbers) {
  for (const char* bad : {"NaN", "nan", "Infinity", "-Infinity", "+1", "01", "1.", ".5", "1e", "1e+", "-",
                          "0x10", "1.5.2", "--1"})
    EXPECT_THROW(parseJson(bad), JsonError) << bad;
  EXPECT_THROW(parseJson("1e400"), JsonError);  // overflows a double
  EXPECT_THROW(parseJson("-1e309"), JsonError);
  EXPECT_EQ(parseJson("1e-400").number(), 0.0);  // underflow is just 0
  EXPECT_EQ(parseJson("-0").number(), 0.0);
  EXPECT_EQ(parseJson("123e-400").number(), 0.0);
  EXPECT_EQ(parseJson("0." + std::string(400, '0') + "1").number(), 0.0);
  EXPECT_THROW(parseJson("1" + std::string(400, '0') + "e-10"), JsonError);  // still 1e390
  EXPECT_EQ(parseJson("1" + std::string(400, '0') + "e-398").number(), 100.0);
  EXPECT_EQ(parseJson("123456789012345678901234567890").number(), 1.2345678901234568e29);
}

TEST(Json, RejectsTruncatedAndTrailing) {
  for (const char* bad : {"", "   ", "{", "[", "[1,", "[1 2]", "{\"a\"}", "{\"a\":}", "{\"a\":1,}", "[1,]",
                          "{\"a\":1", "tru", "nul", "{} {}", "[1] x", "{1: 2}", "{'a': 1}"})
    EXPECT_THROW(parseJson(bad), JsonError) << "'" << bad << "'";
}

TEST(Json, NumberArraysAreCompactAndStillGeneric) {
  const JsonValue a = parseJson("[1, 2.5, -3]");
  ASSERT_TRUE(a.isNumberArray());
  EXPECT_EQ(a.numbers(), (std::vector<double>{1.0, 2.5, -3.0}));
  EXPECT_EQ(a.arraySize(), 3u);
  ASSERT_EQ(a.array().size(), 3u);  // the generic form on demand
  EXPECT_EQ(a.array()[1].number(), 2.5);
  const JsonValue m = parseJson("[1, \"x\", 3]");
  EXPECT_FALSE(m.isNumberArray());
  ASSERT_EQ(m.arraySize(), 3u);
  EXPECT_EQ(m.array()[0].number(), 1.0);
  EXPECT_EQ(m.array()[1].string(), "x");
  EXPECT_FALSE(parseJson("[]").isNumberArray());
  EXPECT_EQ(parseJson("[]").arraySize(), 0u);
}

TEST(Json, RejectsDuplicateKeys) { EXPECT_THROW(parseJson(R"({"a": 1, "a": 2})"), JsonError); }

TEST(Json, DepthLimitStopsDeepNesting) {
  JsonLimits lim;
  lim.max_depth = 8;
  EXPECT_NO_THROW(parseJson(std::string(8, '[') + std::string(8, ']'), lim));
  EXPECT_THROW(parseJson(std::string(9, '[') + std::string(9, ']'), lim), JsonError);
  // A million brackets must fail cleanly at the default limit, not overflow the stack.
  const std::string deep(1000000, '[');
  try {
    parseJson(deep);
    FAIL() << "deep nesting accepted";
  } catch (const JsonError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_EQ(e.offset(), 64u);  // the 65th '[' is the first one too deep
  }
}

TEST(Json, SizeAndItemLimits) {
  JsonLimits lim;
  lim.max_bytes = 10;
  EXPECT_THROW(parseJson("[1,2,3,4,5,6]", lim), JsonError);
  lim = JsonLimits{};
  lim.max_items = 3;
  EXPECT_NO_THROW(parseJson("[1,2,3]", lim));
  EXPECT_THROW(parseJson("[1,2,3,4]", lim), JsonError);
}

TEST(Json, ErrorNamesTheOffset) {
  try {
    parseJson("[1, 2, x]");
    FAIL();
  } catch (const JsonError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_EQ(e.offset(), 7u);
    EXPECT_NE(std::string(e.what()).find("byte 7"), std::string::npos);
  }
}

}  // namespace
}  // namespace natlm::eval
