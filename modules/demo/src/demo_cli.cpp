// natlm demo: the simulated match with one process per robot (docs/demo.md), and `natlm demo robot`,
// the child each of those processes runs.
#include <unistd.h>

#include <signal.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "natlm/cli/options.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/demo/child_process.hpp"
#include "natlm/demo/demo_params.hpp"
#include "natlm/demo/demo_plots.hpp"
#include "natlm/demo/demo_report.hpp"
#include "natlm/demo/match_runner.hpp"
#include "natlm/demo/robot_process.hpp"
#include "natlm/eval/plots.hpp"
#include "natlm/sim/match.hpp"
#include "natlm/sim/sim_config.hpp"

namespace natlm::demo {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};
void onDemoSignal(int) { g_stop.store(true); }

void installSignals() {
  std::signal(SIGINT, onDemoSignal);
  std::signal(SIGTERM, onDemoSignal);
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << "natlm demo: config error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "natlm demo: " << e.what() << "\n";
  }
  return 1;
}

int demoRobot(const std::vector<std::string>& args) {
  RobotOptions o;
  po::options_description d("natlm demo robot (started by natlm demo)");
  d.add_options()("robot", po::value(&o.robot)->required(), "this robot, 1..robots")(
      "robots", po::value(&o.robots)->required(), "robots in the match")(
      "seconds", po::value(&o.seconds)->required(), "match length, s")(
      "seed", po::value(&o.seed)->required(), "match seed")("world", po::value(&o.world_file)->required(),
                                                            "world file")(
      "params", po::value(&o.sim_params)->required(), "simulator parameters (sim.yml)")(
      "config", po::value(&o.demo_config)->required(), "demo config (demo.yml)")(
      "ring", po::value(&o.ring)->required(), "ring file")("out", po::value(&o.out_dir)->required(),
                                                           "run folder")(
      "speed", po::value(&o.speed)->default_value(0.0),
      "simulated seconds per wall second (0: as fast as it goes)")(
      "domain-base", po::value(&o.domain_base)->required(), "team DDS domain; own domain = base + robot")(
      "drop-rate", po::value(&o.drop_rate)->default_value(-1.0),
      "simulated loss on the team channel (-1: config)")(
      "rejoin", "restarted mid-match: take the team's map and match time")(
      "camera-on-dds", "publish natlm/camera on the robot's own domain too")(
      "no-heading", "the filter ignores heading likelihoods")("no-pickup",
                                                              "the referee's pick-up is withheld");
  po::variables_map vm;
  if (auto rc = cli::parseOptions(args, d, vm, "natlm demo robot --robot R --robots N ... (internal)"))
    return *rc;
  o.use_heading = vm.count("no-heading") == 0;
  o.pickup_signal = vm.count("no-pickup") == 0;
  o.rejoin = vm.count("rejoin") != 0;
  o.camera_on_dds = vm.count("camera-on-dds") != 0;
  installSignals();
  return guarded([&] { return runRobot(o, g_stop, std::cout); });
}

/// Runs `natlm <args>` as a child (its log in `log`); throws naming the step when it fails.
void runStep(const std::string& exe, const std::vector<std::string>& args, const std::string& what,
             const std::string& log) {
  ChildProcess p(exe, args, log);
  std::vector<std::string> lines;  // its stdout (a summary line) is not needed
  for (;;) {
    lines.clear();
    const bool open = p.readLines(lines);
    if (p.poll() && !open) break;
    if (g_stop.load()) throw InputError("interrupted during " + what);
    ::usleep(10000);
  }
  if (p.exitCode() != 0)
    throw InputError(what + " failed (exit " + std::to_string(p.exitCode()) + "), see " + log);
}

