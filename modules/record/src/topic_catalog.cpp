// The topics and types natlm record knows (topic_catalog.hpp).
#include "natlm/record/topic_catalog.hpp"

#include <map>
#include <stdexcept>

namespace natlm::record {
namespace detail {
const std::map<std::string, std::string>& idlTexts();  // idl_texts.cpp (generated)
}

const std::vector<TopicType>& knownTopics() {
  static const std::vector<TopicType> topics = {{"natlm/heading", "natlm::idl::HeadingLikelihood"},
                                                {"natlm/pose", "natlm::idl::PoseHypotheses"},
                                                {"natlm/pose_candidates", "natlm::idl::PoseHypotheses"},
                                                {"natlm/bands", "natlm::idl::ColourBands"},
                                                {"natlm/team/summary", "natlm::idl::TeamSummary"},
                                                {"natlm/team/survey", "natlm::idl::TeamPayload"}};
  return topics;
}

const std::vector<TopicType>& optionalTopics() {
  static const std::vector<TopicType> topics = {{"natlm/camera", "natlm::idl::CameraFrame"},
                                                {"natlm/odometry", "natlm::idl::Odometry"},
                                                {"natlm/features", "natlm::idl::FieldFeatures"},
                                                {"natlm/game_event", "natlm::idl::GameEvent"}};
  return topics;
}

bool isFrameType(const std::string& idl_type) { return idl_type == "natlm::idl::CameraFrame"; }

TopicType resolveTopic(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos) {
    for (const auto* list : {&knownTopics(), &optionalTopics()})
      for (const auto& t : *list)
        if (t.topic == spec) return t;
    std::string names;
    for (const auto* list : {&knownTopics(), &optionalTopics()})
      for (const auto& t : *list) names += (names.empty() ? "" : ", ") + t.topic;
    throw std::invalid_argument("unknown topic '" + spec + "' (known: " + names +
                                "; another one: NAME=TYPE)");
  }
  const std::string topic = spec.substr(0, eq);
  std::string type = spec.substr(eq + 1);
  if (type.find("::") == std::string::npos) type = "natlm::idl::" + type;
  if (topic.empty() || detail::idlTexts().count(type) == 0)
    throw std::invalid_argument(
        "topic '" + spec +
        "': expected NAME=TYPE with a natlm IDL type (HeadingLikelihood, "
        "PoseHypotheses, TeamSummary, ColourBands, TeamPayload, CameraFrame, Odometry, "
        "FieldFeatures, GameEvent)");
  return {topic, type};
}

std::vector<std::pair<int, std::string>> parseDomainSpecs(const std::vector<std::string>& specs,
                                                          const std::string& default_profile) {
  std::vector<std::pair<int, std::string>> out;
  for (const auto& spec : specs) out.push_back(parseDomainSpec(spec, default_profile));
  if (out.empty()) out.push_back(parseDomainSpec("42", default_profile));
  return out;
}

std::pair<int, std::string> parseDomainSpec(const std::string& spec, const std::string& default_profile) {
  const auto colon = spec.find(':');
  const std::string number = spec.substr(0, colon);
  int d = -1;
  std::size_t used = 0;
  try {
    d = std::stoi(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != number.size() || d < 0 || d > 232 ||
      (colon != std::string::npos && colon + 1 == spec.size()))
    throw std::invalid_argument("--domain " + spec + ": expected N or N:PROFILE, N in 0..232");
  return {d, colon == std::string::npos ? default_profile : spec.substr(colon + 1)};
}

const std::string& idlText(const std::string& idl_type) {
  const auto it = detail::idlTexts().find(idl_type);
  if (it == detail::idlTexts().end()) throw std::invalid_argument("no IDL for type '" + idl_type + "'");
  return it->second;
}

}  // namespace natlm::record
