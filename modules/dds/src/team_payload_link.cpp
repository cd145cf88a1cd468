// TeamPayloadLink (team_payload_link.hpp): a participant, one topic of TeamPayload samples.
#include "natlm/dds/team_payload_link.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "natlm/dds/drop_bus.hpp"
#include "natlm/dds/idl/TeamPayloadPubSubTypes.h"
#include "natlm/team/survey_codec.hpp"
#include "participant_guard.hpp"
#include "qos_mismatch.hpp"

namespace natlm::dds {

namespace fdds = eprosima::fastdds::dds;

struct TeamPayloadLink::Impl final : public fdds::DataWriterListener, public fdds::DataReaderListener {
  TeamPayloadLinkOptions options;
  fdds::DomainParticipant* participant = nullptr;
  fdds::Topic* topic = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
  idl::TeamPayload send_{}, recv_{};
  TeamPayloadStats stats;
  std::unique_ptr<team::TeamAuthenticator> auth;         // (options.authenticate)
  std::uint64_t drop_threshold_ppm = 0, drop_state = 1;  // simulated loss (options.drop_rate)
  std::atomic<int> writer_matched{0};
  std::atomic<int> reader_matched{0};
  std::mutex mutex;
  std::condition_variable cv;
  bool ready = false;
  QosMismatchLog mismatches;

  ~Impl() override {
    if (participant != nullptr) {
      participant->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    }
  }
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    writer_matched.store(s.current_count);
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    reader_matched.store(s.current_count);
  }
  void on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus& s) override {
    mismatches.report(options.topic, true, static_cast<int>(s.last_policy_id));
  }
  void on_requested_incompatible_qos(fdds::DataReader*,
                                     const fdds::RequestedIncompatibleQosStatus& s) override {
    mismatches.report(options.topic, false, static_cast<int>(s.last_policy_id));
  }
  void on_data_available(fdds::DataReader*) override {
    {
      std::lock_guard<std::mutex> lock(mutex);
      ready = true;
    }
    cv.notify_all();
  }
  std::string files() const {
    std::string s;
    for (const auto& f : options.profile_files) s += (s.empty() ? "" : ", ") + f;
    return s.empty() ? "<no profile file>" : s;
  }
};

