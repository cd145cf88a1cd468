// The per-test scratch folder (tests/support/scratch.hpp): unique, fresh, removed on success.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "scratch.hpp"

namespace fs = std::filesystem;

TEST(Scratch, NamesBinaryTestAndProcessAndStartsEmpty) {
  const natlm::testsupport::ScratchDir dir;
  const std::string name = dir.path().filename().string();
  EXPECT_NE(name.find("test_core"), std::string::npos) << name;
  EXPECT_NE(name.find("Scratch.NamesBinaryTestAndProcessAndStartsEmpty"), std::string::npos) << name;
  EXPECT_NE(name.find(std::to_string(::getpid())), std::string::npos) << name;
  ASSERT_TRUE(fs::is_directory(dir.path()));
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(Scratch, TagsTellFoldersApartAndSuccessRemovesThem) {
  fs::path a_path, b_path;
  {
    const natlm::testsupport::ScratchDir a("a"), b("b/../x");
    a_path = a.path(), b_path = b.path();
    EXPECT_NE(a_path, b_path);
    EXPECT_EQ(b_path.parent_path(), a_path.parent_path()) << "a tag must not leave the folder";
    const std::string f = a.write("sub/file.txt", "hello");
    std::ifstream in(f);
    std::string s;
    in >> s;
    EXPECT_EQ(s, "hello");
  }
  EXPECT_FALSE(fs::exists(a_path));
  EXPECT_FALSE(fs::exists(b_path));
}

TEST(Scratch, AFreshFolderDropsWhatWasLeft) {
  fs::path p;
  {
    const natlm::testsupport::ScratchDir d("again");
    p = d.path();
    std::ofstream(d.path() / "old.txt") << "x";
    natlm::testsupport::ScratchDir again("again");
    EXPECT_FALSE(fs::exists(again.path() / "old.txt"));
  }
  EXPECT_FALSE(fs::exists(p));
}

TEST(Scratch, TestScratchIsOnePerTagAndGoesWithTheTest) {
  const auto& a = natlm::testsupport::testScratch("one");
  EXPECT_EQ(&a, &natlm::testsupport::testScratch("one"));
  EXPECT_NE(a.path(), natlm::testsupport::testScratch("two").path());
  EXPECT_TRUE(fs::is_directory(a.path()));
}

TEST(Scratch, TheLastTestsFoldersAreGone) {
  // Runs after the test above in one process (gtest's default order; under ctest each test is its
  // own process and the check is vacuous).
  const fs::path root = fs::temp_directory_path() / "natlm-test";
  const std::string prefix = "test_core.Scratch.TestScratchIsOnePerTagAndGoesWithTheTest." + std::to_string(::getpid());
  if (!fs::exists(root)) return;
  for (const auto& e : fs::directory_iterator(root))
    EXPECT_NE(e.path().filename().string().rfind(prefix, 0), 0u) << "left behind: " << e.path();
}
