// Fuzz entry points (fuzz_targets.hpp).
#include "fuzz_targets.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include "natlm/dds/convert.hpp"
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

}  // namespace

int verifySample(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  switch (data[0] % 4) {
    case 0: checkHeading(data + 1, size - 1); break;
    case 1: checkPose(data + 1, size - 1); break;
    case 2: checkBands(data + 1, size - 1); break;
    default: checkSummary(data + 1, size - 1); break;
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

}  // namespace natlm::fuzz