/// Builds the ring with `natlm ring build` on the dataset's calibration frames. ring.distances:
/// truth gives it the simulator's true distances (dataset/surroundings.csv); floor the distances
/// `natlm ring distances` finds in the calibration frames themselves (ground contact).
void buildRing(const std::string& exe, const std::string& dataset, const std::string& ring,
               const std::string& config_dir, RingSource source, const std::string& log) {
  std::vector<std::string> args{"ring",  "build", "--dataset",    dataset,
                                "--out", ring,    "--config-dir", config_dir};
  if (source == RingSource::kTruth) {
    const std::string csv = (fs::path(dataset) / "surroundings.csv").string();
    if (!fs::exists(csv))
      throw InputError(csv, 0, "", "ring.distances is truth but the dataset has no surroundings.csv");
    args.insert(args.end(), {"--distances", csv});
  } else if (source == RingSource::kFloor) {
    const std::string csv = (fs::path(ring).parent_path() / "floor_distances.csv").string();
    runStep(exe, {"ring", "distances", "--dataset", dataset, "--out", csv, "--config-dir", config_dir},
            "natlm ring distances", (fs::path(log).parent_path() / "ring_distances.log").string());
    args.insert(args.end(), {"--distances", csv});
  }
  runStep(exe, args, "natlm ring build", log);
}

/// A companion of the match over its domains (team D, robots D + 1 .. D + robots): `natlm record`
/// (--record) or `natlm view` (--view), started before the robots and stopped after them.
class MatchCompanion {
 public:
  MatchCompanion(const std::string& exe, std::vector<std::string> args, int domain_base, int robots,
                 const std::string& log)
      : what_("natlm " + args.front()) {
    // The team domain on natlm_local (it finds natlm_team's unicast peers), the robots' own over
    // shared memory, as config/demo/robot.yml puts them.
    args.insert(args.end(), {"--domain", std::to_string(domain_base)});
    for (int r = 1; r <= robots; ++r)
      args.insert(args.end(), {"--domain", std::to_string(domain_base + r) + ":natlm_local_shm"});
    child_ = std::make_unique<ChildProcess>(exe, args, log);
    std::vector<std::string> lines;
    for (int i = 0; i < 2000 && lines.empty(); ++i) {  // its first line: subscribed (at most 20 s)
      if (!child_->readLines(lines) || child_->poll())
        throw InputError(what_ + " failed to start, see " + log);
      ::usleep(10000);
    }
    first_ = lines.front();
  }
  [[nodiscard]] const std::string& firstLine() const { return first_; }
  /// Stops it (SIGTERM: natlm record writes the summary and renames the file) and returns its last line.
  std::string finish() {
    ::kill(child_->pid(), SIGTERM);
    std::vector<std::string> lines;
    for (int i = 0; i < 3000 && !child_->poll(); ++i) {
      child_->readLines(lines);
      ::usleep(10000);
    }
    child_->readLines(lines);
    if (!child_->exited() || child_->exitCode() != 0) throw InputError(what_ + " failed");
    return lines.empty() ? what_ + ": stopped" : lines.back();
  }

 private:
  std::string what_, first_;
  std::unique_ptr<ChildProcess> child_;
};

