// Fuzz entry points (fuzz_targets.hpp).
#include "fuzz_targets.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/csv.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/eval/results_io.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/record/mcap_reader.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/ring/ring_recorder.hpp"
#include "natlm/team/survey_codec.hpp"
#include "natlm/team/team_summary_codec.hpp"

namespace natlm::fuzz {
namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

template <class Idl>
bool deserialise(const std::uint8_t* data, std::size_t size, Idl& out) {
  // FastBuffer takes a non-const pointer but the deserialiser only reads.
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(const_cast<std::uint8_t*>(data)), size);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    out.deserialize(cdr);
    return true;
  } catch (const std::exception&) {
    return false;  // truncated or malformed: the DDS layer drops it the same way
  }
}

bool finite(float x) { return std::isfinite(x); }

void checkHeading(const std::uint8_t* data, std::size_t size) {
  idl::HeadingLikelihood in;
  if (!deserialise(data, size, in)) return;
  static HeadingLikelihood h;  // reused like a receiver's buffer
  if (dds::fromIdl(in, h) != nullptr) return;
  if (verify(h, VerifyContext{}) != nullptr) return;
  double sum = 0.0;
  for (float x : h.p) {
    require(finite(x) && x >= 0.0f);
    sum += x;
  }
  require(std::fabs(sum - 1.0) < 1e-2);
  require(h.n_modes >= 0 && h.n_modes <= HeadingLikelihood::kMaxModes);
}

void checkPose(const std::uint8_t* data, std::size_t size) {
  idl::PoseHypotheses in;
  if (!deserialise(data, size, in)) return;
  PoseHypotheses p;
  if (dds::fromIdl(in, p) != nullptr || verify(p, VerifyContext{}) != nullptr) return;
  require(p.n >= 0 && p.n <= PoseHypotheses::kMax);
  for (int i = 0; i < p.n; ++i) require(finite(p.hypotheses[static_cast<std::size_t>(i)].x_m));
}

void checkBands(const std::uint8_t* data, std::size_t size) {
  idl::ColourBands in;
  if (!deserialise(data, size, in)) return;
  ColourBands b;
  if (dds::fromIdl(in, b) != nullptr || verify(b, VerifyContext{}) != nullptr) return;
  require(b.n >= 0 && b.n <= ColourBands::kMax);
}

void checkSummary(const std::uint8_t* data, std::size_t size) {
  idl::TeamSummary in;
  if (!deserialise(data, size, in)) return;
  TeamSummary s;
  if (dds::fromIdl(in, s) != nullptr) return;
  require(s.n_modes >= 0 && s.n_modes <= TeamSummary::kMaxModes);
}

void checkFrame(const std::uint8_t* data, std::size_t size) {
  static idl::CameraFrame in;  // (reused like a receiver's buffer: the image points into it)
  if (!deserialise(data, size, in)) return;
  CameraFrame f;
  if (dds::fromIdl(in, f) != nullptr || verify(f, VerifyContext{}) != nullptr) return;
  const std::size_t bpp = f.image.format == PixelFormat::kYuyv ? 2 : 3;
  require(f.image.width > 0 && f.image.height > 0 &&
          f.image.stride == bpp * static_cast<std::size_t>(f.image.width));
  require(in.pixels().size() == f.image.stride * static_cast<std::size_t>(f.image.height));
  std::uint32_t sum = 0;  // every pixel byte is readable
  for (std::size_t i = 0; i < in.pixels().size(); ++i) sum += f.image.data[i];
  require(sum <= 255u * in.pixels().size());
}

/// The firmware's inputs: a sample that converts and verifies holds finite, in-range values.
void checkInputs(std::uint8_t kind, const std::uint8_t* data, std::size_t size) {
  if (kind == 0) {
    idl::Odometry in;
    Odometry o;
    if (!deserialise(data, size, in) || dds::fromIdl(in, o) != nullptr ||
        verify(o, VerifyContext{}) != nullptr)
      return;
    require(std::isfinite(o.dx_m) && std::isfinite(o.dtheta_deg));
  } else if (kind == 1) {
    static idl::FieldFeatures in;
    static FieldFeatures f;
    if (!deserialise(data, size, in) || dds::fromIdl(in, f) != nullptr ||
        verify(f, VerifyContext{}) != nullptr)
      return;
    require(f.n >= 0 && f.n <= FieldFeatures::kMax);
    for (int i = 0; i < f.n; ++i)
      require(static_cast<int>(f.features[static_cast<std::size_t>(i)].kind) < kFieldFeatureKinds);
  } else {
    idl::GameEvent in;
    GameEvent e;
    if (!deserialise(data, size, in) || dds::fromIdl(in, e) != nullptr ||
        verify(e, VerifyContext{}) != nullptr)
      return;
    require(e.kind == GameEvent::kPickedUp);
  }
}

}  // namespace

int verifySample(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  switch (data[0] % 8) {
    case 0:
      checkHeading(data + 1, size - 1);
      break;
    case 1:
      checkPose(data + 1, size - 1);
      break;
    case 2:
      checkBands(data + 1, size - 1);
      break;
    case 3:
      checkSummary(data + 1, size - 1);
      break;
    case 4:
      checkFrame(data + 1, size - 1);
      break;
    default:
      checkInputs(static_cast<std::uint8_t>(data[0] % 8 - 5), data + 1, size - 1);
      break;
  }
  return 0;
}

