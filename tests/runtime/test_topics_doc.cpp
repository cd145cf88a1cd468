// docs/topics.md's table of topics against the modules' own declarations: every topic a built
// plugin declares (natlm/...) is a row of the table with the same C++ type, and every row is a topic
// some module declares (rows whose type is "raw bytes" travel outside the module contract). The
// declarations come from the plugins themselves, loaded as a host loads them.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "natlm/runtime/plugin_library.hpp"

namespace {

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream s(row);
  std::string c;
  std::getline(s, c, '|');  // before the first bar
  while (std::getline(s, c, '|')) out.push_back(c);
  if (!out.empty() && out.back().find_first_not_of(" \t\r") == std::string::npos) out.pop_back();
  return out;
}

std::string firstCode(const std::string& cell) {
  static const std::regex code("`([^`]+)`");
  std::smatch m;
  return std::regex_search(cell, m, code) ? m[1].str() : "";
}

/// topic -> the C++ type cell of the first table whose header has "topic" and "C++ type".
std::map<std::string, std::string> documentedTopics() {
  std::ifstream in(std::string(NATLM_SOURCE_DIR) + "/docs/topics.md");
  std::map<std::string, std::string> out;
  std::string line;
  int type_col = -1;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      if (in_table) break;
      continue;
    }
    const auto c = cells(line);
    if (type_col < 0) {
      for (std::size_t i = 0; i < c.size(); ++i)
        if (c[0].find("topic") != std::string::npos && c[i].find("C++ type") != std::string::npos)
          type_col = static_cast<int>(i);
      continue;
    }
    in_table = true;
    if (c.size() <= static_cast<std::size_t>(type_col) || firstCode(c[0]).empty()) continue;  // the --- row
    out[firstCode(c[0])] = c[static_cast<std::size_t>(type_col)];
  }
  return out;
}

}  // namespace

TEST(TopicsDoc, TheTableIsWhatTheModulesDeclare) {
  const auto doc = documentedTopics();
  ASSERT_FALSE(doc.empty()) << "docs/topics.md: no table with the columns 'topic' and 'C++ type'";
  const auto plugins = natlm::runtime::listPlugins({NATLM_PLUGIN_DIR});
  ASSERT_GE(plugins.size(), 8u) << "the build's plugins are missing from " << NATLM_PLUGIN_DIR;
  std::set<std::string> declared;
  for (const auto& path : plugins) {
    const auto lib = natlm::runtime::PluginLibrary::load(path);
    const natlm::ModuleInfo& m = *lib->entry().info;
    for (const auto* ports : {&m.inputs, &m.outputs})
      for (const natlm::PortInfo& p : *ports) {
        const std::string topic(p.topic);
        if (topic.rfind("natlm/", 0) != 0) continue;  // a module-relative name, wired by remaps
        declared.insert(topic);
        const auto it = doc.find(topic);
        if (it == doc.end()) {
          ADD_FAILURE() << "module " << m.name << " declares " << topic << " (" << p.type
                        << "), which docs/topics.md does not list";
          continue;
        }
        EXPECT_EQ(firstCode(it->second), std::string(p.type))
            << "docs/topics.md gives " << topic << " another type than module " << m.name << " declares";
      }
  }
  for (const auto& [topic, type] : doc) {
    if (type.find("raw bytes") != std::string::npos) continue;
    EXPECT_TRUE(declared.count(topic)) << "docs/topics.md lists " << topic << ", which no module declares";
  }
}
