// natlm subcommands of the simulator: sim frames, sim match, sim world (docs/sim.md).
#include <filesystem>
#include <iostream>
#include <optional>

#include "natlm/cli/options.hpp"
#include "natlm/cli/progress.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/error.hpp"
#include "natlm/sim/dataset_writer.hpp"
#include "natlm/sim/match.hpp"
#include "natlm/sim/world.hpp"

namespace natlm::sim {
namespace {

namespace po = boost::program_options;

/// The options every sim command shares: which world, which parameters, camera size.
struct WorldOptions {
  std::string world_file, preset = "lab", config_dir, params_file;
  std::int64_t random_world = -1;
  std::string style = "lab";
  int width = 0, height = 0;
};

void addWorldOptions(po::options_description& d, WorldOptions& o) {
  d.add_options()("world", po::value(&o.world_file), "world file (YAML, keys in docs/sim.md)")(
      "preset", po::value(&o.preset)->default_value("lab"), "world preset: lab, lab-uncluttered, venue, blank")(
      "random-world", po::value(&o.random_world), "a random world from this seed (instead of a preset)")(
      "style", po::value(&o.style)->default_value("lab"), "with --random-world: lab, lab-uncluttered, venue, blank")(
      "config-dir", po::value(&o.config_dir), "natlm config folder (default $NATLM_CONFIG_DIR or the source tree's)")(
      "params", po::value(&o.params_file), "simulator parameters (default <config-dir>/sim/sim.yml)")(
      "width", po::value(&o.width), "image width, pixels (default from the parameters: 320)")(
      "height", po::value(&o.height), "image height, pixels (default 240)");
}

World resolveWorld(const WorldOptions& o, const po::variables_map& vm) {
  const std::string dir = o.config_dir.empty() ? defaultConfigDir() : o.config_dir;
  if (!o.world_file.empty()) return loadWorld(o.world_file);
  if (vm.count("random-world")) return randomWorld(static_cast<std::uint64_t>(o.random_world), randomWorldStyle(o.style));
  return presetWorld(o.preset, dir);
}

SimParams resolveParams(const WorldOptions& o) {
  const std::string dir = o.config_dir.empty() ? defaultConfigDir() : o.config_dir;
  SimParams p = loadSimParams(o.params_file.empty() ? defaultSimParamsPath(dir) : o.params_file);
  if (o.width > 0 || o.height > 0) {
    // Keep the field of view: a 640x480 frame sees what a 320x240 one sees, at twice the detail.
    const int w = o.width > 0 ? o.width : p.camera.intr.width, h = o.height > 0 ? o.height : p.camera.intr.height;
    p.camera = CameraModel::fromFov(w, h, p.camera.hfovDeg(), p.camera.intr.height_m);
  }
  return p;
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << "natlm: config error: " << e.what() << "\n";
  } catch (const InputError& e) {
    std::cerr << "natlm: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "natlm: " << e.what() << "\n";
  }
  return 1;
}

int simFrames(const std::vector<std::string>& args) {
  WorldOptions wo;
  std::uint64_t seed = 1;
  int frames = 200;
  std::string out, name;
  po::options_description d("natlm sim frames");
  addWorldOptions(d, wo);
  d.add_options()("seed", po::value(&seed)->default_value(1), "random seed (poses, occluders, effects)")(
      "frames", po::value(&frames)->default_value(200), "random-pose frames after the calibration frames")(
      "out", po::value(&out)->required(), "output dataset folder")(
      "name", po::value(&name), "dataset name (default: the folder name)");
  po::variables_map vm;
  if (auto rc = cli::parseOptions(args, d, vm,
                                  "natlm sim frames [--world CFG | --preset NAME | --random-world SEED] "
                                  "--seed N --frames K --out DIR [--width 320 --height 240]"))
    return *rc;
  return guarded([&] {
    if (frames < 0) throw InputError("--frames must be >= 0");
    const World world = resolveWorld(wo, vm);
    const SimParams params = resolveParams(wo);
    FramesOptions fo;
    fo.seed = seed;
    fo.frames = frames;
    fo.name = name.empty() ? std::filesystem::path(out).filename().string() : name;
    cli::Progress progress("sim frames", static_cast<std::size_t>(frames));
    fo.on_frame = [&] { progress.step(); };
    writeFramesDataset(world, params, fo, out);
    progress.finish();
    std::cout << "wrote " << frames << " frames + ring frames of world '" << world.name << "' to " << out << "\n";
    return 0;
  });
}

int simMatch(const std::vector<std::string>& args) {
  WorldOptions wo;
  std::uint64_t seed = 1;
  int robots = 3;
  double seconds = 60.0;
  int image_stride = 1;
  std::string out, name;
  po::options_description d("natlm sim match");
  addWorldOptions(d, wo);
  d.add_options()("seed", po::value(&seed)->default_value(1), "random seed")(
      "robots", po::value(&robots)->default_value(3), "robots on the field, 1..7")(
      "seconds", po::value(&seconds)->default_value(60.0), "length of the match sequence, seconds")(
      "images", "render and write a camera image on the sequence's frames (large)")(
      "image-stride", po::value(&image_stride)->default_value(1), "with --images: an image every N-th row")(
      "out", po::value(&out)->required(), "output dataset folder")(
      "name", po::value(&name), "dataset name (default: the folder name)");
  po::variables_map vm;
  if (auto rc = cli::parseOptions(args, d, vm,
                                  "natlm sim match [--world CFG | --preset NAME] --robots R --seconds S --out DIR "
                                  "[--images]"))
    return *rc;
  return guarded([&] {
    if (robots < 1 || robots > 7) throw InputError("--robots must be in 1..7");
    if (!(seconds > 0.0) || seconds > 3600.0) throw InputError("--seconds must be in (0, 3600]");
    if (image_stride < 1) throw InputError("--image-stride must be >= 1");
    const World world = resolveWorld(wo, vm);
    const SimParams params = resolveParams(wo);
    MatchOptions mo;
    mo.seed = seed;
    mo.robots = robots;
    mo.seconds = seconds;
    mo.images = vm.count("images") != 0;
    mo.image_stride = image_stride;
    mo.name = name.empty() ? std::filesystem::path(out).filename().string() : name;
    const auto steps = static_cast<std::size_t>(seconds * params.match.rate_hz);
    cli::Progress progress("sim match", steps);
    mo.on_step = [&] { progress.step(); };
    const MatchSummary s = writeMatchDataset(world, params, mo, out);
    progress.finish();
    std::cout << "wrote " << s.rows << " sequence rows, " << s.observations << " observations, " << s.images
              << " images, " << s.kidnaps << " kidnaps to " << out << "\n";
    return 0;
  });
}

int simWorld(const std::vector<std::string>& args) {
  WorldOptions wo;
  std::string out;
  po::options_description d("natlm sim world");
  addWorldOptions(d, wo);
  d.add_options()("out", po::value(&out)->required(), "world file to write (YAML)");
  po::variables_map vm;
  if (auto rc = cli::parseOptions(args, d, vm, "natlm sim world [--preset NAME | --random-world SEED] --out FILE"))
    return *rc;
  return guarded([&] {
    saveWorld(resolveWorld(wo, vm), out);
    std::cout << "wrote " << out << "\n";
    return 0;
  });
}

}  // namespace
}  // namespace natlm::sim

NATLM_REGISTER_COMMAND("sim frames", "Simulate a frames dataset: calibration ring + random poses", natlm::sim::simFrames);
NATLM_REGISTER_COMMAND("sim match", "Simulate a match sequence: robots, odometry, field features", natlm::sim::simMatch);
NATLM_REGISTER_COMMAND("sim world", "Write a world file (a preset or a random world) to edit", natlm::sim::simWorld);
