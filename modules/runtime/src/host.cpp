// The host loop (host.hpp).
#include "natlm/runtime/host.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "natlm/core/config.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/runtime/hybrid_bus.hpp"
#include "natlm/runtime/remap_check.hpp"
#include "natlm/team/team_auth.hpp"

namespace natlm::runtime {

namespace {

/// The system topic a module's port name becomes under its remap.
std::string_view resolved(const ModuleSpec& spec, std::string_view topic) {
  const auto it = spec.remap.find(topic);
  return it == spec.remap.end() ? topic : std::string_view(it->second);
}

}  // namespace

struct Host::Instance {
  ModuleSpec spec;
  LoadedModule loaded;
  std::unique_ptr<RemappingBus> bus;
  std::int64_t period_us = 0;
  std::int64_t next_us = 0;
  std::chrono::steady_clock::duration budget{};
  // tick costs: since the start, and since the last status line
  std::uint64_t ticks = 0, over = 0, line_ticks = 0, line_over = 0;
  std::chrono::steady_clock::duration total{}, longest{}, line_total{}, line_longest{};
};

Host::Host(const HostConfig& config) : config_(config) {
  local_ = std::make_unique<InProcessBus>(config.verify);
  if (config.dds) {
    // The team channel's authenticator is the process's: this robot's team under its team's key.
    dds::configureTeamSummaryAuth(config.team_key.empty()
                                      ? team::demoTeamKey()
                                      : team::loadTeamKey(Config::load(config.team_key.string())),
                                  config.robot.team);
    remote_ = std::make_unique<dds::DdsBus>(*config.dds);
  }
  if (config.dds && config.team_dds) team_ = std::make_unique<dds::DdsBus>(*config.team_dds);
  bus_ = std::make_unique<HybridBus>(*local_, remote_.get(), team_.get());
  auto dirs = config.plugin_dirs;
  for (auto& d : defaultPluginDirs()) dirs.push_back(d);
  for (const auto& spec : config.modules) {
    auto inst = std::make_unique<Instance>();
    inst->spec = spec;
    try {
      inst->loaded = createModule(spec.plugin, dirs, loadWithOverrides(spec.config.string(), spec.overrides),
                                  config.robot);
    } catch (const std::exception& e) {
      throw std::runtime_error("module '" + spec.name + "': " + e.what());
    }
    checkRemaps(spec, inst->loaded.module->info(), "module '" + spec.name + "'");
    inst->bus = std::make_unique<RemappingBus>(*bus_, spec.remap);
    inst->period_us = std::max<std::int64_t>(1, std::llround(1e6 / spec.rate_hz));
    inst->budget = spec.budget_ms > 0.0 ? std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                              std::chrono::duration<double, std::milli>(spec.budget_ms))
                                        : std::chrono::microseconds(inst->period_us);
    instances_.push_back(std::move(inst));
  }
  // Inputs no module here publishes: the firmware (Host::bus()) or another process over DDS must.
  for (const auto& inst : instances_)
    for (const PortInfo& in : inst->loaded.module->info().inputs) {
      const std::string_view topic = resolved(inst->spec, in.topic);
      bool fed = false;
      for (const auto& other : instances_)
        for (const PortInfo& out : other->loaded.module->info().outputs)
          fed = fed || (other != inst && resolved(other->spec, out.topic) == topic);
      if (fed) continue;
      const dds::DdsBus* over = static_cast<const HybridBus&>(*bus_).route(topic);
      const bool remote = over != nullptr && over->carries(topic, in.type);
      wiring_notes_.push_back("module '" + inst->spec.name + "': input " + std::string(topic) + " (" +
                              std::string(in.type) + ") is published by no module of this host" +
                              (remote ? ": it must come over DDS or from the firmware"
                                      : ": the firmware must publish it on the host's bus"));
    }
  // Connect after every module exists, so a module's first publish finds its subscribers.
  for (auto& inst : instances_) inst->loaded.module->connect(*inst->bus);
}

Host::~Host() = default;

Bus& Host::bus() { return *bus_; }
std::size_t Host::moduleCount() const { return instances_.size(); }
const ModuleInfo& Host::moduleInfo(std::size_t i) const { return instances_.at(i)->loaded.module->info(); }
const std::string& Host::moduleName(std::size_t i) const { return instances_.at(i)->spec.name; }

ModuleTiming Host::timing(std::size_t i) const {
  const Instance& inst = *instances_.at(i);
  using us = std::chrono::duration<double, std::micro>;
  ModuleTiming t;
  t.ticks = inst.ticks;
  t.mean_us = inst.ticks > 0 ? us(inst.total).count() / static_cast<double>(inst.ticks) : 0.0;
  t.max_us = us(inst.longest).count();
  t.over_budget = inst.over;
  t.budget_us = us(inst.budget).count();
  return t;
}

