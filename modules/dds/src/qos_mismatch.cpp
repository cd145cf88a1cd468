// QosMismatchLog (qos_mismatch.hpp).
#include "qos_mismatch.hpp"

#include <array>
#include <cstdio>

namespace natlm::dds {

const char* qosPolicyName(int id) {
  static constexpr std::array<const char*, 37> kNames = {"INVALID",
                                                         "USER_DATA",
                                                         "DURABILITY",
                                                         "PRESENTATION",
                                                         "DEADLINE",
                                                         "LATENCY_BUDGET",
                                                         "OWNERSHIP",
                                                         "OWNERSHIP_STRENGTH",
                                                         "LIVELINESS",
                                                         "TIME_BASED_FILTER",
                                                         "PARTITION",
                                                         "RELIABILITY",
                                                         "DESTINATION_ORDER",
                                                         "HISTORY",
                                                         "RESOURCE_LIMITS",
                                                         "ENTITY_FACTORY",
                                                         "WRITER_DATA_LIFECYCLE",
                                                         "READER_DATA_LIFECYCLE",
                                                         "TOPIC_DATA",
                                                         "GROUP_DATA",
                                                         "TRANSPORT_PRIORITY",
                                                         "LIFESPAN",
                                                         "DURABILITY_SERVICE",
                                                         "DATA_REPRESENTATION",
                                                         "TYPE_CONSISTENCY_ENFORCEMENT",
                                                         "DISABLE_POSITIVE_ACKS",
                                                         "PARTICIPANT_RESOURCE_LIMITS",
                                                         "PROPERTY_POLICY",
                                                         "PUBLISH_MODE",
                                                         "READER_RESOURCE_LIMITS",
                                                         "RTPS_ENDPOINT",
                                                         "RTPS_RELIABLE_READER",
                                                         "RTPS_RELIABLE_WRITER",
                                                         "TRANSPORT_CONFIG",
                                                         "TYPE_CONSISTENCY",
                                                         "WIRE_PROTOCOL_CONFIG",
                                                         "WRITER_RESOURCE_LIMITS"};
  return id >= 0 && id < static_cast<int>(kNames.size()) ? kNames[static_cast<std::size_t>(id)] : "UNKNOWN";
}

void QosMismatchLog::report(const std::string& topic, bool writer_side, int policy_id) {
  std::string msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!seen_.emplace(topic, writer_side, policy_id).second) return;
    const std::string policy =
        std::string(qosPolicyName(policy_id)) + " (Fast DDS policy " + std::to_string(policy_id) + ")";
    msg = "natlm DDS: topic '" + topic + "': " +
          (writer_side ? "a remote reader requests a " + policy + " this writer does not offer"
                       : "this reader requests a " + policy + " a remote writer does not offer") +
          "; incompatible QoS, the two do not match (docs/topics.md, \"QoS\")";
    messages_.push_back(msg);
  }
  std::fprintf(stderr, "%s\n", msg.c_str());
}

std::vector<std::string> QosMismatchLog::messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return messages_;
}

}  // namespace natlm::dds
