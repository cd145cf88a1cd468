// Failed writes fail: the commands that write files exit 1 naming the file when the write cannot be
// completed (/dev/full; a small filesystem filled up, in a mount namespace of the test's own) and
// leave an old file of that name as it was; an output that is one of the inputs is refused.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "fixture.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct RunResult {
  int rc = -1;
  std::string log;
};

/// Runs `natlm <args>` (with the source tree's configs where the command takes them), output kept.
RunResult runNatlm(const fs::path& d, const std::string& args, bool config = true) {
  const std::string log = (d / "run.log").string();
  const std::string cmd = std::string(NATLM_BINARY_DIR) + "/bin/natlm " + args +
                          (config ? " --config-dir " + std::string(NATLM_SOURCE_DIR) + "/config" : "") +
                          " > " + log + " 2>&1";
  const int st = std::system(cmd.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(log)};
}

/// The stripes fixture with two frames to localise, a ring and a results file built from it.
fs::path fixtureWithRing(const std::string& tag) {
  const auto d = natlm::test::tempDir(tag);
  natlm::test::writeYaml(d);
  natlm::test::writeRingFrames(d);
  cv::imwrite((d / "images/f0.png").string(), natlm::test::stripes(30.0));
  cv::imwrite((d / "images/f1.png").string(), natlm::test::stripes(200.0));
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1,centre_heading_deg\n"
                                     "images/f0.png,0,119.5,319,119.5,30\n"
                                     "images/f1.png,0,119.5,319,119.5,200\n";
  const RunResult r =
      runNatlm(d, "ring build --dataset " + d.string() + " --out " + (d / "ring.yml").string());
  EXPECT_EQ(r.rc, 0) << r.log;
  const RunResult l = runNatlm(d, "locate --dataset " + d.string() + " --ring " + (d / "ring.yml").string() +
                                      " --out " + (d / "results.jsonl").string());
  EXPECT_EQ(l.rc, 0) << l.log;
  return d;
}

}  // namespace

