#pragma once
// Fuzz entry points: receiver-side sample verification (bytes -> CDR -> IDL -> C++ -> verify) and
// the team summary decoder. Each returns 0 and aborts (std::abort) when a property breaks, so the
// same functions serve libFuzzer (-DNATLM_FUZZ=ON with clang) and the replay test (any compiler).
#include <cstddef>
#include <cstdint>

namespace natlm::fuzz {

/// data[0] picks the type (HeadingLikelihood, PoseHypotheses, ColourBands, TeamSummary, CameraFrame,
/// Odometry, FieldFeatures, GameEvent); the rest is taken as its CDR encoding. Property: deserialisation
/// never crashes; a sample that passes verify() has only finite, in-range values.
int verifySample(const std::uint8_t* data, std::size_t size);

/// Property: decoding never crashes; a decoded summary re-encodes to the same bytes.
int teamSummary(const std::uint8_t* data, std::size_t size);

/// Survey chunk (team/survey_codec.hpp). Property: a decoded chunk re-encodes to the same bytes.
int surveyChunk(const std::uint8_t* data, std::size_t size);
/// Survey digest. Property: a decoded digest re-encodes to the same bytes.
int surveyDigest(const std::uint8_t* data, std::size_t size);

/// A dataset table's text (dataset/csv.hpp). Property: parses or throws InputError naming the
/// origin; every skipped row and every cell error names it too.
int datasetCsv(const std::uint8_t* data, std::size_t size);
/// dataset.yml's text (dataset::parseDataset over a folder that does not exist). Property: loads
/// with a plausible camera, or throws InputError naming a file (dataset.yml or a table it names).
int datasetYml(const std::uint8_t* data, std::size_t size);
/// A module config's text (Config::fromString), read as the horizon sampler's and the ring
/// recorder's parameters. Property: reads, or throws ConfigError/InputError.
int config(const std::uint8_t* data, std::size_t size);
/// A ring file's text (ring::parseRing). Property: loads a ring that passes findRingProblem, or
/// throws InputError naming the origin.
int ringFile(const std::uint8_t* data, std::size_t size);
/// natlm locate's and natlm track's JSON Lines (eval::parseResults, eval::parsePoses). Property:
/// every line is used or named as an error; used likelihoods are finite and non-negative.
int resultsLine(const std::uint8_t* data, std::size_t size);
/// An MCAP file's bytes (record::parseMcap, what natlm replay reads). Property: never throws; what
/// it keeps lies inside the input and names known channels and schemas; an early stop names the
/// file and an offset inside it.
int mcapFile(const std::uint8_t* data, std::size_t size);

}  // namespace natlm::fuzz
