// The typed channels behind DdsBus (dds_channel.hpp): one template over (C++ type, IDL type).
#include "dds_channel.hpp"

#include <chrono>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "natlm/dds/convert.hpp"
#include "natlm/dds/dds_bus.hpp"
#include "natlm/dds/idl/CameraFramePubSubTypes.h"
#include "natlm/dds/idl/ColourBandsPubSubTypes.h"
#include "natlm/dds/idl/FieldFeaturesPubSubTypes.h"
#include "natlm/dds/idl/GameEventPubSubTypes.h"
#include "natlm/dds/idl/HeadingLikelihoodPubSubTypes.h"
#include "natlm/dds/idl/OdometryPubSubTypes.h"
#include "natlm/dds/idl/PoseHypothesesPubSubTypes.h"
#include "natlm/dds/idl/TeamSummaryPubSubTypes.h"

namespace natlm::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

std::int64_t systemNowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// HeadingLikelihood, CameraFrame and the firmware's inputs lack a team field in C++: the bus's team
// goes into their key.
bool toIdlWithTeam(const HeadingLikelihood& in, std::uint8_t team, idl::HeadingLikelihood& out) {
  return toIdl(in, team, out);
}
bool toIdlWithTeam(const CameraFrame& in, std::uint8_t team, idl::CameraFrame& out) {
  return toIdl(in, team, out);
}
bool toIdlWithTeam(const Odometry& in, std::uint8_t team, idl::Odometry& out) { return toIdl(in, team, out); }
bool toIdlWithTeam(const FieldFeatures& in, std::uint8_t team, idl::FieldFeatures& out) {
  return toIdl(in, team, out);
}
bool toIdlWithTeam(const GameEvent& in, std::uint8_t team, idl::GameEvent& out) {
  return toIdl(in, team, out);
}
template <class Cpp, class Idl>
bool toIdlWithTeam(const Cpp& in, std::uint8_t, Idl& out) {
  return toIdl(in, out);
}

template <class Cpp, class Idl, class PubSub>
class TypedChannel final : public Channel {
 public:
  using Channel::Channel;
  fdds::TypeSupport makeTypeSupport() const override { return fdds::TypeSupport(new PubSub()); }

  bool write(const void* cpp, std::uint8_t team) override {
    if (!toIdlWithTeam(*static_cast<const Cpp*>(cpp), team, send_)) return false;
    return writer->write(&send_);
  }
  bool writeIdl(const void* idl) override { return writer->write(const_cast<void*>(idl)); }

  int drain(const eprosima::fastrtps::rtps::GuidPrefix_t& own, const VerifyContext& ctx,
            bool check_age) override {
    int delivered = 0;
    fdds::SampleInfo info;
    // Bounded: at most the samples already queued plus a few that race in.
    for (int guard = 0; guard < 100000 && reader->take_next_sample(&recv_, &info) == ReturnCode_t::RETCODE_OK;
         ++guard) {
      if (!info.valid_data) continue;  // instance state changes (writer gone) carry no data
      if (info.sample_identity.writer_guid().guidPrefix == own) continue;
      VerifyContext c = ctx;
      const std::int64_t now = systemNowUs();
      if (check_age) c.now_us = now;
      if (fromIdl(recv_, cpp_) != nullptr || (verify != nullptr && verify(&cpp_, c) != nullptr)) {
        ++stats.dropped_invalid;
        continue;
      }
      stats.latency_last_us = now - static_cast<std::int64_t>(info.source_timestamp.to_ns() / 1000);
      if (stats.latency_last_us > stats.latency_max_us) stats.latency_max_us = stats.latency_last_us;
      ++stats.received;
      last_rx = std::chrono::steady_clock::now();
      any_rx = true;
      stale_counted = 0;
      for (auto& cb : callbacks) {
        cb(&cpp_);
        ++delivered;
      }
    }
    return delivered;
  }

 private:
  Idl send_{};
  Idl recv_{};
  Cpp cpp_{};
};

}  // namespace

std::unique_ptr<Channel> makeChannel(const std::string& topic, const std::string& type, DataSignal& signal,
                                     QosMismatchLog& mismatches) {
  if (type == RepresentationName<HeadingLikelihood>::value)
    return std::make_unique<
        TypedChannel<HeadingLikelihood, idl::HeadingLikelihood, idl::HeadingLikelihoodPubSubType>>(
        topic, type, signal, mismatches);
  if (type == RepresentationName<PoseHypotheses>::value)
    return std::make_unique<TypedChannel<PoseHypotheses, idl::PoseHypotheses, idl::PoseHypothesesPubSubType>>(
        topic, type, signal, mismatches);
  if (type == RepresentationName<TeamSummary>::value)
    return std::make_unique<TypedChannel<TeamSummary, idl::TeamSummary, idl::TeamSummaryPubSubType>>(
        topic, type, signal, mismatches);
  if (type == RepresentationName<ColourBands>::value)
    return std::make_unique<TypedChannel<ColourBands, idl::ColourBands, idl::ColourBandsPubSubType>>(
        topic, type, signal, mismatches);
  if (type == RepresentationName<CameraFrame>::value)
    return std::make_unique<TypedChannel<CameraFrame, idl::CameraFrame, idl::CameraFramePubSubType>>(
        topic, type, signal, mismatches);
  if (type == RepresentationName<Odometry>::value)
    return std::make_unique<TypedChannel<Odometry, idl::Odometry, idl::OdometryPubSubType>>(
        topic, type, signal, mismatches);
  if (type == RepresentationName<FieldFeatures>::value)
    return std::make_unique<TypedChannel<FieldFeatures, idl::FieldFeatures, idl::FieldFeaturesPubSubType>>(
        topic, type, signal, mismatches);
  if (type == RepresentationName<GameEvent>::value)
    return std::make_unique<TypedChannel<GameEvent, idl::GameEvent, idl::GameEventPubSubType>>(
        topic, type, signal, mismatches);
  return nullptr;
}

std::vector<std::string> ddsTypeNames() {
  return {std::string(RepresentationName<HeadingLikelihood>::value),
          std::string(RepresentationName<PoseHypotheses>::value),
          std::string(RepresentationName<TeamSummary>::value),
          std::string(RepresentationName<ColourBands>::value),
          std::string(RepresentationName<CameraFrame>::value),
          std::string(RepresentationName<Odometry>::value),
          std::string(RepresentationName<FieldFeatures>::value),
          std::string(RepresentationName<GameEvent>::value)};
}

bool ddsOnListedTopicsOnly(std::string_view type) {
  return type == RepresentationName<CameraFrame>::value || type == RepresentationName<Odometry>::value ||
         type == RepresentationName<FieldFeatures>::value || type == RepresentationName<GameEvent>::value;
}

bool ddsSupports(std::string_view type) {
  for (const auto& n : ddsTypeNames())
    if (n == type) return true;
  return false;
}

}  // namespace natlm::dds
