// RawTap (raw_tap.hpp): natlm's topics as the bytes that travel, through a type that carries bytes
// under the IDL type's name and keys.
#include "natlm/dds/raw_tap.hpp"

#include <array>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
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
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "natlm/dds/idl/CameraFramePubSubTypes.h"
#include "natlm/dds/idl/ColourBandsPubSubTypes.h"
#include "natlm/dds/idl/FieldFeaturesPubSubTypes.h"
#include "natlm/dds/idl/GameEventPubSubTypes.h"
#include "natlm/dds/idl/HeadingLikelihoodPubSubTypes.h"
#include "natlm/dds/idl/OdometryPubSubTypes.h"
#include "natlm/dds/idl/PoseHypothesesPubSubTypes.h"
#include "natlm/dds/idl/TeamPayloadPubSubTypes.h"
#include "natlm/dds/idl/TeamSummaryPubSubTypes.h"
#include "participant_guard.hpp"

namespace natlm::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;

std::int64_t systemNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::unique_ptr<fdds::TopicDataType> makeIdlType(const std::string& name) {
  std::unique_ptr<fdds::TopicDataType> types[] = {
      std::make_unique<idl::HeadingLikelihoodPubSubType>(), std::make_unique<idl::PoseHypothesesPubSubType>(),
      std::make_unique<idl::TeamSummaryPubSubType>(),       std::make_unique<idl::ColourBandsPubSubType>(),
      std::make_unique<idl::TeamPayloadPubSubType>(),       std::make_unique<idl::CameraFramePubSubType>(),
      std::make_unique<idl::OdometryPubSubType>(),          std::make_unique<idl::FieldFeaturesPubSubType>(),
      std::make_unique<idl::GameEventPubSubType>()};
  for (auto& t : types)
    if (t->getName() == name) return std::move(t);
  return nullptr;
}

struct RawBuffer {
  explicit RawBuffer(std::size_t capacity = 0) : bytes(capacity) {}
  std::uint32_t size = 0;
  std::vector<std::uint8_t> bytes;  // capacity: the type's bound
};

/// Bytes under an IDL type's name: serialize / deserialize copy, the key comes from the IDL type.
class RawType final : public fdds::TopicDataType {
 public:
  explicit RawType(std::unique_ptr<fdds::TopicDataType> idl)
      : idl_(std::move(idl)), idl_sample_(idl_->createData()), scratch_(idl_->m_typeSize) {
    setName(idl_->getName());
    m_typeSize = idl_->m_typeSize;  // (the encapsulation header included)
    m_isGetKeyDefined = idl_->m_isGetKeyDefined;
  }
  ~RawType() override { idl_->deleteData(idl_sample_); }
  RawType(const RawType&) = delete;
  RawType& operator=(const RawType&) = delete;

  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto* b = static_cast<const RawBuffer*>(data);
    if (b->size < 4 || b->size > payload->max_size) return false;
    std::memcpy(payload->data, b->bytes.data(), b->size);
    payload->length = b->size;
    payload->encapsulation = static_cast<std::uint16_t>((b->bytes[0] << 8) | b->bytes[1]);
    return true;
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    auto* b = static_cast<RawBuffer*>(data);
    if (payload->length > b->bytes.size()) {
      rejected_.fetch_add(1);
      b->size = 0;
      return false;
    }
    std::memcpy(b->bytes.data(), payload->data, payload->length);
    b->size = payload->length;
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    const std::uint32_t n = static_cast<const RawBuffer*>(data)->size;
    return [n] { return n; };
  }
  bool getKey(void* data, InstanceHandle_t* handle, bool force_md5) override {
    std::lock_guard<std::mutex> lock(mutex_);
    return decodeLocked(*static_cast<const RawBuffer*>(data)) && idl_->getKey(idl_sample_, handle, force_md5);
  }
  void* createData() override { return new RawBuffer(m_typeSize); }
  void deleteData(void* data) override { delete static_cast<RawBuffer*>(data); }

  /// Whether `b` decodes as the IDL type.
  bool decodes(const RawBuffer& b) {
    std::lock_guard<std::mutex> lock(mutex_);
    return decodeLocked(b);
  }
  std::uint64_t rejected() const { return rejected_.load(); }
  std::size_t maxBytes() const { return m_typeSize; }
  bool large() const { return m_typeSize > kRawLargeBytes; }

 private:
  bool decodeLocked(const RawBuffer& b) {
    if (b.size < 4 || b.size > scratch_.max_size) return false;
    std::memcpy(scratch_.data, b.bytes.data(), b.size);
    scratch_.length = b.size;
    scratch_.pos = 0;
    return idl_->deserialize(&scratch_, idl_sample_);
  }

  std::unique_ptr<fdds::TopicDataType> idl_;
  void* idl_sample_;
  SerializedPayload_t scratch_;
  std::mutex mutex_;
  std::atomic<std::uint64_t> rejected_{0};
};