std::string Host::statusLine(double elapsed_s, double period_s) {
  std::string line;
  char buf[256];
  std::snprintf(buf, sizeof buf, "t=%.0fs", elapsed_s);
  line += buf;
  for (const auto& topic : bus_->topics()) {
    const TopicStats s = bus_->stats(topic);
    TopicStats& last = last_stats_[topic];
    const double pub = static_cast<double>(s.published - last.published) / period_s;
    const double rx = static_cast<double>(s.received - last.received) / period_s;
    const auto drops =
        (s.dropped_invalid + s.dropped_injected) - (last.dropped_invalid + last.dropped_injected);
    std::snprintf(buf, sizeof buf, " | %s pub %.0f/s rx %.0f/s drop %llu deadline %llu lat %.2f/%.2f ms",
                  topic.c_str(), pub, rx, static_cast<unsigned long long>(drops),
                  static_cast<unsigned long long>(s.deadline_missed - last.deadline_missed),
                  static_cast<double>(s.latency_last_us) / 1000.0,
                  static_cast<double>(s.latency_max_us) / 1000.0);
    line += buf;
    last = s;
  }
  for (auto& inst : instances_) {
    using ms = std::chrono::duration<double, std::milli>;
    const double mean =
        inst->line_ticks > 0 ? ms(inst->line_total).count() / static_cast<double>(inst->line_ticks) : 0.0;
    std::snprintf(buf, sizeof buf, " | %s tick %.3f/%.3f ms over %.1f ms: %llu", inst->spec.name.c_str(),
                  mean, ms(inst->line_longest).count(), ms(inst->budget).count(),
                  static_cast<unsigned long long>(inst->line_over));
    line += buf;
    inst->line_ticks = inst->line_over = 0;
    inst->line_total = inst->line_longest = {};
  }
  if (remote_) remote_->resetLatency();
  if (team_) team_->resetLatency();
  return line;
}

void Host::step(std::int64_t now_us) {
  for (auto& inst : instances_) {
    if (inst->ticks == 0 && inst->next_us == 0) inst->next_us = now_us;
    if (now_us < inst->next_us) continue;
    const auto t0 = std::chrono::steady_clock::now();
    inst->loaded.module->tick(*inst->bus, now_us);
    const auto took = std::chrono::steady_clock::now() - t0;
    const bool over = took > inst->budget;
    ++inst->ticks;
    ++inst->line_ticks;
    inst->over += over;
    inst->line_over += over;
    inst->total += took;
    inst->line_total += took;
    inst->longest = std::max(inst->longest, took);
    inst->line_longest = std::max(inst->line_longest, took);
    inst->next_us += inst->period_us;
    if (inst->next_us <= now_us) inst->next_us = now_us + inst->period_us;  // fell behind: skip, do not burst
  }
  bus_->poll();
}

void Host::run(double seconds, const std::atomic<bool>& stop, std::ostream* status) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto end =
      seconds > 0.0
          ? start + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(seconds))
          : clock::time_point::max();
  const auto status_period =
      std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(config_.status_period_s));
  auto next_status = start + status_period;
  if (status != nullptr)
    for (const auto& note : wiring_notes_) *status << "natlm run: " << note << std::endl;
  bool first_status = true;
  // The host clock: the system clock (stamps comparable across processes), scheduled by the
  // steady clock's elapsed time so that a system clock step does not stall or burst the ticks.
  const auto system_start_us = std::chrono::duration_cast<std::chrono::microseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count();
  while (!stop.load() && clock::now() < end) {
    const auto now = clock::now();
    step(system_start_us + std::chrono::duration_cast<std::chrono::microseconds>(now - start).count());
    if (status != nullptr && now >= next_status) {
      if (first_status) {  // an input nobody fed in a whole status period: say which
        first_status = false;
        for (const auto& inst : instances_)
          for (const PortInfo& in : inst->loaded.module->info().inputs) {
            const std::string_view topic = resolved(inst->spec, in.topic);
            if (bus_->stats(topic).received == 0)
              *status << "natlm run: module '" << inst->spec.name << "': nothing arrived on " << topic << " ("
                      << in.type << ") in " << config_.status_period_s << " s" << std::endl;
          }
      }
      *status << statusLine(std::chrono::duration<double>(now - start).count(), config_.status_period_s)
              << std::endl;
      next_status += status_period;
    }
    // Sleep until the next tick, waking early for DDS data.
    const std::int64_t now_us =
        system_start_us + std::chrono::duration_cast<std::chrono::microseconds>(clock::now() - start).count();
    auto wake = std::min(end, next_status);
    for (const auto& inst : instances_)
      wake = std::min(
          wake, clock::now() + std::chrono::microseconds(std::max<std::int64_t>(0, inst->next_us - now_us)));
    const auto wait = std::max(clock::duration::zero(), wake - clock::now());
    const auto capped = std::min<clock::duration>(wait, std::chrono::milliseconds(50));  // re-check stop
    if (remote_)
      remote_->waitForData(std::chrono::duration_cast<std::chrono::microseconds>(capped));
    else
      std::this_thread::sleep_for(capped);
  }
  bus_->poll();
}

}  // namespace natlm::runtime