int demoMain(const std::vector<std::string>& args) {
  int robots = 3;
  double seconds = 60.0, speed = 0.0;
  std::uint64_t seed = 1;
  std::string world_file, preset = "lab", out = "natlm-demo", summary, config_dir = cli::defaultConfigDir(),
                          demo_cfg, record;
  int domain_base = -1, view_port = 8765, record_frames = 0;
  double drop_rate = -1.0;
  std::string restart;
  po::options_description d("natlm demo");
  d.add_options()("robots", po::value(&robots)->default_value(3), "robots, each its own process, 1..7")(
      "seconds", po::value(&seconds)->default_value(60.0), "simulated seconds")(
      "seed", po::value(&seed)->default_value(1), "match seed (the same seed gives the same match)")(
      "world", po::value(&world_file), "world file (instead of --preset)")(
      "preset", po::value(&preset)->default_value("lab"), "world preset: lab, lab-uncluttered, venue, blank")(
      "no-heading", "the filter ignores heading likelihoods (the symmetric baseline)")(
      "no-pickup", "the referee's pick-up signal is withheld: the filters must notice kidnaps by themselves")(
      "compare", "run with and without heading likelihoods and print both")(
      "out", po::value(&out)->default_value("natlm-demo"), "output folder (dataset, ring, poses, plots)")(
      "summary", po::value(&summary), "write the figures as JSON to this file")(
      "speed", po::value(&speed)->default_value(0.0),
      "simulated seconds per wall second (0: as fast as it goes)")("config-dir", po::value(&config_dir),
                                                                   "natlm config folder")(
      "config", po::value(&demo_cfg), "demo config (default <config-dir>/demo/demo.yml)")(
      "domain-base", po::value(&domain_base),
      "DDS domain of the team topic; robot r uses base + r (default from the pid)")(
      "drop-rate", po::value(&drop_rate),
      "simulated loss on the team channel (summaries and survey), 0..1: every robot drops this share of "
      "what it sends (default: robot config team_dds.drop_rate)")(
      "restart-robot", po::value(&restart),
      "R@T: kill robot R's process (SIGKILL) once its poses reach match time T s and start it again: it "
      "takes the team's map and match time and appends to its logs")("quiet", "no live lines")(
      "record", po::value(&record),
      "record every robot's topics and the team's into this MCAP file (natlm record; with --compare the run "
      "without heading likelihoods goes to FILE's stem + _no_heading.mcap)")(
      "record-frames", po::value(&record_frames)->default_value(0),
      "with --record: also every robot's camera frames, every N-th of each robot (1: all; 0: none), [0, "
      "3600]")(
      "view",
      "show the match live in natlm view (prints the page's address; with --speed 1 it runs in real time)")(
      "view-port", po::value(&view_port)->default_value(8765),
      "natlm view's port with --view (0: a free one)");
  po::variables_map vm;
  if (auto rc =
          cli::parseOptions(args, d, vm,
                            "natlm demo [--robots 3] [--seconds 60] [--seed N] [--world CFG|--preset lab] "
                            "[--no-heading] [--no-pickup] [--compare] [--out DIR] [--summary FILE] [--speed "
                            "X] [--record FILE.mcap]"))
    return *rc;
  installSignals();
  return guarded([&]() -> int {
    if (robots < 1 || robots > 7) throw InputError("--robots must be in 1..7");
    if (!(seconds > 0.0) || seconds > 3600.0) throw InputError("--seconds must be in (0, 3600]");
    if (speed < 0.0) throw InputError("--speed must be >= 0");
    if (record_frames < 0 || record_frames > 3600) throw InputError("--record-frames must be in [0, 3600]");
    if (record_frames > 0 && record.empty()) throw InputError("--record-frames needs --record FILE.mcap");
    if (vm.count("drop-rate") && !(drop_rate >= 0.0 && drop_rate <= 1.0))
      throw InputError("--drop-rate must be in [0, 1]");
    int restart_robot = 0;
    double restart_at_s = 0.0;
    if (!restart.empty()) {
      const auto at = restart.find('@');
      std::size_t used_r = 0, used_t = 0;
      try {
        if (at == std::string::npos) throw std::invalid_argument("no @");
        restart_robot = std::stoi(restart.substr(0, at), &used_r);
        restart_at_s = std::stod(restart.substr(at + 1), &used_t);
      } catch (const std::exception&) {
        used_r = 0;
      }
      if (at == std::string::npos || used_r != at || used_t != restart.size() - at - 1 || restart_robot < 1 ||
          restart_robot > robots || !(restart_at_s > 0.0) || restart_at_s >= seconds)
        throw InputError("--restart-robot must be R@T with R in 1..robots and T in (0, seconds): '" +
                         restart + "'");
    }
    if (domain_base < 0) domain_base = domainBaseFor(static_cast<long>(::getpid()));
    if (domain_base + robots > 232) throw InputError("--domain-base + robots must stay within 0..232");
    if (demo_cfg.empty()) demo_cfg = defaultDemoConfigPath(config_dir);
    demo_cfg = fs::absolute(demo_cfg).string();
    const DemoParams params = DemoParams::load(demo_cfg);
    const std::string exe = selfExecutable();
    fs::create_directories(out);
    const fs::path root = fs::absolute(out);

    // The world as a file the children read back; the dataset comes from the same read-back world.
    const std::string world_path = (root / "world.yml").string();
    sim::saveWorld(world_file.empty() ? sim::presetWorld(preset, config_dir) : sim::loadWorld(world_file),
                   world_path);
    const sim::World world = sim::loadWorld(world_path);
    const std::string sim_params = fs::absolute(sim::defaultSimParamsPath(config_dir)).string();
    const sim::SimParams sp = sim::loadSimParams(sim_params);
    sim::MatchOptions mo;
    mo.seed = seed;
    mo.robots = robots;
    mo.seconds = seconds;
    mo.name = "demo-match";
    const std::string dataset_dir = (root / "dataset").string();
    const sim::MatchSummary ms = sim::writeMatchDataset(world, sp, mo, dataset_dir);
    const std::string ring = (root / "ring.yml").string();
    buildRing(exe, dataset_dir, ring, config_dir, params.ring_source, (root / "ring_build.log").string());
    std::cout << "natlm demo: world '" << world.name << "', " << robots << " robots, " << seconds
              << " s, seed " << seed << ", " << ms.kidnaps << " kidnaps; ring " << ring
              << "; ring distances: " << ringSourceName(params.ring_source)
              << (params.survey.enabled ? ", survey before kick-off" : "") << "; DDS domains " << domain_base
              << ".." << domain_base + robots << " (loopback)\n";
    const dataset::Dataset ds = dataset::loadDataset(dataset_dir);

    std::vector<bool> modes;
    if (vm.count("compare"))
      modes = {true, false};
    else
      modes = {vm.count("no-heading") == 0};
    std::vector<RunReport> reports;
    for (const bool use_heading : modes) {
      MatchRunOptions ro;
      ro.robots = robots;
      ro.seconds = seconds;
      ro.seed = seed;
      ro.exe = exe;
      ro.world_file = world_path;
      ro.sim_params = sim_params;
      ro.demo_config = demo_cfg;
      ro.ring = ring;
      ro.run_dir = (root / (use_heading ? "heading" : "no_heading")).string();
      ro.use_heading = use_heading;
      ro.pickup_signal = params.pickup_signal && vm.count("no-pickup") == 0;
      ro.truth = &ds;
      ro.speed = speed;
      ro.domain_base = domain_base;
      ro.drop_rate = vm.count("drop-rate") ? drop_rate : -1.0;
      ro.camera_on_dds = record_frames > 0;
      ro.restart_robot = restart_robot;
      ro.restart_at_s = restart_at_s;
      ro.live = vm.count("quiet") ? nullptr : &std::cout;
      std::cout << "\n-- run " << (use_heading ? "with heading likelihoods" : "without heading likelihoods")
                << " (live: per robot position error, heading error, hypotheses, heading confidence, team "
                   "messages sent)\n";
      RunReport rep;
      rep.name = use_heading ? "with heading" : "no heading";
      rep.ring_source = ringSourceName(params.ring_source);
      rep.pickup_signal = ro.pickup_signal;
      std::unique_ptr<MatchCompanion> recorder, viewer;
      if (!record.empty()) {
        const fs::path file =
            use_heading || modes.size() == 1
                ? fs::path(record)
                : fs::path(record).parent_path() / (fs::path(record).stem().string() + "_no_heading.mcap");
        std::vector<std::string> rec_args = {"record", "--out", file.string(), "--inputs", "--quiet"};
        if (record_frames > 0)
          rec_args.insert(rec_args.end(), {"--camera", "--frame-every", std::to_string(record_frames)});
        recorder = std::make_unique<MatchCompanion>(
            exe, rec_args, domain_base, robots, (fs::path(ro.run_dir).parent_path() / "record.log").string());
      }
      if (vm.count("view")) {
        viewer = std::make_unique<MatchCompanion>(
            exe, std::vector<std::string>{"view", "--port", std::to_string(view_port)}, domain_base, robots,
            (fs::path(ro.run_dir).parent_path() / "view.log").string());
        std::cout << viewer->firstLine() << std::endl;
      }
      rep.run = runMatch(ro, params, g_stop);
      if (recorder) std::cout << recorder->finish() << "\n";
      if (viewer) std::cout << viewer->finish() << "\n";
      const auto poses = readRunPoses(ro.run_dir, robots, rep.warnings);
      rep.scores = eval::scoreSequence(ds, poses);
      if (rep.scores.poses_unmatched > 0)
        rep.warnings.push_back(std::to_string(rep.scores.poses_unmatched) +
                               " pose estimates matched no sequence row");
      eval::writePng((fs::path(ro.run_dir) / "paths.png").string(),
                     renderPathsPlot(ds, poses, world.field, params.field_px_per_m));
      const fs::path survey_csv = fs::path(ro.run_dir) / "survey_map.csv";
      if (fs::exists(survey_csv)) {
        try {
          eval::writePng(
              (fs::path(ro.run_dir) / "survey_map.png").string(),
              renderSurveyPlot(survey_csv.string(), (fs::path(dataset_dir) / "surroundings.csv").string(),
                               world.field, params.field_px_per_m));
        } catch (const InputError& e) {
          rep.warnings.push_back(std::string("no survey plot: ") + e.what());
        }
      }
      const fs::path heat =
          fs::path(ro.run_dir) / ("heading_r" + std::to_string(params.heatmap_robot) + ".f32");
      if (params.heatmap_robot <= robots) {
        try {
          eval::writePng(
              (fs::path(ro.run_dir) / ("heading_r" + std::to_string(params.heatmap_robot) + ".png")).string(),
              renderHeadingHeatmap(heat.string(), seconds));
        } catch (const InputError& e) {
          rep.warnings.push_back(std::string("no heat map: ") + e.what());
        }
      }
      printRunTable(std::cout, rep);
      std::cout
          << "plots: " << (fs::path(ro.run_dir) / "paths.png").string() << ", "
          << (fs::path(ro.run_dir) / ("heading_r" + std::to_string(params.heatmap_robot) + ".png")).string()
          << (fs::exists(fs::path(ro.run_dir) / "survey_map.png")
                  ? ", " + (fs::path(ro.run_dir) / "survey_map.png").string()
                  : std::string())
          << "\n";
      reports.push_back(std::move(rep));
      if (g_stop.load()) break;
    }
    if (reports.size() == 2) printComparison(std::cout, reports[0], reports[1]);
    if (!summary.empty()) {
      writeSummaryJson(summary, reports[0], reports.size() == 2 ? &reports[1] : nullptr,
                       static_cast<int>(seed), seconds);
      std::cout << "summary: " << summary << "\n";
    }
    if (g_stop.load()) return 130;
    for (const auto& r : reports)
      if (!r.run.allExitedCleanly()) {
        std::cerr << "natlm demo: a robot process failed (see " << (root / "*/robot_*.log").string() << ")\n";
        return 1;
      }
    return 0;
  });
}

}  // namespace
}  // namespace natlm::demo

NATLM_REGISTER_COMMAND(
    "demo", "Simulated match: one process per robot over Fast DDS on loopback, with figures and plots",
    natlm::demo::demoMain);
NATLM_REGISTER_INTERNAL_COMMAND("demo robot", "One robot of natlm demo (started by natlm demo)",
                                natlm::demo::demoRobot);