struct RawChannel final : fdds::DataReaderListener, fdds::DataWriterListener {
  std::string name;
  RawType* type = nullptr;  // owned by the participant's TypeSupport
  fdds::Topic* topic = nullptr;
  fdds::DataReader* reader = nullptr;
  fdds::DataWriter* writer = nullptr;
  RawTap::Callback callback;
  eprosima::fastrtps::rtps::GuidPrefix_t own{};
  std::mutex take_mutex;
  RawBuffer received;
  RawBuffer to_send;
  std::atomic<int> writer_matched{0};
  std::atomic<int> reader_matched{0};

  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    writer_matched.store(s.current_count);
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    reader_matched.store(s.current_count);
  }
  void on_data_available(fdds::DataReader* r) override {
    std::lock_guard<std::mutex> lock(take_mutex);
    fdds::SampleInfo info;
    // Bounded: what is queued (history depth times instances) plus a few racing in.
    for (int guard = 0; guard < 100000 && r->take_next_sample(&received, &info) == ReturnCode_t::RETCODE_OK;
         ++guard) {
      if (!info.valid_data || received.size == 0) continue;
      if (info.sample_identity.writer_guid().guidPrefix == own) continue;
      RawArrival a;
      a.topic = name;
      a.data = received.bytes.data();
      a.size = received.size;
      a.publish_time_ns = info.source_timestamp.to_ns();
      a.receive_time_ns = systemNowNs();
      if (callback) callback(a);
    }
  }
};

}  // namespace

struct RawTap::Impl {
  RawTapOptions options;
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  std::map<std::string, std::unique_ptr<RawChannel>, std::less<>> channels;
  std::vector<RawType*> types;

  ~Impl() {
    if (participant != nullptr) {
      participant->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    }
    channels.clear();
  }

  RawChannel& channel(const std::string& topic, const std::string& idl_type) {
    if (auto it = channels.find(topic); it != channels.end()) {
      if (it->second->type->getName() != idl_type)
        throw std::logic_error("DDS topic '" + topic + "' carries " + it->second->type->getName() + ", not " +
                               idl_type);
      return *it->second;
    }
    auto idl = makeIdlType(idl_type);
    if (!idl) throw std::invalid_argument("DDS topic '" + topic + "': unknown IDL type '" + idl_type + "'");
    auto ch = std::make_unique<RawChannel>();
    ch->name = topic;
    ch->own = participant->guid().guidPrefix;
    fdds::TypeSupport found = participant->find_type(idl_type);
    if (found.empty()) {
      auto* raw = new RawType(std::move(idl));
      fdds::TypeSupport ts(raw);
      if (ts.register_type(participant) != ReturnCode_t::RETCODE_OK)
        throw std::runtime_error("DDS: registering type " + idl_type + " failed");
      types.push_back(raw);
      ch->type = raw;
    } else {
      for (RawType* t : types)
        if (t->getName() == idl_type) ch->type = t;
    }
    ch->received.bytes.resize(ch->type->maxBytes());
    ch->to_send.bytes.resize(ch->type->maxBytes());
    ch->topic = participant->create_topic(topic, idl_type, fdds::TOPIC_QOS_DEFAULT);
    if (ch->topic == nullptr) throw std::runtime_error("DDS: creating topic '" + topic + "' failed");
    return *channels.emplace(topic, std::move(ch)).first->second;
  }

  const RawChannel* find(std::string_view topic) const {
    const auto it = channels.find(topic);
    return it == channels.end() ? nullptr : it->second.get();
  }
};

