// natlm::Config: required keys and ranges named in errors, and every shipped config file, mutated many
// ways, either loads or fails with a ConfigError naming its origin.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "mutate.hpp"
#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"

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
    EXPECT_NE(std::string(e.what()).find("test.yml: key 'missing'"), std::string::npos) << e.what();
  }
  try {
    (void)c.section("sec").number("x", 0.0, 0.1);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'sec.x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)c.section("a"), ConfigError);  // not a map
  EXPECT_THROW(Config::fromString("%YAML:1.0\n---\n- 1\n- 2\n", "list.yml"), ConfigError);
  EXPECT_THROW(Config::load("/nonexistent/natlm.yml"), ConfigError);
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
        ASSERT_NE(std::string(e.what()).find("mutated.yml"), std::string::npos) << e.what();
      }
    }
  }
  EXPECT_GE(files, 5);
}
