// Recorder (recorder.hpp): the bounded queue and its writer thread.
#include "natlm/record/recorder.hpp"

#include <chrono>
#include <cstring>
#include <stdexcept>

namespace natlm::record {

Recorder::Recorder(const std::string& path, std::size_t queue_capacity)
    : writer_(path), slots_(queue_capacity) {
  if (queue_capacity == 0) throw std::invalid_argument("natlm record: queue capacity must be at least 1");
  bytes_.store(writer_.bytesWritten());
  thread_ = std::thread([this] { run(); });
}

Recorder::~Recorder() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

int Recorder::addTopic(const TopicType& topic) {
  std::lock_guard<std::mutex> lock(mutex_);
  (void)idlText(topic.idl_type);  // throws for a type without IDL
  topics_.push_back(topic);
  return static_cast<int>(topics_.size() - 1);
}

bool Recorder::push(int topic, int domain, const std::uint8_t* data, std::size_t size,
                    std::int64_t publish_time_ns, std::int64_t receive_time_ns) {
  received_.fetch_add(1, std::memory_order_relaxed);
  if (size > kRecordSampleMaxBytes || size < 6) {
    dropped_malformed_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (count_ == slots_.size() || stop_) {
    lock.unlock();
    dropped_full_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  Slot& s = slots_[(head_ + count_) % slots_.size()];
  s.topic = topic;
  s.domain = domain;
  s.size = static_cast<std::uint32_t>(size);
  s.publish_ns = publish_time_ns;
  s.receive_ns = receive_time_ns;
  std::memcpy(s.bytes.data(), data, size);
  const bool was_empty = count_ == 0;
  ++count_;
  lock.unlock();
  if (was_empty) cv_.notify_one();
  return true;
}

void Recorder::writeSlot(const Slot& s) {
  const int team = s.bytes[4], player = s.bytes[5];  // the keys, right after the encapsulation header
  auto key = std::make_tuple(s.topic, s.domain, team, player);
  auto it = channels_.find(key);
  if (it == channels_.end()) {
    const TopicType& t = topics_.at(static_cast<std::size_t>(s.topic));
    auto sid = schema_ids_.find(t.idl_type);
    if (sid == schema_ids_.end())
      sid =
          schema_ids_.emplace(t.idl_type, writer_.addSchema(t.idl_type, "omgidl", idlText(t.idl_type))).first;
    const McapMetadata meta = {{"domain", std::to_string(s.domain)},
                               {"team", std::to_string(team)},
                               {"player", std::to_string(player)}};
    it = channels_.emplace(key, ChannelState{writer_.addChannel(sid->second, t.topic, "cdr", meta), 0}).first;
    channel_count_.store(channels_.size());
  }
  const auto ns = [](std::int64_t v) { return static_cast<std::uint64_t>(v < 0 ? 0 : v); };
  writer_.addMessage(it->second.id, it->second.sequence++, ns(s.receive_ns), ns(s.publish_ns), s.bytes.data(),
                     s.size);
  written_.fetch_add(1, std::memory_order_relaxed);
}

void Recorder::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait_for(lock, std::chrono::milliseconds(100), [this] { return count_ > 0 || stop_; });
    const std::size_t n = count_, head = head_;
    if (n == 0 && stop_) return;
    lock.unlock();
    // Slots [head, head + n) are the writer's until it gives them back: push() fills only free ones.
    try {
      for (std::size_t i = 0; i < n; ++i) writeSlot(slots_[(head + i) % slots_.size()]);
      if (n > 0) writer_.flush();
    } catch (const std::exception& e) {
      lock.lock();
      error_ = e.what();
      stop_ = true;
      return;
    }
    bytes_.store(writer_.bytesWritten());
    lock.lock();
    head_ = (head_ + n) % slots_.size();
    count_ -= n;
  }
}

RecorderStats Recorder::stats() const {
  RecorderStats s;
  s.received = received_.load();
  s.written = written_.load();
  s.dropped_queue_full = dropped_full_.load();
  s.dropped_malformed = dropped_malformed_.load();
  s.bytes = bytes_.load();
  s.channels = channel_count_.load();
  return s;
}

void Recorder::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (!error_.empty()) throw std::runtime_error(error_);
  writer_.finish();
  bytes_.store(writer_.bytesWritten());
}

}  // namespace natlm::record