RawTap::RawTap(const RawTapOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  requireDomainId(options.domain_id);
  if (options.reader_depth < 1 || options.reader_depth > 4096)
    throw std::invalid_argument("DDS: reader depth " + std::to_string(options.reader_depth) +
                                " outside 1..4096");
  if (options.large_reader_depth < 1 || options.large_reader_depth > 64)
    throw std::invalid_argument("DDS: large-sample reader depth " +
                                std::to_string(options.large_reader_depth) + " outside 1..64");
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const fdds::DomainParticipantQos probe =
      participantQosFromProfiles(options.profile_files, options.participant_profile);
  const NetworkAllowance allow{options.allow_builtin_transports, options.allow_network_profile};
  requireLoopbackOnly(probe, options.participant_profile, allow, "participant profile");
  impl_->participant = factory->create_participant_with_profile(
      static_cast<fdds::DomainId_t>(options.domain_id), options.participant_profile);
  if (impl_->participant == nullptr)
    throw std::runtime_error("DDS: creating participant with profile '" + options.participant_profile +
                             "' on domain " + std::to_string(options.domain_id) + " failed");
  requireLoopbackOnly(impl_->participant->get_qos(), options.participant_profile, allow, "participant");
  impl_->publisher = impl_->participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  impl_->subscriber = impl_->participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (impl_->publisher == nullptr || impl_->subscriber == nullptr)
    throw std::runtime_error("DDS: creating the publisher or subscriber failed");
}

RawTap::~RawTap() = default;

void RawTap::subscribe(const std::string& topic, const std::string& idl_type, Callback callback) {
  RawChannel& ch = impl_->channel(topic, idl_type);
  if (ch.reader != nullptr) throw std::logic_error("DDS topic '" + topic + "' is read once per RawTap");
  ch.callback = std::move(callback);
  fdds::DataReaderQos qos;
  const auto& profile = impl_->options.reader_profile;
  if (impl_->subscriber->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("DDS: reader profile '" + profile + "' not found");
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = impl_->options.reader_depth;
  if (ch.type->large()) {
    qos.history().depth = impl_->options.large_reader_depth;
    qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  }
  ch.reader = impl_->subscriber->create_datareader(ch.topic, qos, &ch);
  if (ch.reader == nullptr) throw std::runtime_error("DDS: creating the reader of '" + topic + "' failed");
}

void RawTap::advertise(const std::string& topic, const std::string& idl_type) {
  RawChannel& ch = impl_->channel(topic, idl_type);
  if (ch.writer != nullptr) return;
  const auto& profile = impl_->options.writer_profile;
  fdds::DataWriterQos qos;
  if (impl_->publisher->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("DDS: writer profile '" + profile + "' not found");
  if (ch.type->large())
    qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  ch.writer = impl_->publisher->create_datawriter(ch.topic, qos, &ch);
  if (ch.writer == nullptr)
    throw std::runtime_error("DDS: creating the writer of '" + topic + "' with profile '" + profile +
                             "' failed");
}

bool RawTap::write(std::string_view topic, const std::uint8_t* data, std::size_t size) {
  const auto it = impl_->channels.find(topic);
  if (it == impl_->channels.end() || it->second->writer == nullptr)
    throw std::logic_error("RawTap::write: topic '" + std::string(topic) + "' not advertised");
  RawChannel& ch = *it->second;
  if (size < 4 || size > ch.to_send.bytes.size()) return false;
  std::memcpy(ch.to_send.bytes.data(), data, size);
  ch.to_send.size = static_cast<std::uint32_t>(size);
  if (!ch.type->decodes(ch.to_send)) return false;
  return ch.writer->write(&ch.to_send);
}

int RawTap::matched(std::string_view topic) const {
  const RawChannel* ch = impl_->find(topic);
  if (ch == nullptr) return 0;
  return ch->writer != nullptr ? ch->writer_matched.load() : ch->reader_matched.load();
}

bool RawTap::waitForMatch(std::string_view topic, int count, std::chrono::milliseconds timeout) const {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (matched(topic) >= count) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

std::uint64_t RawTap::rejected() const {
  std::uint64_t n = 0;
  for (const RawType* t : impl_->types) n += t->rejected();
  return n;
}

int RawTap::domainId() const { return impl_->options.domain_id; }

std::vector<std::string> rawIdlTypeNames() {
  return {"natlm::idl::HeadingLikelihood", "natlm::idl::PoseHypotheses", "natlm::idl::TeamSummary",
          "natlm::idl::ColourBands",       "natlm::idl::TeamPayload",    "natlm::idl::CameraFrame",
          "natlm::idl::Odometry",          "natlm::idl::FieldFeatures",  "natlm::idl::GameEvent"};
}

std::size_t rawMaxBytes(const std::string& idl_type) {
  const auto t = makeIdlType(idl_type);
  return t ? t->m_typeSize : 0;
}

}  // namespace natlm::dds
