// Recorder (recorder.hpp): the bounded queue and its writer thread.
#include "natlm/record/recorder.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace natlm::record {

Recorder::Queue::Queue(std::size_t n, std::size_t bytes) : slots(n) {
  for (Slot& s : slots) s.bytes.resize(bytes);
}

Recorder::Recorder(const std::string& path, std::size_t queue_capacity, std::size_t large_capacity)
    : writer_(path),
      small_(queue_capacity, kRecordSampleMaxBytes),
      large_(std::min<std::size_t>(large_capacity, 256), kRecordLargeMaxBytes) {
  if (queue_capacity == 0) throw std::invalid_argument("natlm record: queue capacity must be at least 1");
  if (large_capacity > 256)
    throw std::invalid_argument("natlm record: camera frame queue capacity " +
                                std::to_string(large_capacity) + " above 256");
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
  if (size > kRecordLargeMaxBytes || size < 6) {
    dropped_malformed_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  Queue& q = size > kRecordSampleMaxBytes ? large_ : small_;
  std::unique_lock<std::mutex> lock(mutex_);
  if (q.count == q.slots.size() || stop_) {
    lock.unlock();
    dropped_full_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  Slot& s = q.slots[(q.head + q.count) % q.slots.size()];
  s.topic = topic;
  s.domain = domain;
  s.size = static_cast<std::uint32_t>(size);
  s.publish_ns = publish_time_ns;
  s.receive_ns = receive_time_ns;
  std::memcpy(s.bytes.data(), data, size);
  const bool was_empty = small_.count + large_.count == 0;
  ++q.count;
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

void Recorder::writeTaken(Queue& q) {
  for (std::size_t i = 0; i < q.taken; ++i) writeSlot(q.slots[(q.head + i) % q.slots.size()]);
}

void Recorder::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait_for(lock, std::chrono::milliseconds(100),
                 [this] { return small_.count + large_.count > 0 || stop_; });
    small_.taken = small_.count;
    large_.taken = large_.count;
    if (small_.taken + large_.taken == 0 && stop_) return;
    lock.unlock();
    // The taken slots are the writer's until it gives them back: push() fills only free ones.
    try {
      writeTaken(small_);
      writeTaken(large_);
      if (small_.taken + large_.taken > 0) writer_.flush();
    } catch (const std::exception& e) {
      lock.lock();
      error_ = e.what();
      stop_ = true;
      return;
    }
    bytes_.store(writer_.bytesWritten());
    lock.lock();
    for (Queue* q : {&small_, &large_}) {
      if (q->slots.empty()) continue;
      q->head = (q->head + q->taken) % q->slots.size();
      q->count -= q->taken;
      q->taken = 0;
    }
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
