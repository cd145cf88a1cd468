// A ring file whose matrix headers lie is refused before any value is read; a ring path that is a
// FIFO is refused instead of blocking; sizes that do not fit an int are refused.
#include <sys/stat.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/ring/ring.hpp"
#include "refusals.hpp"
#include "scratch.hpp"
#include "synthetic.hpp"
#include "synthetic_ring.hpp"

using namespace natlm;

namespace {

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// loadRing's message for `text` written to a file in `dir`, or "loaded".
std::string loadMessage(const natlm::testsupport::ScratchDir& dir, const std::string& name,
                        const std::string& text) {
  const std::string p = dir.write(name, text);
  try {
    (void)ring::loadRing(p);
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    return e.what();
  }
  return "loaded";
}

}  // namespace

TEST(RingFileRefuses, LyingMatrixHeadersBeforeAllocating) {
  const natlm::testsupport::ScratchDir dir;
  const auto ring = test::ringOf(test::SegmentWorld::random(9, 12), 1.0, 3);
  const std::string good = dir.file("ring.yml");
  ring::saveRing(ring, good);
  const std::string text = slurp(good);
  struct Case {
    std::string name, from, to, expect;
  };
  const Case cases[] = {
      {"rows.yml", "rows: 3\n   cols: 360", "rows: 2000000\n   cols: 360",
       "field 'y': matrix header says 2000000x360"},
      {"cols.yml", "rows: 3\n   cols: 360", "rows: 3\n   cols: 1000000",
       "field 'y': matrix header says 3x1000000"},
      {"dt.yml", "dt: f", "dt: d", "matrix element type"},
      {"bins.yml", "bins: 360", "bins: 1e20", "field 'bins'"},
      {"rowsint.yml", "\nrows: 3", "\nrows: 3.5", "field 'bins'"},
      {"version.yml", "natlm_ring_version: 1", "natlm_ring_version: 1e300", "field 'natlm_ring_version'"},
  };
  for (const auto& c : cases) {
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from << " not in\n" << text.substr(0, 600);
    std::string bad = text;
    bad.replace(at, c.from.size(), c.to);
    const std::string msg = loadMessage(dir, c.name, bad);
    EXPECT_NE(msg.find(c.name), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.name << ": " << msg;
  }
  // The data shorter than the header says.
  std::string shortData = text;
  const auto y = shortData.find("y: !!opencv-matrix");
  ASSERT_NE(y, std::string::npos);
  const auto data = shortData.find("data: [ ", y);
  shortData.erase(data + 8, shortData.find(',', data) + 1 - (data + 8));
  EXPECT_NE(loadMessage(dir, "short.yml", shortData).find("matrix data holds 1079 values, expected 1080"),
            std::string::npos)
      << loadMessage(dir, "short.yml", shortData);
}

TEST(RingFileRefuses, AFifoInsteadOfBlocking) {
  const natlm::testsupport::ScratchDir dir;
  const std::string fifo = dir.file("ring.yml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    (void)ring::loadRing(fifo);
    FAIL() << "a FIFO loaded";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find(fifo + ": ring file is not a regular file"), std::string::npos)
        << e.what();
  }
}

TEST(RingFileRefuses, AGzipRingIsCheckedAsAPlainOne) {
  // A ring saved gzip'ed loads back the same; gzip'ed malformed YAML (a tab where YAML allows none,
  // control characters) is refused naming the file; a truncated archive is refused as corrupt.
  const natlm::testsupport::ScratchDir dir;
  const ring::Ring r = natlm::testsupport::syntheticRing();
  const std::string gz = dir.file("ring.yml.gz");
  ring::saveRing(r, gz);
  const ring::Ring back = ring::loadRing(gz);
  EXPECT_EQ(back.bins, r.bins);
  EXPECT_EQ(back.y, r.y);
  const auto writeGz = [&](const std::string& name, const std::string& text) {
    const std::string p = dir.file(name);
    gzFile f = gzopen(p.c_str(), "wb");
    gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
    gzclose(f);
    return p;
  };
  const std::string bad = writeGz("bad.yml.gz", "%YAML:1.0\n---\nbins:\t[\x01\x02\n");
  try {
    (void)ring::loadRing(bad);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("bad.yml.gz"), std::string::npos) << e.what();
  }
  std::string bytes = slurp(gz);
  bytes.resize(bytes.size() / 2);
  const std::string cut = dir.write("cut.yml.gz", bytes);
  EXPECT_THROW((void)ring::loadRing(cut), InputError);
}

TEST(RingFileRefuses, MalformedYamlEndsWithTheFileAndLine) {
  // A ring text on which OpenCV 4.6's YAML reader looped forever (found by fuzzing): refused at once,
  // naming the file and the line.
  const natlm::testsupport::ScratchDir dir;
  const std::string msg = loadMessage(
      dir, "hang.yml",
      "%YAML:1.0\n---dt: "
      "%YAML:1.0\n--#-\nnatlm\nnatlm_ring_versiggggggggggggggggggggggggggggggggggggggggggggggggggg-matrix\n  "
      " rows: 1\n   cols: 2\n \" dt: %YAML:1.0\n--#-\nnatlm_ringols: 2\n   dt: f\n   datacv-matrif\n  ls: "
      "8\n   dt: f\n   data:10., [ ");
  EXPECT_NE(msg.find("hang.yml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed YAML"), std::string::npos) << msg;
}

TEST(RingFileRefuses, XmlButReadsJson) {
  // A ring saved as JSON loads back the same; XML is neither written nor read.
  const natlm::testsupport::ScratchDir dir;
  const ring::Ring r = natlm::testsupport::syntheticRing();
  const std::string json = dir.file("ring.json");
  ring::saveRing(r, json);
  const ring::Ring back = ring::loadRing(json);
  EXPECT_EQ(back.y, r.y);
  EXPECT_EQ(back.weight, r.weight);
  EXPECT_THROW(ring::saveRing(r, dir.file("ring.xml")), WriteError);
  const std::string msg = loadMessage(dir, "ring.yml", "<?xml version=\"1.0\"?>\n<opencv_storage>\n");
  EXPECT_NE(msg.find("XML ring file is not read"), std::string::npos) << msg;
}