TEST(WriteFaults, DevFullExitsOneNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const fs::path d = fixtureWithRing("devfull");
  const std::string ds = d.string(), ring = (d / "ring.yml").string();
  const std::pair<std::string, bool> commands[] = {
      {"ring build --dataset " + ds + " --out /dev/full", true},
      {"ring build --dataset " + ds + " --out " + (d / "r2.yml").string() + " --picture /dev/full", true},
      {"ring show --ring " + ring + " --out /dev/full", false},
      {"locate --dataset " + ds + " --ring " + ring + " --out /dev/full", true},
      {"evaluate --dataset " + ds + " --results " + (d / "results.jsonl").string() + " --json /dev/full",
       false},
      {"sim world --preset lab --out /dev/full", false},
  };
  for (const auto& [args, config] : commands) {
    const RunResult r = runNatlm(d, args, config);
    EXPECT_EQ(r.rc, 1) << args << "\n" << r.log;
    EXPECT_NE(r.log.find("/dev/full"), std::string::npos) << args << "\n" << r.log;
    EXPECT_EQ(r.log.find("wrote /dev/full"), std::string::npos) << args << "\n" << r.log;
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(WriteFaults, AnOutputThatIsAnInputIsRefusedAndLeftAlone) {
  const fs::path d = fixtureWithRing("overinput");
  const std::string ds = d.string(), ring = (d / "ring.yml").string();
  const std::string frames = slurp(d / "frames.csv"), ring_text = slurp(ring);
  const std::string image = slurp(d / "images/f0.png");
  const std::pair<std::string, std::string> commands[] = {
      {"locate --dataset " + ds + " --ring " + ring + " --out " + (d / "frames.csv").string(), "frames.csv"},
      {"locate --dataset " + ds + " --ring " + ring + " --out " + ring, "ring.yml"},
      {"locate --dataset " + ds + " --ring " + ring + " --out " + ds + "/./images/../dataset.yml",
       "dataset.yml"},
      {"ring build --dataset " + ds + " --out " + (d / "ring_frames.csv").string(), "ring_frames.csv"},
      {"ring build --dataset " + ds + " --out " + (d / "r3.yml").string() + " --picture " +
           (d / "images/f0.png").string(),
       "f0.png"},
  };
  for (const auto& [args, named] : commands) {
    const RunResult r = runNatlm(d, args);
    EXPECT_EQ(r.rc, 1) << args << "\n" << r.log;
    EXPECT_NE(r.log.find("is an input of this command"), std::string::npos) << args << "\n" << r.log;
    EXPECT_NE(r.log.find(named), std::string::npos) << args << "\n" << r.log;
  }
  EXPECT_EQ(slurp(d / "frames.csv"), frames);
  EXPECT_EQ(slurp(ring), ring_text);
  EXPECT_EQ(slurp(d / "images/f0.png"), image);
  EXPECT_FALSE(fs::exists(d / "r3.yml")) << "the ring was written before the picture was refused";
}

TEST(WriteFaults, AFullSmallFilesystemKeepsTheOldRingAndResults) {
  // In a mount namespace of its own (as root: unshare --mount; otherwise as root of a user
  // namespace), a tmpfs four times a ring's size holds an old ring and old results (each with a
  // last line of its own), then is filled up to half a ring's size (for ring build) and to half the
  // results' size (for locate): both must exit 1 naming the file, and both old files must stay byte
  // for byte, with no temporary left.
  const fs::path d = fixtureWithRing("smallfs");
  const fs::path small = d / "small";
  fs::create_directories(small);
  const auto ring_size = static_cast<long>(fs::file_size(d / "ring.yml"));
  const auto results_size = static_cast<long>(fs::file_size(d / "results.jsonl"));
  const std::string unshare = ::geteuid() == 0 ? "unshare --mount" : "unshare --mount --map-root-user";
  const std::string mount = "mount --make-rprivate / && mount -t tmpfs -o size=" +
                            std::to_string(4 * (ring_size + results_size) / 1024 + 16) + "k tmpfs " +
                            small.string();
  if (std::system((unshare + " sh -c '" + mount + "' > /dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "cannot make a mount namespace with a tmpfs here (" << unshare << " failed)";
  const std::string natlm = std::string(NATLM_BINARY_DIR) + "/bin/natlm";
  const std::string cfg = " --config-dir " + std::string(NATLM_SOURCE_DIR) + "/config";
  const std::string s = small.string(), ds = d.string();
  std::ofstream(d / "full.sh") << "set -u\n"
                               << mount << " || exit 90\n"
                               << "{ cat " << ds << "/ring.yml; echo '# old'; } > " << s << "/ring.yml\n"
                               << "{ cat " << ds << "/results.jsonl; echo '{}'; } > " << s
                               << "/results.jsonl\n"
                               << "cp " << s << "/ring.yml " << ds << "/old_ring.yml; cp " << s
                               << "/results.jsonl " << ds << "/old_results.jsonl\n"
                               << "dd if=/dev/zero of=" << s << "/filler bs=4096 2>/dev/null\n"
                               << "truncate -s -" << ring_size / 2 << " " << s << "/filler\n"
                               << natlm << " ring build --dataset " << ds << " --out " << s << "/ring.yml"
                               << cfg << " > " << ds << "/ring_full.log 2>&1; echo $? > " << ds
                               << "/ring_full.rc\n"
                               << "dd if=/dev/zero of=" << s << "/filler2 bs=4096 2>/dev/null\n"
                               << "truncate -s -" << results_size / 2 << " " << s << "/filler2\n"
                               << natlm << " locate --dataset " << ds << " --ring " << ds
                               << "/ring.yml --out " << s << "/results.jsonl" << cfg << " > " << ds
                               << "/locate_full.log 2>&1; echo $? > " << ds << "/locate_full.rc\n"
                               << "cmp -s " << s << "/ring.yml " << ds << "/old_ring.yml || exit 91\n"
                               << "cmp -s " << s << "/results.jsonl " << ds
                               << "/old_results.jsonl || exit 92\n"
                               << "[ $(ls -A " << s << " | wc -l) -eq 4 ] || { ls -A " << s
                               << "; exit 93; }\n";
  const int st = std::system((unshare + " sh " + (d / "full.sh").string()).c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 0)
      << "91: the old ring changed; 92: the old results changed; 93: a temporary was left";
  const std::string ring_log = slurp(d / "ring_full.log"), locate_log = slurp(d / "locate_full.log");
  EXPECT_EQ(slurp(d / "ring_full.rc"), "1\n") << ring_log;
  EXPECT_NE(ring_log.find(s + "/ring.yml"), std::string::npos) << ring_log;
  EXPECT_NE(ring_log.find("No space left"), std::string::npos) << ring_log;
  EXPECT_EQ(slurp(d / "locate_full.rc"), "1\n") << locate_log;
  EXPECT_NE(locate_log.find(s + "/results.jsonl"), std::string::npos) << locate_log;
  std::printf(
      "small filesystem: ring build -> %s\nsmall filesystem: locate -> %s\n",
      ring_log.substr(ring_log.rfind("error") == std::string::npos ? 0 : ring_log.rfind("error")).c_str(),
      locate_log.substr(locate_log.rfind("error") == std::string::npos ? 0 : locate_log.rfind("error"))
          .c_str());
}
