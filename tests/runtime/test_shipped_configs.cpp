// Every shipped config file (config/**.yml) loads through the code that reads it and holds no key
// that code does not know (Config::rejectUnknownKeys): the whole-file loaders, the runtime configs
// with each module they name (constructed from its config, its remaps checked against its ports),
// and the module configs no runtime config names. A new config file without a loader here fails.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "natlm/core/config.hpp"
#include "natlm/demo/demo_params.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/landmarks/params.hpp"
#include "natlm/mhkf/params.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/ring/ring_recorder.hpp"
#include "natlm/runtime/host.hpp"
#include "natlm/runtime/plugin_library.hpp"
#include "natlm/runtime/remap_check.hpp"
#include "natlm/sim/sim_config.hpp"
#include "natlm/sim/world.hpp"
#include "natlm/team/budget_limiter.hpp"
#include "natlm/team/team_auth.hpp"
#include "refusals.hpp"
#include "synthetic_ring.hpp"

using namespace natlm;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = fs::path(NATLM_SOURCE_DIR) / "config";

class ShippedConfigs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("natlm_shipped_configs_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    writeRing();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The heading module's config names a ring recorded on a field (data/ring.yml, not shipped): a
  // made-up one stands in.
  void writeRing() const { natlm::testsupport::writeSyntheticRing((dir_ / "ring.yml").string()); }

  // A copy of a module config whose keys are the shipped file's, its values the same but for paths:
  // the files it reads taken beside the original, the ones it writes moved into the scratch folder.
  fs::path scratchCopy(const fs::path& file) const {
    static const std::regex line(R"re(^(\s*)(\w+):(\s*)"([^"]*)"(.*)$)re");
    std::ifstream in(file);
    std::ostringstream out;
    std::string l;
    while (std::getline(in, l)) {
      std::smatch m;
      if (std::regex_match(l, m, line)) {
        const std::string key = m[2], value = m[4];
        std::string v = value;
        if (key == "ring")
          v = (dir_ / "ring.yml").string();
        else if (key == "out")
          v = (dir_ / "ring_out.yml").string();
        else if (key == "dir")
          v = (dir_ / "frames").string();
        else if (key == "record_dir" && !value.empty())
          v = (dir_ / "record").string();
        else if (key == "world" || (key.size() > 7 && key.substr(key.size() - 7) == "_config"))
          v = (file.parent_path() / value).lexically_normal().string();
        l = std::string(m[1]) + key + ":" + std::string(m[3]) + "\"" + v + "\"" + std::string(m[5]);
      }
      out << l << "\n";
    }
    const fs::path copy = dir_ / ("module_" + std::to_string(copies_++) + "_" + file.filename().string());
    std::ofstream(copy) << out.str();
    return copy;
  }

  // Constructs `plugin` from (a scratch copy of) `file`, then checks its keys and, if given, its remaps.
  std::size_t checkModule(const std::string& plugin, const fs::path& file,
                          const runtime::ModuleSpec* spec = nullptr, const std::string& where = "") {
    const Config c = Config::load(scratchCopy(file).string());
    auto loaded = runtime::createModule(plugin, {NATLM_PLUGIN_DIR}, c);
    if (spec != nullptr) runtime::checkRemaps(*spec, loaded.module->info(), where);
    try {
      return c.rejectUnknownKeys();
    } catch (const ConfigError& e) {
      natlm::testsupport::noteRefusal(e.what());
      throw ConfigError(file.string() + " (module " + plugin + "): " + e.what());
    }
  }

  fs::path dir_;
  mutable int copies_ = 0;
};

}  // namespace

TEST_F(ShippedConfigs, EveryKeyIsKnownToTheCodeThatReadsIt) {
  std::map<fs::path, std::size_t> checked;  // file -> keys checked
  const auto at = [](const char* rel) { return kRoot / rel; };
  {
    const Config c = Config::load(at("heading.yml").string());
    (void)heading::makeEstimator("default", &c);
    checked[at("heading.yml")] = c.rejectUnknownKeys();
  }
  {
    const Config c = Config::load(at("horizon.yml").string());
    (void)horizon::loadSamplerParams(c);
    checked[at("horizon.yml")] = c.rejectUnknownKeys();
  }
  {
    const Config c = Config::load(at("landmarks.yml").string());
    (void)landmarks::loadParams(c);
    checked[at("landmarks.yml")] = c.rejectUnknownKeys();
  }
  {
    const Config c = Config::load(at("mhkf.yml").string());
    (void)mhkf::loadParams(c);
    checked[at("mhkf.yml")] = c.rejectUnknownKeys();
  }
  {
    const Config c = Config::load(at("ring.yml").string());
    (void)ring::loadRecorderParams(c);
    checked[at("ring.yml")] = c.rejectUnknownKeys();
  }
  {
    const Config c = Config::load(at("dds/team.yml").string());
    (void)team::BudgetParams::fromConfig(c.section("budget"));
    checked[at("dds/team.yml")] = c.rejectUnknownKeys();
  }
  {
    const Config c = Config::load(at("dds/team_auth.yml").string());
    (void)team::loadTeamKey(c);
    checked[at("dds/team_auth.yml")] = c.rejectUnknownKeys();
  }
  // Loaders that open the file themselves (and refuse unknown keys there).
  (void)sim::loadSimParams(at("sim/sim.yml").string());
  checked[at("sim/sim.yml")] = Config::load(at("sim/sim.yml").string()).keyCount();
  (void)demo::DemoParams::load(at("demo/demo.yml").string());
  checked[at("demo/demo.yml")] = Config::load(at("demo/demo.yml").string()).keyCount();
  for (const auto& e : fs::directory_iterator(kRoot / "sim" / "worlds")) {
    if (e.path().extension() != ".yml") continue;
    (void)sim::loadWorld(e.path().string());
    checked[e.path()] = Config::load(e.path().string()).keyCount();
  }
  // Runtime configs (they name modules) and module configs.
  std::vector<fs::path> runtime_configs{at("demo/robot.yml")};
  for (const auto& e : fs::directory_iterator(kRoot / "runtime"))
    if (e.path().extension() == ".yml") runtime_configs.push_back(e.path());
  for (const fs::path& file : runtime_configs) {
    if (!Config::load(file.string()).has("modules")) continue;
    const runtime::HostConfig h = runtime::HostConfig::load(file.string());
    checked[file] = Config::load(file.string()).keyCount();
    for (std::size_t i = 0; i < h.modules.size(); ++i) {
      const auto& spec = h.modules[i];
      const std::string where = file.string() + ": modules[" + std::to_string(i) + "]";
      checked[spec.config] = checkModule(spec.plugin, spec.config, &spec, where);
    }
  }
  for (const auto& e : fs::directory_iterator(kRoot / "runtime")) {
    if (e.path().extension() != ".yml" || checked.count(e.path()) != 0) continue;
    // A module config no runtime config names: config/runtime/<plugin>.yml.
    checked[e.path()] = checkModule(e.path().stem().string(), e.path());
  }

  std::size_t total = 0, files = 0;
  for (const auto& e : fs::recursive_directory_iterator(kRoot)) {
    if (e.path().extension() != ".yml") continue;
    ++files;
    const auto it = checked.find(e.path());
    ASSERT_NE(it, checked.end()) << e.path() << ": no loader is checked for this shipped config";
    EXPECT_GT(it->second, 0u) << e.path();
    total += it->second;
  }
  std::cout << "shipped config keys checked: " << total << " in " << files << " files\n";
  RecordProperty("shipped_config_keys", static_cast<int>(total));
  EXPECT_GE(files, 20u);  // (22 when written: a folder lost would show)
}

TEST_F(ShippedConfigs, AMisspelledKeyInAShippedFileIsRefused) {
  // heading.yml with `defualt:` and a misspelled kernel_isa: the estimator refuses the file, naming
  // the line, the key and the nearest known one (before: the built-in values ran in silence).
  std::ifstream in(kRoot / "heading.yml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto section = text.find("\ndefault:");
  ASSERT_NE(section, std::string::npos);
  text.replace(section, 9, "\ndefualt:");
  const Config c = Config::fromString(text, "heading.yml");
  try {
    (void)heading::makeEstimator("default", &c);
    FAIL() << "a misspelled section was accepted";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("unknown key 'defualt' (nearest known key: 'default')"),
              std::string::npos)
        << e.what();
  }
  std::ifstream in2(kRoot / "heading.yml");
  std::string text2((std::istreambuf_iterator<char>(in2)), {});
  const auto isa = text2.find("kernel_isa:");
  ASSERT_NE(isa, std::string::npos);
  text2.replace(isa, 11, "kernel_iso:");
  const Config c2 = Config::fromString(text2, "heading.yml");
  try {
    (void)heading::makeEstimator("binning", &c2);  // any method checks the whole file
    FAIL() << "a misspelled key was accepted";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("'default.kernel_iso' (nearest known key: 'default.kernel_isa')"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ShippedConfigs, ARemapOfATopicTheModuleLacksIsRefused) {
  const fs::path runtime_dir = kRoot / "runtime";
  runtime::ModuleSpec spec;
  spec.name = "echo";
  spec.plugin = "echo";
  spec.remap = {{"inn", "natlm/heading"}};
  const Config c = Config::load((runtime_dir / "echo.yml").string());
  auto loaded = runtime::createModule("echo", {NATLM_PLUGIN_DIR}, c);
  try {
    runtime::checkRemaps(spec, loaded.module->info(), "run.yml: modules[1]");
    FAIL() << "a remap of a topic the module does not have was accepted";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(
        std::string(e.what()).find("run.yml: modules[1].remap: 'from: inn' is not a topic of module 'echo'"),
        std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("nearest: 'in'"), std::string::npos) << e.what();
  }
  spec.remap = {{"in", "natlm/heading"}, {"out", "natlm/heading_echo"}};
  EXPECT_NO_THROW(runtime::checkRemaps(spec, loaded.module->info(), "run.yml: modules[1]"));
}

TEST_F(ShippedConfigs, AnUnknownKeyInARuntimeConfigIsRefused) {
  std::ifstream in(kRoot / "runtime" / "demo_local.yml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find("rate_hz: 30.0 }");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 15, "rate_hz: 30.0, budget_msec: 5 }");
  const fs::path path = dir_ / "demo_local.yml";
  std::ofstream(path) << text;
  try {
    (void)runtime::HostConfig::load(path.string());
    FAIL() << "budget_msec was accepted";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find(
                  "unknown key 'modules[0].budget_msec' (nearest known key: 'modules[0].budget_ms')"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string() + ":"), std::string::npos) << e.what();
  }
}
