#pragma once
// One natlm topic on Fast DDS: its Topic, DataWriter, DataReader, listeners and the preallocated
// samples they convert through (private to modules/dds).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "natlm/interfaces/bus.hpp"
#include "qos_mismatch.hpp"

namespace natlm::dds {

/// Wakes DdsBus::waitForData() from the readers' listener threads.
struct DataSignal {
  std::mutex mutex;
  std::condition_variable cv;
  bool ready = false;
  void notify() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      ready = true;
    }
    cv.notify_all();
  }
};

class Channel : public eprosima::fastdds::dds::DataWriterListener, public eprosima::fastdds::dds::DataReaderListener {
 public:
  Channel(std::string topic_name, std::string type_name, DataSignal& signal, QosMismatchLog& mismatches)
      : name(std::move(topic_name)), type(std::move(type_name)), signal_(signal), mismatches_(mismatches) {}
  ~Channel() override = default;

  /// The generated TopicDataType of this channel's IDL type.
  virtual eprosima::fastdds::dds::TypeSupport makeTypeSupport() const = 0;
  /// Converts `cpp` (the C++ representation) and writes it; false if it does not fit or the write failed.
  virtual bool write(const void* cpp, std::uint8_t team) = 0;
  /// Writes an IDL sample as is.
  virtual bool writeIdl(const void* idl) = 0;
  /// Takes every waiting sample, verifies and delivers it; returns the callbacks run.
  virtual int drain(const eprosima::fastrtps::rtps::GuidPrefix_t& own, const VerifyContext& ctx, bool check_age) = 0;

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    writer_matched.store(s.current_count);
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    reader_matched.store(s.current_count);
  }
  void on_data_available(eprosima::fastdds::dds::DataReader*) override { signal_.notify(); }
  void on_offered_incompatible_qos(eprosima::fastdds::dds::DataWriter*,
                                   const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override {
    mismatches_.report(name, true, static_cast<int>(s.last_policy_id));
  }
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override {
    mismatches_.report(name, false, static_cast<int>(s.last_policy_id));
  }

  std::string name;
  std::string type;
  eprosima::fastdds::dds::Topic* topic = nullptr;
  eprosima::fastdds::dds::DataWriter* writer = nullptr;
  eprosima::fastdds::dds::DataReader* reader = nullptr;
  std::vector<Bus::ErasedCallback> callbacks;
  Bus::ErasedVerify verify = nullptr;
  TopicStats stats;
  std::atomic<int> writer_matched{0};
  std::atomic<int> reader_matched{0};
  // Staleness, the receiver's measure (TopicQos::stale_after_ms): periods since the last sample.
  std::chrono::steady_clock::duration stale_after{};
  std::chrono::steady_clock::time_point last_rx{};
  bool any_rx = false;
  std::uint64_t stale_counted = 0;  // periods of the current gap already counted

  /// Counts the periods of `stale_after` that passed since the last sample (once each).
  void countStale(std::chrono::steady_clock::time_point now) {
    if (stale_after.count() <= 0 || !any_rx) return;
    const auto periods = static_cast<std::uint64_t>((now - last_rx) / stale_after);
    if (periods > stale_counted) {
      stats.deadline_missed += periods - stale_counted;
      stale_counted = periods;
    }
  }

 private:
  DataSignal& signal_;
  QosMismatchLog& mismatches_;
};

/// Creates the channel for a C++ representation name; nullptr if DDS cannot carry it.
std::unique_ptr<Channel> makeChannel(const std::string& topic, const std::string& type, DataSignal& signal,
                                     QosMismatchLog& mismatches);

}  // namespace natlm::dds
