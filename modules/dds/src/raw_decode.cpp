// decodeRaw (raw_decode.hpp).
#include "natlm/dds/raw_decode.hpp"

#include <utility>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include "natlm/dds/convert.hpp"
#include "natlm/dds/idl/CameraFrame.h"
#include "natlm/dds/idl/ColourBands.h"
#include "natlm/dds/idl/HeadingLikelihood.h"
#include "natlm/dds/idl/PoseHypotheses.h"
#include "natlm/dds/idl/TeamSummary.h"

namespace natlm::dds {
namespace {

template <class Idl>
const char* deserialize(const std::uint8_t* data, std::size_t size, Idl& v) {
  if (size < 4) return "shorter than the encapsulation header";
  // FastBuffer takes a non-const pointer; the deserializer only reads.
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(const_cast<std::uint8_t*>(data)), size);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    v.deserialize(cdr);
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return "truncated or malformed CDR";
  }
  return nullptr;
}

template <class Idl, class Cpp>
const char* decode(const std::uint8_t* data, std::size_t size, Cpp& out) {
  Idl v;
  if (const char* why = deserialize(data, size, v)) return why;
  return fromIdl(v, out);
}

}  // namespace

const char* decodeRaw(const std::uint8_t* d, std::size_t n, HeadingLikelihood& o) {
  return decode<idl::HeadingLikelihood>(d, n, o);
}
const char* decodeRaw(const std::uint8_t* d, std::size_t n, PoseHypotheses& o) {
  return decode<idl::PoseHypotheses>(d, n, o);
}
const char* decodeRaw(const std::uint8_t* d, std::size_t n, TeamSummary& o) {
  return decode<idl::TeamSummary>(d, n, o);
}
const char* decodeRaw(const std::uint8_t* d, std::size_t n, ColourBands& o) {
  return decode<idl::ColourBands>(d, n, o);
}

const char* decodeRaw(const std::uint8_t* d, std::size_t n, std::vector<std::uint8_t>& pixels,
                      CameraFrame& o) {
  idl::CameraFrame v;
  if (const char* why = deserialize(d, n, v)) return why;
  if (const char* why = fromIdl(v, o)) return why;
  pixels = std::move(v.pixels());  // (no copy: the decoded buffer becomes the caller's)
  o.image.data = pixels.data();
  return nullptr;
}

}  // namespace natlm::dds