TeamPayloadLink::TeamPayloadLink(const TeamPayloadLinkOptions& o) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = o;
  if (o.authenticate) m.auth = std::make_unique<team::TeamAuthenticator>(o.key, o.team);
  requireDomainId(o.domain_id);
  if (!(o.drop_rate >= 0.0 && o.drop_rate <= 1.0))
    throw std::invalid_argument("DDS: drop_rate " + std::to_string(o.drop_rate) + " outside 0..1");
  m.drop_threshold_ppm = static_cast<std::uint64_t>(o.drop_rate * 1e6);
  m.drop_state = o.drop_seed;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const fdds::DomainParticipantQos probe =
      participantQosFromProfiles(o.profile_files, o.participant_profile, m.files());
  const NetworkAllowance allow{o.allow_builtin_transports, o.allow_network_profile};
  requireLoopbackOnly(probe, o.participant_profile, allow, "participant profile");
  m.participant = factory->create_participant_with_profile(static_cast<fdds::DomainId_t>(o.domain_id),
                                                           o.participant_profile);
  if (m.participant == nullptr)
    throw std::runtime_error("DDS: creating participant '" + o.participant_profile + "' on domain " +
                             std::to_string(o.domain_id) + " failed");
  requireLoopbackOnly(m.participant->get_qos(), o.participant_profile, allow, "participant");
  fdds::TypeSupport ts(new idl::TeamPayloadPubSubType());
  if (ts.register_type(m.participant) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("DDS: registering type " + ts.get_type_name() + " failed");
  m.topic = m.participant->create_topic(o.topic, ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (m.topic == nullptr) throw std::runtime_error("DDS: creating topic '" + o.topic + "' failed");
  fdds::Publisher* pub = m.participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* sub = m.participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (pub == nullptr || sub == nullptr)
    throw std::runtime_error("DDS: creating publisher / subscriber failed");
  m.writer = pub->create_datawriter_with_profile(m.topic, o.writer_profile, &m);
  if (m.writer == nullptr)
    throw std::runtime_error("DDS: writer profile '" + o.writer_profile + "' of '" + o.topic +
                             "' missing from " + m.files());
  m.reader = sub->create_datareader_with_profile(m.topic, o.reader_profile, &m);
  if (m.reader == nullptr)
    throw std::runtime_error("DDS: reader profile '" + o.reader_profile + "' of '" + o.topic +
                             "' missing from " + m.files());
}

TeamPayloadLink::~TeamPayloadLink() = default;

bool TeamPayloadLink::send(std::uint8_t team, std::uint8_t player, std::span<const std::uint8_t> bytes) {
  Impl& m = *impl_;
  if (bytes.size() > kTeamPayloadMaxBytes - (m.auth ? team::kTeamAuthBytes : 0)) {
    ++m.stats.send_failed;
    return false;
  }
  m.send_.team(team);
  m.send_.player(player);
  auto& p = m.send_.payload();
  std::fill(p.begin(), p.end(), std::uint8_t{0});
  std::copy(bytes.begin(), bytes.end(), p.begin());
  std::size_t n = bytes.size();
  if (m.auth) {
    const auto kind = team::isSurveyDigest(bytes) ? team::TeamMessageKind::kSurveyDigest
                                                  : team::TeamMessageKind::kSurveyChunk;
    n = m.auth->seal(kind, std::span<std::uint8_t>(p), n);
    if (n == 0) {
      ++m.stats.send_failed;
      return false;
    }
  }
  m.send_.length(static_cast<std::uint8_t>(n));
  if (m.drop_threshold_ppm > 0 && DropBus::nextDrop(m.drop_state, m.drop_threshold_ppm)) {
    ++m.stats.dropped_injected;  // lost on the way (simulated)
    ++m.stats.sent;
    return true;
  }
  if (!m.writer->write(&m.send_)) {
    ++m.stats.send_failed;
    return false;
  }
  ++m.stats.sent;
  return true;
}

int TeamPayloadLink::poll(
    const std::function<void(std::uint8_t, std::span<const std::uint8_t>)>& on_payload) {
  Impl& m = *impl_;
  {
    std::lock_guard<std::mutex> lock(m.mutex);
    m.ready = false;
  }
  const auto own = m.participant->guid().guidPrefix;
  int delivered = 0;
  fdds::SampleInfo info;
  // Bounded: the samples already queued plus a few that race in.
  for (int guard = 0;
       guard < 100000 && m.reader->take_next_sample(&m.recv_, &info) == ReturnCode_t::RETCODE_OK; ++guard) {
    if (!info.valid_data || info.sample_identity.writer_guid().guidPrefix == own) continue;
    if (m.recv_.length() > kTeamPayloadMaxBytes) {
      ++m.stats.dropped_length;
      continue;
    }
    std::span<const std::uint8_t> bytes(m.recv_.payload().data(), m.recv_.length());
    if (m.auth) {
      std::size_t len = 0;
      const auto kind = team::isSurveyDigest(bytes) ? team::TeamMessageKind::kSurveyDigest
                                                    : team::TeamMessageKind::kSurveyChunk;
      if (const char* why = m.auth->open(kind, bytes, len)) {
        ++(std::strcmp(why, "foreign team") == 0 ? m.stats.dropped_foreign_team
           : std::strcmp(why, "replayed") == 0   ? m.stats.dropped_replayed
                                                 : m.stats.dropped_forged);  // (and malformed)
        continue;
      }
      bytes = bytes.first(len);
    }
    ++m.stats.received;
    on_payload(m.recv_.player(), bytes);
    ++delivered;
  }
  return delivered;
}

bool TeamPayloadLink::waitForData(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [this] { return impl_->ready; });
}

bool TeamPayloadLink::waitForMatch(int count, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (impl_->writer_matched.load() < count || impl_->reader_matched.load() < count) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

int TeamPayloadLink::matchedReaders() const { return impl_->writer_matched.load(); }
int TeamPayloadLink::matchedWriters() const { return impl_->reader_matched.load(); }
const TeamPayloadStats& TeamPayloadLink::stats() const { return impl_->stats; }
std::vector<std::string> TeamPayloadLink::qosMismatches() const { return impl_->mismatches.messages(); }
bool TeamPayloadLink::usesBuiltinTransports() const {
  return impl_->participant->get_qos().transport().use_builtin_transports;
}

}  // namespace natlm::dds
