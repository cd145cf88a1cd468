// DdsBus: participant, profiles and the channels (dds_bus.hpp).
#include "natlm/dds/dds_bus.hpp"

#include <filesystem>
#include <stdexcept>
#include <thread>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "dds_channel.hpp"
#include "natlm/dds/drop_bus.hpp"
#include "participant_guard.hpp"

namespace natlm::dds {

namespace fdds = eprosima::fastdds::dds;

struct DdsBus::Impl {
  DdsBusOptions options;
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  DataSignal signal;
  QosMismatchLog mismatches;  // (before the channels: their listeners report into it)
  std::map<std::string, std::unique_ptr<Channel>, std::less<>> channels;
  std::uint64_t drop_threshold_ppm = 0, drop_state = 1;  // simulated loss (options.drop_rate)

  ~Impl() {
    // Entities first (they reference the listeners, which live in the channels), then channels.
    if (participant != nullptr) {
      participant->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    }
    channels.clear();
  }

  const TopicQos& qosFor(std::string_view topic) const {
    const auto it = options.topic_qos.find(topic);
    return it == options.topic_qos.end() ? options.default_qos : it->second;
  }

  Channel& channel(std::string_view topic, std::string_view type) {
    auto it = channels.find(topic);
    if (it != channels.end()) {
      if (it->second->type != type)
        throw std::logic_error("DDS topic '" + std::string(topic) + "' carries " + it->second->type +
                               ", not " + std::string(type));
      return *it->second;
    }
    auto ch = makeChannel(std::string(topic), std::string(type), signal, mismatches);
    if (!ch)
      throw std::invalid_argument("DDS topic '" + std::string(topic) + "': type " + std::string(type) +
                                  " cannot travel over DDS");
    fdds::TypeSupport ts = ch->makeTypeSupport();
    if (participant->find_type(ts.get_type_name()).empty() &&
        ts.register_type(participant) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("DDS: registering type " + ts.get_type_name() + " failed");
    ch->topic = participant->create_topic(std::string(topic), ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (ch->topic == nullptr)
      throw std::runtime_error("DDS: creating topic '" + std::string(topic) + "' failed");
    it = channels.emplace(std::string(topic), std::move(ch)).first;
    return *it->second;
  }

  void ensureWriter(Channel& ch) {
    if (ch.writer != nullptr) return;
    const auto& profile = qosFor(ch.name).writer_profile;
    ch.writer = publisher->create_datawriter_with_profile(ch.topic, profile, &ch);
    if (ch.writer == nullptr)
      throw std::runtime_error("DDS: creating the writer of '" + ch.name + "' with profile '" + profile +
                               "' failed (profile missing from " + profileList() + " or QoS inconsistent)");
  }
  void ensureReader(Channel& ch) {
    if (ch.reader != nullptr) return;
    const auto& qos = qosFor(ch.name);
    const auto& profile = qos.reader_profile;
    ch.stale_after = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double, std::milli>(qos.stale_after_ms));
    ch.reader = subscriber->create_datareader_with_profile(ch.topic, profile, &ch);
    if (ch.reader == nullptr)
      throw std::runtime_error("DDS: creating the reader of '" + ch.name + "' with profile '" + profile +
                               "' failed (profile missing from " + profileList() + " or QoS inconsistent)");
  }
  std::string profileList() const {
    std::string s;
    for (const auto& f : options.profile_files) s += (s.empty() ? "" : ", ") + f;
    return s.empty() ? "<no profile file>" : s;
  }
  Channel* find(std::string_view topic) const {
    const auto it = channels.find(topic);
    return it == channels.end() ? nullptr : it->second.get();
  }
};

DdsBus::DdsBus(const DdsBusOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  requireDomainId(options.domain_id);
  if (!(options.drop_rate >= 0.0 && options.drop_rate <= 1.0))
    throw std::invalid_argument("DDS: drop_rate " + std::to_string(options.drop_rate) + " outside 0..1");
  impl_->drop_threshold_ppm = static_cast<std::uint64_t>(options.drop_rate * 1e6);
  impl_->drop_state = options.drop_seed;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const fdds::DomainParticipantQos probe =
      participantQosFromProfiles(options.profile_files, options.participant_profile, impl_->profileList());
  const NetworkAllowance allow{options.allow_builtin_transports, options.allow_network_profile};
  requireLoopbackOnly(probe, options.participant_profile, allow, "participant profile");
  impl_->participant = factory->create_participant_with_profile(
      static_cast<fdds::DomainId_t>(options.domain_id), options.participant_profile);
  if (impl_->participant == nullptr)
    throw std::runtime_error("DDS: creating participant with profile '" + options.participant_profile +
                             "' on domain " + std::to_string(options.domain_id) + " failed");
  // The participant's own QoS, as created (what it really uses, whatever the profile said).
  requireLoopbackOnly(impl_->participant->get_qos(), options.participant_profile, allow, "participant");
  impl_->publisher = impl_->participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  if (impl_->publisher == nullptr) throw std::runtime_error("DDS: creating the publisher failed");
  impl_->subscriber = impl_->participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (impl_->subscriber == nullptr) throw std::runtime_error("DDS: creating the subscriber failed");
}

DdsBus::~DdsBus() = default;

void DdsBus::publishErased(std::string_view topic, std::string_view type, const void* sample) {
  Channel& ch = impl_->channel(topic, type);
  impl_->ensureWriter(ch);
  if (impl_->drop_threshold_ppm > 0 && DropBus::nextDrop(impl_->drop_state, impl_->drop_threshold_ppm)) {
    ++ch.stats.dropped_injected;  // simulated loss (options.drop_rate)
    return;
  }
  if (ch.write(sample, impl_->options.team))
    ++ch.stats.published;
  else
    ++ch.stats.dropped_invalid;  // did not fit the bounded type, or the writer refused it
}

void DdsBus::subscribeErased(std::string_view topic, std::string_view type, ErasedCallback callback,
                             ErasedVerify verify) {
  Channel& ch = impl_->channel(topic, type);
  ch.verify = verify;
  ch.callbacks.push_back(std::move(callback));
  impl_->ensureReader(ch);
}

int DdsBus::poll() {
  {
    std::lock_guard<std::mutex> lock(impl_->signal.mutex);
    impl_->signal.ready = false;
  }
  int n = 0;
  const auto own = impl_->participant->guid().guidPrefix;
  for (auto& [name, ch] : impl_->channels) {
    if (ch->reader == nullptr) continue;
    n += ch->drain(own, impl_->options.verify, impl_->options.check_stamp_age);
    ch->countStale(std::chrono::steady_clock::now());
  }
  return n;
}

TopicStats DdsBus::stats(std::string_view topic) const {
  const Channel* ch = impl_->find(topic);
  return ch == nullptr ? TopicStats{} : ch->stats;
}

std::vector<std::string> DdsBus::topics() const {
  std::vector<std::string> out;
  for (const auto& [name, ch] : impl_->channels) out.push_back(name);
  return out;
}

bool DdsBus::waitForData(std::chrono::microseconds timeout) {
  std::unique_lock<std::mutex> lock(impl_->signal.mutex);
  return impl_->signal.cv.wait_for(lock, timeout, [this] { return impl_->signal.ready; });
}

bool DdsBus::waitForMatch(std::string_view topic, int count, std::chrono::milliseconds timeout) {
  const Channel* ch = impl_->find(topic);
  if (ch == nullptr)
    throw std::logic_error("waitForMatch: no topic '" + std::string(topic) + "' on this bus");
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    const int matched = ch->writer != nullptr ? ch->writer_matched.load() : ch->reader_matched.load();
    if (matched >= count) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

bool DdsBus::waitForAcknowledgments(std::string_view topic, std::chrono::milliseconds timeout) {
  const Channel* ch = impl_->find(topic);
  if (ch == nullptr || ch->writer == nullptr) return true;
  const auto ms = timeout.count();
  return ch->writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
             static_cast<std::int32_t>(ms / 1000), static_cast<std::uint32_t>((ms % 1000) * 1000000))) ==
         ReturnCode_t::RETCODE_OK;
}

void DdsBus::advertise(std::string_view topic, std::string_view type) {
  impl_->ensureWriter(impl_->channel(topic, type));
}

void DdsBus::resetLatency() {
  for (auto& [name, ch] : impl_->channels) ch->stats.latency_max_us = 0;
}

namespace {
template <class Cpp, class Idl>
void publishIdlImpl(DdsBus::Impl& impl, std::string_view topic, const Idl& sample) {
  Channel& ch = impl.channel(topic, RepresentationName<Cpp>::value);
  impl.ensureWriter(ch);
  if (ch.writeIdl(&sample)) ++ch.stats.published;
}
}  // namespace

void DdsBus::publishIdl(std::string_view topic, const idl::HeadingLikelihood& s) {
  publishIdlImpl<HeadingLikelihood>(*impl_, topic, s);
}
void DdsBus::publishIdl(std::string_view topic, const idl::PoseHypotheses& s) {
  publishIdlImpl<PoseHypotheses>(*impl_, topic, s);
}
void DdsBus::publishIdl(std::string_view topic, const idl::TeamSummary& s) {
  publishIdlImpl<TeamSummary>(*impl_, topic, s);
}
void DdsBus::publishIdl(std::string_view topic, const idl::ColourBands& s) {
  publishIdlImpl<ColourBands>(*impl_, topic, s);
}

std::vector<std::string> DdsBus::qosMismatches() const { return impl_->mismatches.messages(); }

bool DdsBus::lists(std::string_view topic) const { return impl_->options.topic_qos.count(topic) != 0; }

bool DdsBus::carries(std::string_view topic, std::string_view type) const {
  return ddsSupports(type) && (!ddsOnListedTopicsOnly(type) || lists(topic));
}

bool DdsBus::usesBuiltinTransports() const {
  return impl_->participant->get_qos().transport().use_builtin_transports;
}
int DdsBus::domainId() const { return impl_->options.domain_id; }

}  // namespace natlm::dds
