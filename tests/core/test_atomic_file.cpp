// Files written whole or not at all (core/atomic_file.hpp): the old file stays on any failure, write
// errors name the file, an output that is an input is refused. The small-filesystem cases run in a
// child process in a mount namespace of its own (a tmpfs of a few kilobytes); they are skipped, with
// a message, where the namespace cannot be made.
#include <sched.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "refusals.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;
using natlm::AppendFile;
using natlm::AtomicFile;
using natlm::WriteError;
using natlm::testsupport::ScratchDir;

namespace {

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Names in `dir` other than `keep` (a temporary left behind).
std::vector<std::string> othersIn(const fs::path& dir, const std::string& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != keep) out.push_back(e.path().filename().string());
  return out;
}

}  // namespace

TEST(AtomicFile, ReplacesTheTargetOnlyOnCommit) {
  const ScratchDir dir;
  const std::string path = dir.write("ring.yml", "old");
  {
    AtomicFile f(path);
    f.stream() << "new content";
    EXPECT_EQ(readAll(path), "old") << "the target changed before commit";
    ASSERT_FALSE(f.temporary().empty());
    EXPECT_EQ(fs::path(f.temporary()).parent_path(), fs::path(path).parent_path());
    EXPECT_EQ(fs::path(f.temporary()).extension(), ".yml") << f.temporary();
    f.commit();
  }
  EXPECT_EQ(readAll(path), "new content");
  EXPECT_TRUE(othersIn(dir.path(), "ring.yml").empty());
}

