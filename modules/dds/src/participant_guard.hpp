#pragma once
// The network rule every natlm participant obeys (docs/topics.md, "Participants"): nothing leaves
// this host unless a config names the participant profile that may. Private to modules/dds.
#include <string>
#include <vector>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace natlm::dds {

struct NetworkAllowance {
  bool builtin_transports = false;  ///< allow_builtin_transports: Fast DDS's default UDP + SHM
  std::string network_profile;      ///< allow_network_profile: the one profile allowed off loopback
};

/// Throws std::runtime_error naming `profile` when `qos` lets traffic leave this host: the builtin
/// transports (multicast on every interface) unless allowed, or a socket transport (UDPv4/v6,
/// TCPv4/v6, also under a chaining transport) without an interface allowlist or with an entry that
/// is not a loopback address (127.0.0.0/8, ::1), or a transport of a kind it does not know, unless
/// `allow.network_profile` is `profile`. Shared memory never leaves the host. `stage` says which
/// QoS was inspected ("profile" before creation, "participant" after).
void requireLoopbackOnly(const eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& profile,
                         const NetworkAllowance& allow, const char* stage);

/// Throws std::invalid_argument when `domain_id` is outside DDS's 0..232 (the ports Fast DDS
/// computes from it must fit).
void requireDomainId(int domain_id);

/// Loads each XML profile file into Fast DDS's factory and returns the QoS of `profile`. A file
/// that is missing or does not parse, and a profile none of them defines, throw std::runtime_error
/// naming it (`known`, if given, says where the profile was looked for). (A missing file would only
/// be logged by Fast DDS, which then falls back to its builtin, multicast, transports.)
eprosima::fastdds::dds::DomainParticipantQos participantQosFromProfiles(const std::vector<std::string>& files,
                                                                        const std::string& profile,
                                                                        const std::string& known = "");

}  // namespace natlm::dds
