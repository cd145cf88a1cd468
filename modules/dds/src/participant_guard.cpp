// requireLoopbackOnly (participant_guard.hpp).
#include "participant_guard.hpp"

#include <filesystem>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/SocketTransportDescriptor.h>
#include <fastdds/rtps/transport/TCPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/TCPv6TransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv6TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

namespace natlm::dds {
namespace {

namespace rtps = eprosima::fastdds::rtps;

bool isLoopback(const std::string& address) { return address.rfind("127.", 0) == 0 || address == "::1"; }

const char* kindOf(const rtps::TransportDescriptorInterface* t) {
  if (dynamic_cast<const rtps::UDPv4TransportDescriptor*>(t) != nullptr) return "UDPv4";
  if (dynamic_cast<const rtps::UDPv6TransportDescriptor*>(t) != nullptr) return "UDPv6";
  if (dynamic_cast<const rtps::TCPv4TransportDescriptor*>(t) != nullptr) return "TCPv4";
  if (dynamic_cast<const rtps::TCPv6TransportDescriptor*>(t) != nullptr) return "TCPv6";
  return "socket";
}

// Why `t` may reach another host; empty when it cannot.
std::string leak(const rtps::TransportDescriptorInterface* t) {
  if (t == nullptr) return "an empty transport descriptor";
  if (dynamic_cast<const rtps::SharedMemTransportDescriptor*>(t) != nullptr) return {};
  if (const auto* c = dynamic_cast<const rtps::ChainingTransportDescriptor*>(t))
    return leak(c->low_level_descriptor.get());
  if (const auto* s = dynamic_cast<const rtps::SocketTransportDescriptor*>(t)) {
    if (s->interfaceWhiteList.empty())
      return std::string("a ") + kindOf(t) +
             " transport without an interface allowlist (it binds every interface)";
    for (const auto& a : s->interfaceWhiteList)
      if (!isLoopback(a))
        return std::string("a ") + kindOf(t) + " transport whose interface allowlist names '" + a +
               "', not a loopback address";
    return {};
  }
  return "a transport of a kind natlm does not know";
}

}  // namespace

void requireLoopbackOnly(const eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& profile,
                         const NetworkAllowance& allow, const char* stage) {
  const auto& tr = qos.transport();
  if (tr.use_builtin_transports && !allow.builtin_transports)
    throw std::runtime_error(std::string("DDS: ") + stage + " '" + profile +
                             "' would use the builtin transports (multicast on every interface); set "
                             "useBuiltinTransports false, or allow_builtin_transports in the config");
  if (allow.network_profile == profile) return;
  for (const auto& t : tr.user_transports) {
    const std::string why = leak(t.get());
    if (!why.empty())
      throw std::runtime_error(
          std::string("DDS: ") + stage + " '" + profile + "' has " + why +
          ": traffic could leave this host. Give it <interfaceWhiteList> 127.0.0.1 (or use "
          "shared memory), or name the profile in allow_network_profile to let it out");
  }
}

eprosima::fastdds::dds::DomainParticipantQos participantQosFromProfiles(const std::vector<std::string>& files,
                                                                        const std::string& profile,
                                                                        const std::string& known) {
  namespace fdds = eprosima::fastdds::dds;
  using eprosima::fastrtps::types::ReturnCode_t;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  for (const auto& file : files) {
    if (!std::filesystem::is_regular_file(file))
      throw std::runtime_error("DDS: profile file not found: " + file);
    if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("DDS: profile file could not be parsed: " + file);
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("DDS: participant profile '" + profile + "' not found" +
                             (known.empty() ? std::string() : " in " + known));
  return qos;
}

void requireDomainId(int domain_id) {
  if (domain_id < 0 || domain_id > 232)
    throw std::invalid_argument("DDS: domain id " + std::to_string(domain_id) + " outside 0..232");
}

}  // namespace natlm::dds
