// natlm::Config: required keys and ranges named in errors (with the line), unknown keys refused with
// the nearest known one, booleans, comments, duplicates; every shipped config file, mutated many
// ways, either loads or fails with a ConfigError naming its origin.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>

#include "mutate.hpp"
#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/core/nearest.hpp"
#include "refusals.hpp"

using natlm::Config;
using natlm::ConfigError;

TEST(Config, MissingAndOutOfRangeKeysAreNamed) {
  const Config c =
      Config::fromString("%YAML:1.0\n---\na: 3\nb: [1, 2]\nsec:\n  x: 0.5\nflag: 1\n", "test.yml");
  EXPECT_EQ(c.integer("a", 0, 10), 3);
  EXPECT_EQ(c.numbers("b").size(), 2u);
  EXPECT_DOUBLE_EQ(c.section("sec").number("x", 0.0, 1.0), 0.5);
  EXPECT_TRUE(c.boolean("flag"));
  try {
    (void)c.number("missing", 0.0, 1.0);
    FAIL();
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("test.yml: key 'missing'"), std::string::npos) << e.what();
  }
  try {
    (void)c.section("sec").number("x", 0.0, 0.1);
    FAIL();
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("test.yml:6: key 'sec.x' = 0.5 is outside"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)c.section("a"), ConfigError);  // not a map
  EXPECT_THROW(Config::fromString("%YAML:1.0\n---\n- 1\n- 2\n", "list.yml"), ConfigError);
  EXPECT_THROW(Config::load("/nonexistent/natlm.yml"), ConfigError);
}

namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    return e.what();
  }
  return "<no error>";
}
}  // namespace

TEST(Config, UnknownKeysAreNamedWithLineAndNearestKnownKey) {
  const std::string yaml =
      "%YAML:1.0\n---\nbins: 360\ndefualt:\n  work_bins: 180\nbinning:\n  regions: 36\n  kernel_iso: sse2\n";
  const Config c = Config::fromString(yaml, "heading.yml");
  (void)c.integer("bins", 8, 3600);
  EXPECT_FALSE(c.has("default"));  // the misspelled section is not found...
  const Config b = c.section("binning");
  (void)b.integer("regions", 2, 3600);
  (void)b.stringOr("kernel_isa", "auto");
  // ...and the check names both the misspelled section and the misspelled key in a section.
  const std::string e = errorOf([&] { c.rejectUnknownKeys(); });
  EXPECT_NE(e.find("heading.yml:4: unknown key 'defualt' (nearest known key: 'default')"), std::string::npos)
      << e;
  EXPECT_NE(
      e.find("heading.yml:8: unknown key 'binning.kernel_iso' (nearest known key: 'binning.kernel_isa')"),
      std::string::npos)
      << e;
  // A section alone checks only its own keys.
  EXPECT_NE(errorOf([&] { b.rejectUnknownKeys(); }).find("kernel_iso"), std::string::npos);
  // Read everything (the section's key too): nothing is unknown; the count covers every depth.
  (void)c.has("defualt");
  (void)c.section("defualt").integer("work_bins", 1, 1000);
  (void)b.has("kernel_iso");
  EXPECT_EQ(c.rejectUnknownKeys(), 6u);
  EXPECT_EQ(c.keyCount(), 6u);
}

TEST(Config, ListsOfMapsAreCheckedItemByItem) {
  const Config c = Config::fromString(
      "modules:\n  - { name: a, rate_hz: 30 }\n  - { name: b, rate_hz: 10, budget_msec: 5 }\n", "run.yml");
  for (const Config& m : c.sections("modules")) {
    (void)m.string("name");
    (void)m.number("rate_hz", 0.0, 100.0);
    (void)m.numberOr("budget_ms", 0.0, 0.0, 1e6);
  }
  const std::string e = errorOf([&] { c.rejectUnknownKeys(); });
  EXPECT_NE(
      e.find("run.yml:3: unknown key 'modules[1].budget_msec' (nearest known key: 'modules[1].budget_ms')"),
      std::string::npos)
      << e;
  EXPECT_NE(errorOf([&] {
              (void)c.sections("modules")[0].number("missing", 0, 1);
            }).find("run.yml: key 'modules[0].missing' is missing"),
            std::string::npos);
  EXPECT_THROW((void)Config::fromString("m: [1, 2]\n").sections("m"), ConfigError);  // not maps
}