int teamSummary(const std::uint8_t* data, std::size_t size) {
  TeamSummary s;
  if (team::decodeTeamSummary(std::span<const std::uint8_t>(data, size), s) != nullptr) return 0;
  // Anything that decodes is a fixed point of encode: the wire has one spelling per value.
  const auto again = team::encodeTeamSummary(s);
  require(size == again.size() && std::memcmp(data, again.data(), size) == 0);
  require(std::isfinite(s.x_m) && s.theta_deg >= 0.0f && s.theta_deg < 360.0f);
  return 0;
}

int surveyChunk(const std::uint8_t* data, std::size_t size) {
  team::SurveyChunk c;
  if (team::decodeSurveyChunk(std::span<const std::uint8_t>(data, size), c) != nullptr) return 0;
  team::SurveyPayload again{};
  const std::size_t n = team::encodeSurveyChunk(c, again);
  require(n == size && std::memcmp(data, again.data(), size) == 0);
  require(c.n >= 0 && c.n <= team::kSurveyBandsPerChunk && c.chunk < c.chunks && c.view < c.views);
  return 0;
}

int surveyDigest(const std::uint8_t* data, std::size_t size) {
  team::SurveyDigest d;
  if (team::decodeSurveyDigest(std::span<const std::uint8_t>(data, size), d) != nullptr) return 0;
  team::SurveyPayload again{};
  const std::size_t n = team::encodeSurveyDigest(d, again);
  require(n == size && std::memcmp(data, again.data(), size) == 0);
  require(d.n >= 0 && d.n <= team::kSurveyMaxPlayers);
  return 0;
}

namespace {
std::string text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}
bool names(const std::exception& e, const std::string& origin) {
  return std::string(e.what()).find(origin) != std::string::npos;
}
}  // namespace

int datasetCsv(const std::uint8_t* data, std::size_t size) {
  try {
    const auto t = dataset::CsvTable::parse(text(data, size), "fuzz.csv");
    for (const auto& m : t.skipped()) require(m.rfind("fuzz.csv:", 0) == 0);
    for (std::size_t r = 0; r < t.rows(); ++r) {
      for (const char* col : {"image", "u0", "robot", "x"}) {
        if (!t.hasColumn(col)) continue;
        try {
          const auto v = t.optionalNumber(r, col);
          require(!v || std::isfinite(*v));
        } catch (const InputError& e) {
          require(names(e, "fuzz.csv:"));
        }
      }
    }
  } catch (const InputError& e) {
    require(names(e, "fuzz.csv"));
  }
  return 0;
}

int datasetYml(const std::uint8_t* data, std::size_t size) {
  // (a folder that does not exist: the tables it names fail by name, the camera is checked first)
  try {
    const auto ds = dataset::parseDataset(text(data, size), "/nonexistent-natlm-fuzz");
    const auto& c = ds.camera;
    require(c.width >= 2 && c.width <= 8192 && c.height >= 2 && c.height <= 8192);
    require(std::isfinite(c.fx) && c.fx > 0.0 && std::isfinite(c.fy) && c.fy > 0.0);
  } catch (const InputError& e) {
    require(!e.file().empty());  // dataset.yml, or a table it names (a table may be an absolute path)
  }
  return 0;
}

int config(const std::uint8_t* data, std::size_t size) {
  try {
    const Config c = Config::fromString(text(data, size), "fuzz.yml");
    try {
      (void)horizon::loadSamplerParams(c);
    } catch (const ConfigError&) {
    } catch (const InputError&) {
    }
    try {
      (void)ring::loadRecorderParams(c);
    } catch (const ConfigError&) {
    } catch (const InputError&) {
    }
  } catch (const ConfigError&) {
  } catch (const InputError&) {
  }
  return 0;
}

int ringFile(const std::uint8_t* data, std::size_t size) {
  try {
    const ring::Ring r = ring::parseRing(text(data, size), "fuzz-ring.yml");
    require(!ring::findRingProblem(r).has_value());
  } catch (const InputError& e) {
    require(names(e, "fuzz-ring.yml"));
  }
  return 0;
}

int resultsLine(const std::uint8_t* data, std::size_t size) {
  const std::string t = text(data, size);
  try {
    const auto f = eval::parseResults(t, "fuzz.jsonl");
    for (const auto& e : f.errors) require(e.find("fuzz.jsonl") != std::string::npos);
    for (const auto& r : f.records)
      for (double p : r.likelihood) require(std::isfinite(p) && p >= 0.0);
  } catch (const InputError& e) {
    require(names(e, "fuzz.jsonl"));
  }
  try {
    const auto f = eval::parsePoses(t, "fuzz.jsonl");
    for (const auto& e : f.errors) require(e.find("fuzz.jsonl") != std::string::npos);
  } catch (const InputError& e) {
    require(names(e, "fuzz.jsonl"));
  }
  return 0;
}

int mcapFile(const std::uint8_t* data, std::size_t size) {
  const record::McapLog log =
      record::parseMcap(std::string(reinterpret_cast<const char*>(data), size), "fuzz.mcap");
  require(log.complete == log.error.empty());
  if (!log.error.empty()) require(log.error.rfind("fuzz.mcap: offset ", 0) == 0 && log.error_offset <= size);
  for (const auto& m : log.messages) {
    require(m.data_offset <= size && m.size <= size - m.data_offset);
    require(log.channel(m.channel_id) != nullptr);
  }
  for (const auto& c : log.channels) require(c.schema_id == 0 || log.schema(c.schema_id) != nullptr);
  return 0;
}

}  // namespace natlm::fuzz
