// Recording costs: McapWriter::addMessage and Recorder::push of a heading likelihood's bytes (1520
// bytes, natlm's largest sample) into a file under the temp dir, and DdsBus::publish of a heading
// likelihood with no reader and with a RawTap reader feeding a Recorder (what `natlm record`
// subscribed to a module's topic adds to the module's publish, measured in one process); the same
// for a 320 x 240 BGR camera frame (the simulator's, 230 kB) on the frame profiles.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

#include "dds_test_support.hpp"
#include "natlm/dds/dds_bus.hpp"
#include "natlm/dds/raw_tap.hpp"
#include "natlm/record/mcap_writer.hpp"
#include "natlm/record/recorder.hpp"

using namespace natlm;

namespace {

std::string tempFile(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("natlm-bench-record." + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::vector<std::uint8_t> headingBytes() {
  std::vector<std::uint8_t> b(1520, 0x5A);
  b[0] = 0, b[1] = 1, b[4] = 0, b[5] = 1;
  return b;
}

void BM_McapWriterAddMessage(benchmark::State& state) {
  const auto b = headingBytes();
  record::McapWriter w(tempFile("writer.mcap"));
  const auto c =
      w.addChannel(w.addSchema("natlm::idl::HeadingLikelihood", "omgidl", "x"), "natlm/heading", "cdr", {});
  std::uint32_t seq = 0;
  for (auto _ : state) {
    w.addMessage(c, seq, seq, seq, b.data(), b.size());
    ++seq;
  }
  w.finish();
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(b.size()));
  std::filesystem::remove(w.path());
}
BENCHMARK(BM_McapWriterAddMessage);

// push() as a receive thread calls it, into a queue with room for every sample (4000 into 4096
// slots; the writer thread drains at the same time): the cost on the thread handing samples over.
void BM_RecorderPush(benchmark::State& state) {
  const auto b = headingBytes();
  record::Recorder r(tempFile("recorder.mcap"), 4096);
  const int t = r.addTopic({"natlm/heading", "natlm::idl::HeadingLikelihood"});
  for (auto _ : state) benchmark::DoNotOptimize(r.push(t, 42, b.data(), b.size(), 1, 2));
  r.finish();
  const auto s = r.stats();
  state.counters["dropped_share"] =
      static_cast<double>(s.dropped_queue_full) / static_cast<double>(s.received);
  state.SetItemsProcessed(state.iterations());
  std::filesystem::remove(r.path());
}
BENCHMARK(BM_RecorderPush)->Iterations(4000)->Repetitions(5)->ReportAggregatesOnly(true);

// Sustained: every sample written (push retried while the queue is full): the recorder's throughput.
void BM_RecorderSustained(benchmark::State& state) {
  const auto b = headingBytes();
  record::Recorder r(tempFile("sustained.mcap"), 4096);
  const int t = r.addTopic({"natlm/heading", "natlm::idl::HeadingLikelihood"});
  for (auto _ : state)
    for (int guard = 0; guard < 1000000 && !r.push(t, 42, b.data(), b.size(), 1, 2); ++guard)
      std::this_thread::yield();
  r.finish();
  state.SetItemsProcessed(static_cast<std::int64_t>(r.stats().written));
  state.SetBytesProcessed(static_cast<std::int64_t>(r.stats().written * b.size()));
  std::filesystem::remove(r.path());
}
BENCHMARK(BM_RecorderSustained)->UseRealTime();

/// A RawTap reading `topic` on `domain` into a Recorder, in this process: what `natlm record` does.
struct TapIntoRecorder {
  TapIntoRecorder(int domain, const std::string& profile, const record::TopicType& topic,
                  const std::string& file, std::size_t frame_slots) {
    dds::RawTapOptions o;
    o.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml"};
    o.participant_profile = profile;
    o.domain_id = domain;
    tap = std::make_unique<dds::RawTap>(o);
    rec = std::make_unique<record::Recorder>(tempFile(file), 4096, frame_slots);
    const int t = rec->addTopic(topic);
    tap->subscribe(topic.topic, topic.idl_type, [this, t, domain](const dds::RawArrival& a) {
      rec->push(t, domain, a.data, a.size, a.publish_time_ns, a.receive_time_ns);
    });
  }
  /// Stops the tap and finishes the file (then removed): the share of `published` samples written.
  double finish(std::int64_t published) {
    tap.reset();
    rec->finish();
    std::filesystem::remove(rec->path());
    return static_cast<double>(rec->stats().written) / static_cast<double>(published);
  }
  std::unique_ptr<dds::RawTap> tap;
  std::unique_ptr<record::Recorder> rec;
};

// A module's publish() of a heading likelihood on the sensor QoS, with range(0) RawTap readers
// (each feeding a Recorder) matched on the topic.
void BM_PublishWithRecorder(benchmark::State& state) {
  const int domain = dds::test::domainFor("bench_record" + std::to_string(state.range(0)));
  dds::DdsBus bus(dds::test::localOptions("natlm_local", domain, false));
  bus.advertise("natlm/heading", "HeadingLikelihood");
  std::unique_ptr<TapIntoRecorder> recorder;
  if (state.range(0) > 0) {
    recorder = std::make_unique<TapIntoRecorder>(
        domain, "natlm_local", record::TopicType{"natlm/heading", "natlm::idl::HeadingLikelihood"},
        "publish.mcap", 0);
    if (!bus.waitForMatch("natlm/heading", 1, std::chrono::seconds(10))) state.SkipWithError("no match");
  }
  HeadingLikelihood h = dds::test::makeSample(1);
  for (auto _ : state) {
    ++h.stamp_us;
    bus.publish("natlm/heading", h);
  }
  state.SetItemsProcessed(state.iterations());
  if (recorder) state.counters["recorded_share"] = recorder->finish(state.iterations());
}
BENCHMARK(BM_PublishWithRecorder)->Arg(0)->Arg(1)->UseRealTime();

// A source's publish() of a 320 x 240 BGR camera frame on natlm/camera (natlm_frame_writer), with
// range(0) RawTap readers feeding a Recorder with 16 frame slots.
void BM_PublishFrameWithRecorder(benchmark::State& state) {
  const int domain = dds::test::domainFor("bench_record_frame" + std::to_string(state.range(0)));
  // (shared memory only: Google Benchmark runs this function several times, and participants on
  // natlm_local find each other by a range of unicast ports that a process's later ones leave)
  auto options = dds::test::localOptions("natlm_local_shm", domain, false);
  options.topic_qos["natlm/camera"] = dds::TopicQos{"natlm_frame_writer", "natlm_frame_reader", 0.0};
  dds::DdsBus bus(options);
  bus.advertise("natlm/camera", "CameraFrame");
  std::unique_ptr<TapIntoRecorder> recorder;
  if (state.range(0) > 0) {
    recorder = std::make_unique<TapIntoRecorder>(domain, "natlm_local_shm",
                                                 record::TopicType{"natlm/camera", "natlm::idl::CameraFrame"},
                                                 "frames.mcap", 16);
    if (!bus.waitForMatch("natlm/camera", 1, std::chrono::seconds(10))) state.SkipWithError("no match");
  }
  std::vector<std::uint8_t> pixels(320 * 240 * 3, 0x77);
  CameraFrame f;
  f.stamp_us = 1;
  f.player = 1;
  f.image = ImageView{pixels.data(), 320, 240, 320 * 3, PixelFormat::kBgr8};
  f.intrinsics = CameraIntrinsics{320, 240, 300.0, 300.0, 159.5, 119.5, 0.5};
  for (auto _ : state) {
    ++f.stamp_us;
    bus.publish("natlm/camera", f);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(pixels.size()));
  if (recorder) state.counters["recorded_share"] = recorder->finish(state.iterations());
}
BENCHMARK(BM_PublishFrameWithRecorder)->Arg(0)->Arg(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
