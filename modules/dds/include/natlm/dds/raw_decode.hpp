#pragma once
// Serialized samples (CDR with the encapsulation header, as RawTap and MCAP files carry them) into
// natlm's C++ representations: the IDL type's deserializer, then convert.hpp's fromIdl (the team
// summary opened by the team channel's authentication). Each returns nullptr, or why the bytes are
// not a valid sample of the type.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "natlm/interfaces/heading_likelihood.hpp"
#include "natlm/interfaces/representations.hpp"

namespace natlm::dds {

const char* decodeRaw(const std::uint8_t* data, std::size_t size, HeadingLikelihood& out);
const char* decodeRaw(const std::uint8_t* data, std::size_t size, PoseHypotheses& out);
const char* decodeRaw(const std::uint8_t* data, std::size_t size, TeamSummary& out);
const char* decodeRaw(const std::uint8_t* data, std::size_t size, ColourBands& out);
/// A camera frame: `pixels` takes the decoded image (its old contents replaced), where out.image points.
const char* decodeRaw(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& pixels,
                      CameraFrame& out);

}  // namespace natlm::dds
