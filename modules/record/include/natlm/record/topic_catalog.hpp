#pragma once
// The topics natlm record knows by name (docs/topics.md), their IDL types, and the IDL text of each
// type as installed in share/natlm/idl (embedded at build time: the schema of every MCAP channel).
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace natlm::record {

struct TopicType {
  std::string topic;     ///< e.g. "natlm/heading"
  std::string idl_type;  ///< e.g. "natlm::idl::HeadingLikelihood"
};

/// natlm's DDS topics recorded by default: natlm/heading, natlm/pose, natlm/pose_candidates,
/// natlm/bands, natlm/team/summary, natlm/team/survey.
const std::vector<TopicType>& knownTopics();
/// Topics known by name but recorded only when named: natlm/camera (camera frames, large), and the
/// firmware's other inputs natlm/odometry, natlm/features, natlm/game_event.
const std::vector<TopicType>& optionalTopics();
/// Whether samples of `idl_type` are camera frames (large: their own queue and decimation).
bool isFrameType(const std::string& idl_type);

/// A topic by name ("natlm/pose"), or NAME=TYPE for another topic of a natlm type, where TYPE is
/// the IDL type's short or full name ("HeadingLikelihood", "natlm::idl::HeadingLikelihood").
/// Throws std::invalid_argument naming the topic or type it does not know.
TopicType resolveTopic(const std::string& spec);

/// A domain to record or show: "N" (participant profile `default_profile`) or "N:PROFILE", N in
/// 0..232. Throws std::invalid_argument naming the spec.
std::pair<int, std::string> parseDomainSpec(const std::string& spec, const std::string& default_profile);
/// parseDomainSpec of each spec; no spec at all is domain 42 (config/runtime's default).
std::vector<std::pair<int, std::string>> parseDomainSpecs(const std::vector<std::string>& specs,
                                                          const std::string& default_profile);

/// The IDL text defining `idl_type` (its whole file); throws std::invalid_argument if unknown.
const std::string& idlText(const std::string& idl_type);

}  // namespace natlm::record