TEST(AtomicFile, AnExceptionBeforeCommitLeavesTheOldFileAndNoTemporary) {
  const ScratchDir dir;
  const std::string path = dir.write("results.jsonl", "old line\n");
  try {
    AtomicFile f(path);
    f.stream() << "half a line";
    throw std::runtime_error("a failure on the way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(readAll(path), "old line\n");
  EXPECT_TRUE(othersIn(dir.path(), "results.jsonl").empty());
}

TEST(AtomicFile, KeepsTheModeOfTheFileItReplaces) {
  const ScratchDir dir;
  const std::string path = dir.write("x.csv", "a");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  natlm::writeFileAtomic(path, std::string("b"));
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  const mode_t mask = ::umask(0022);  // a new file: 0666 less the umask
  natlm::writeFileAtomic(dir.file("new.csv"), std::string("c"));
  ::umask(mask);
  EXPECT_EQ(fs::status(dir.file("new.csv")).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
}

TEST(AtomicFile, FollowsASymbolicLinkAndReplacesWhatItPointsTo) {
  const ScratchDir dir;
  const std::string real = dir.write("real.yml", "old");
  fs::create_symlink(real, dir.path() / "link.yml");
  natlm::writeFileAtomic(dir.file("link.yml"), std::string("new"));
  EXPECT_TRUE(fs::is_symlink(dir.path() / "link.yml"));
  EXPECT_EQ(readAll(real), "new");
}

TEST(AtomicFile, AMissingFolderOrAFolderAsTargetIsNamed) {
  const ScratchDir dir;
  for (const std::string& bad : {dir.file("no/such/folder/x.csv"), dir.str()}) {
    try {
      natlm::writeFileAtomic(bad, std::string("x"));
      ADD_FAILURE() << "wrote " << bad;
    } catch (const WriteError& e) {
      natlm::testsupport::noteRefusal(e.what());
      EXPECT_EQ(e.path(), bad);
      EXPECT_EQ(std::string(e.what()).rfind(bad + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(AtomicFile, DevFullFailsNamingItAndDevNullWorks) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  try {
    natlm::writeFileAtomic("/dev/full", std::string(100, 'x'));
    ADD_FAILURE() << "a write to /dev/full passed";
  } catch (const WriteError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full")) << "/dev/full was replaced";
  EXPECT_NO_THROW(natlm::writeFileAtomic("/dev/null", std::string(100, 'x')));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  AppendFile log("/dev/full");
  EXPECT_THROW(log.write("a pose line\n"), WriteError);
}

TEST(AtomicFile, AppendFileAppendsAndTruncatesOnRequest) {
  const ScratchDir dir;
  const std::string path = dir.write("poses.jsonl", "line 1\n");
  {
    AppendFile f(path);
    f.write("line 2\n");
    f.sync();
  }
  EXPECT_EQ(readAll(path), "line 1\nline 2\n");
  {
    AppendFile f(path, true);
    f.write("fresh\n");
  }
  EXPECT_EQ(readAll(path), "fresh\n");
  EXPECT_THROW(AppendFile(dir.file("no/such/x.log")), WriteError);
}

TEST(AtomicFile, AnOutputThatIsAnInputIsRefused) {
  const ScratchDir dir;
  const std::string in = dir.write("d/frames.csv", "image\n");
  fs::create_hard_link(in, dir.path() / "hard.csv");
  fs::create_symlink(in, dir.path() / "soft.csv");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir.path());
  for (const std::string& out : {in, dir.file("hard.csv"), dir.file("soft.csv"),
                                 std::string("d/../d/frames.csv"), std::string("./d/frames.csv")}) {
    try {
      natlm::refuseOutputOverInput(out, {"other.yml", in}, "--out");
      ADD_FAILURE() << out << " was not refused";
    } catch (const natlm::InputError& e) {
      natlm::testsupport::noteRefusal(e.what());
      EXPECT_NE(std::string(e.what()).find("--out"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(out), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(natlm::refuseOutputOverInput("d/results.jsonl", {in}, "--out"));
  EXPECT_NO_THROW(natlm::refuseOutputOverInput("/dev/null", {in, "/dev/null"}, "--out"));
  fs::current_path(cwd);
  EXPECT_EQ(readAll(in), "image\n");
}

namespace {

/// Runs `body` in a child process inside a mount namespace of its own with a tmpfs of `size_kib` at
/// `mountpoint`. Returns the child's exit code, or -1 when the namespace cannot be made.
int inSmallFilesystem(const fs::path& mountpoint, int size_kib, int (*body)(const fs::path&)) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const uid_t uid = ::getuid();
    const gid_t gid = ::getgid();
    bool ok = ::unshare(CLONE_NEWNS) == 0;
    if (!ok && ::unshare(CLONE_NEWUSER | CLONE_NEWNS) == 0) {  // (not root: as root of a user namespace)
      std::ofstream("/proc/self/setgroups") << "deny";
      std::ofstream("/proc/self/uid_map") << "0 " << uid << " 1";
      std::ofstream("/proc/self/gid_map") << "0 " << gid << " 1";
      ok = true;
    }
    if (!ok || ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) ::_exit(99);
    const std::string opts = "size=" + std::to_string(size_kib) + "k";
    if (::mount("tmpfs", mountpoint.c_str(), "tmpfs", 0, opts.c_str()) != 0) ::_exit(99);
    ::_exit(body(mountpoint));
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status)) return 98;
  return WEXITSTATUS(status) == 99 ? -1 : WEXITSTATUS(status);
}

// In the child: an old file, the filesystem filled up to a few KiB, then a write of 64 KiB must fail
// naming the file, leave the old content and no temporary.
int fillAndWrite(const fs::path& dir) {
  const fs::path target = dir / "ring.yml";
  natlm::writeFileAtomic(target.string(), std::string("old ring\n"));
  {
    std::ofstream filler(dir / "filler", std::ios::binary);
    const std::string block(1024, 'f');
    for (int i = 0; i < 4096 && filler; ++i) filler << block;
  }
  fs::resize_file(dir / "filler", fs::file_size(dir / "filler") - 8 * 1024);
  try {
    natlm::writeFileAtomic(target.string(), std::string(64 * 1024, 'n'));
    return 10;  // a write larger than the space left passed
  } catch (const WriteError& e) {
    natlm::testsupport::noteRefusal(e.what());
    if (std::string(e.what()).find(target.string()) == std::string::npos) return 11;
  }
  if (readAll(target) != "old ring\n") return 12;
  if (othersIn(dir, "ring.yml").size() != 1) return 13;                 // (only the filler)
  natlm::writeFileAtomic(target.string(), std::string(2 * 1024, 's'));  // a small one still fits
  if (readAll(target) != std::string(2 * 1024, 's')) return 14;
  return 0;
}

}  // namespace

TEST(AtomicFile, AFullSmallFilesystemKeepsTheOldFile) {
  const ScratchDir dir;
  fs::create_directories(dir.path() / "small");
  const int rc = inSmallFilesystem(dir.path() / "small", 256, fillAndWrite);
  if (rc < 0)
    GTEST_SKIP() << "cannot make a mount namespace with a tmpfs here (needs root or user namespaces)";
  EXPECT_EQ(rc, 0) << "10: a write past the free space passed; 11: the error did not name the file; 12: the "
                      "old file changed; 13: a temporary was left; 14: a small write afterwards failed";
}