TEST(Config, BooleansCommentsAndDuplicates) {
  const Config c = Config::fromString(
      "%YAML:1.0\n---\na: true\nb: false   # off\nc: 1\nd: 0\ne: True\nf: 2\ng: yes\nh: \"true\"\n"
      "kernel_isa: sse2   # a comment after an unquoted string\nq: \"a # b\"  # quoted: the # is text\n",
      "b.yml");
  EXPECT_TRUE(c.boolean("a"));
  EXPECT_FALSE(c.boolean("b"));
  EXPECT_TRUE(c.boolean("c"));
  EXPECT_FALSE(c.boolean("d"));
  EXPECT_TRUE(c.boolean("e"));
  for (const char* k : {"f", "g", "h"})
    EXPECT_NE(errorOf([&] { (void)c.boolean(k); }).find("must be true/false (or 1/0)"), std::string::npos)
        << k;
  EXPECT_TRUE(c.booleanOr("absent", true));
  EXPECT_EQ(c.string("kernel_isa"), "sse2");
  EXPECT_EQ(c.string("q"), "a # b");
  // Numbers are plain scalars: a quoted number is a string.
  EXPECT_NE(errorOf([&] {
              (void)Config::fromString("n: \"3\"\n", "n.yml").integer("n", 0, 9);
            }).find("must be an integer"),
            std::string::npos);
  EXPECT_EQ(Config::fromString("n: 3\n").integer("n", 0, 9), 3);
  EXPECT_THROW((void)Config::fromString("n: 3.5\n").integer("n", 0, 9), ConfigError);
  EXPECT_DOUBLE_EQ(Config::fromString("n: 1e-4\n").number("n", 0, 1), 1e-4);
  // A key written twice in one map is refused at load, naming both lines.
  EXPECT_NE(errorOf([] {
              (void)Config::fromString("s:\n  x: 1\n  x: 2\n", "d.yml");
            }).find("d.yml:3: key 's.x' appears twice in its map (first at line 2)"),
            std::string::npos);
  // A syntax error names its line.
  EXPECT_NE(errorOf([] { (void)Config::fromString("a: [1,\nb: 2\n", "s.yml"); }).find("s.yml:"),
            std::string::npos);
  // Lists of strings; a single string is a list of one.
  const Config l = Config::fromString("one: a.xml\nmany: [a.xml, \"b.xml\"]\nbad: [[1]]\n");
  EXPECT_EQ(l.strings("one"), std::vector<std::string>{"a.xml"});
  EXPECT_EQ(l.strings("many"), (std::vector<std::string>{"a.xml", "b.xml"}));
  EXPECT_THROW((void)l.strings("bad"), ConfigError);
}

TEST(Config, NearestWordByEditDistance) {
  EXPECT_EQ(natlm::editDistance("default", "default"), 0);
  EXPECT_EQ(natlm::editDistance("defualt", "default"), 1);  // a transposition
  EXPECT_EQ(natlm::editDistance("kernel_iso", "kernel_isa"), 1);
  EXPECT_EQ(natlm::editDistance("", "abc"), 3);
  EXPECT_EQ(natlm::nearestWord("budget_msec", {"rate_hz", "budget_ms", "name"}), "budget_ms");
  EXPECT_EQ(natlm::nearestWord("x", {}), "");
}

TEST(Config, PathsAreTakenBesideTheConfigFile) {
  // A relative path names a file beside the config (in a section too); an absolute one is kept.
  const Config c = Config::fromString(
      "%YAML:1.0\n---\nrel: \"../horizon.yml\"\nabs: \"/opt/natlm/ring.yml\"\nsec:\n  r: \"sub/x.yml\"\n",
      "/etc/natlm/runtime/heading.yml");
  EXPECT_EQ(c.path("rel"), "/etc/natlm/horizon.yml");
  EXPECT_EQ(c.path("abs"), "/opt/natlm/ring.yml");
  EXPECT_EQ(c.section("sec").path("r"), "/etc/natlm/runtime/sub/x.yml");
  EXPECT_THROW((void)c.path("missing"), ConfigError);
}

TEST(Config, MutatedShippedConfigsLoadOrNameTheirOrigin) {
  static const std::string alphabet = ":,[]-.e0123456789 \n\"#ab";
  std::mt19937 rng(3);
  const std::filesystem::path dir(NATLM_SOURCE_DIR "/config");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yml") continue;
    ++files;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    for (int i = 0; i < 150; ++i) {
      const std::string s = natlm::testsupport::mutate(text, rng, alphabet);
      try {
        const Config c = Config::fromString(s, "mutated.yml");
        (void)c.has("bins");
      } catch (const ConfigError& e) {
        natlm::testsupport::noteRefusal(e.what());
        ASSERT_NE(std::string(e.what()).find("mutated.yml"), std::string::npos) << e.what();
      }
    }
  }
  EXPECT_GE(files, 5);
}
