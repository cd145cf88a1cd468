// Writes a simulated match as a sequence dataset (dataset-format.md, "Sequences").
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/dataset_writer.hpp"
#include "natlm/sim/dataset_writer.hpp"
#include "natlm/sim/detector.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "natlm/sim/match.hpp"
#include "natlm/sim/renderer.hpp"

namespace natlm::sim {
namespace fs = std::filesystem;

MatchSummary writeMatchDataset(const World& world, const SimParams& params, const MatchOptions& opt,
                               const std::string& dir) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "images", ec);
  if (ec) throw InputError(dir, 0, "", "cannot create the output folder: " + ec.message());
  dataset::writeDatasetYml((fs::path(dir) / "dataset.yml").string(), opt.name, params.camera.intr,
                           world.field.length_m, world.field.width_m,
                           "sequence: \"sequence.csv\"\nobservations: \"observations.csv\"\n", false);
  writeRingFrames(world, params, opt.seed, dir);
  const MatchResult m = simulateMatch(world, params, opt.robots, opt.seconds, opt.seed);

  MatchSummary sum;
  sum.kidnaps = m.kidnaps;
  const std::string seq_path = (fs::path(dir) / "sequence.csv").string();
  AtomicFile seq_file(seq_path);
  std::ostream& seq = seq_file.stream();
  const bool boxes = opt.images && params.detector.enabled;
  seq << "t_s,robot,image,u0,v0,u1,v1,odom_dx_m,odom_dy_m,odom_dtheta_deg,x,y,heading_deg,centre_heading_deg,"
         "kidnapped,head_yaw_deg"
      << (boxes ? ",occluders" : "") << "\n";
  const StaticWorld truth(world);
  // Rendering: the other match robots are the occluders, spectators stay put for the whole match.
  std::unique_ptr<Renderer> renderer;
  std::vector<Occluder> people, occ;
  if (opt.images) {
    renderer = std::make_unique<Renderer>(world, params.camera);
    World no_robots = world;
    no_robots.dynamic.robots_min = no_robots.dynamic.robots_max = 0;
    Rng prng(subSeed(opt.seed, 4242));
    people = placeOccluders(no_robots, prng, 0.0, 0.0, 0.0);
  }
  Rng rng(subSeed(opt.seed, 9191));
  const auto robots = static_cast<std::size_t>(opt.robots);
  for (std::size_t r = 0; r < m.rows.size(); ++r) {
    const SequenceRecord& row = m.rows[r];
    const std::size_t step = r / robots;
    std::string image_cells = ",,,,", box_cell;
    if (opt.images && step % static_cast<std::size_t>(opt.image_stride) == 0) {
      occ = people;
      for (std::size_t j = step * robots; j < (step + 1) * robots; ++j) {
        if (j == r) continue;
        Occluder o;
        o.kind = Occluder::Kind::kRobot;
        o.x_m = m.rows[j].x_m, o.y_m = m.rows[j].y_m;
        o.body = Colour::rgb(225, 225, 228);
        o.accent = Colour::rgb(200, 30, 30);
        occ.push_back(o);
      }
      renderer->setOccluders(occ);
      const Effects fx = drawEffects(params.effects, rng);
      const HorizonLine kin = kinematicHorizon(params.camera, row.camera, params.horizon.pitch_sigma_deg,
                                               params.horizon.roll_sigma_deg, rng);
      char name[64];
      std::snprintf(name, sizeof name, "images/r%d_%05zu.png", row.robot, step);
      const std::string path = (fs::path(dir) / name).string();
      writePng(path, renderer->render(row.camera, fx, rng));
      image_cells = std::string(name) + "," + fmt3(kin.u0) + "," + fmt3(kin.v0) + "," + fmt3(kin.u1) + "," +
                    fmt3(kin.v1);
      if (boxes)
        box_cell = detectorCell(params.camera, row.camera, occ, truth, params.detector,
                                subSeed(opt.seed, 9000000ULL + r));
      ++sum.images;
    }
    seq << fmt3(row.t_s) << "," << row.robot << "," << image_cells << "," << fmt3(row.odom_dx_m) << ","
        << fmt3(row.odom_dy_m) << "," << fmt3(row.odom_dtheta_deg) << "," << fmt3(row.x_m) << ","
        << fmt3(row.y_m) << "," << fmtDeg(row.heading_deg) << "," << fmtDeg(row.centre_heading_deg) << ","
        << (row.kidnapped ? 1 : 0) << "," << fmt3(row.head_yaw_deg)
        << (boxes ? "," + box_cell : std::string()) << "\n";
    ++sum.rows;
    if (opt.on_step && (r + 1) % robots == 0) opt.on_step();
  }
  seq_file.commit();
  const std::string obs_path = (fs::path(dir) / "observations.csv").string();
  AtomicFile obs_file(obs_path);
  std::ostream& obs = obs_file.stream();
  obs << "t_s,robot,kind,range_m,bearing_deg,range_sigma_m,bearing_sigma_deg,false_positive\n";
  for (const FeatureObservation& o : m.observations) {
    obs << fmt3(o.t_s) << "," << o.robot << "," << o.kind << "," << fmt3(o.range_m) << "," << fmt3(o.bearing_deg)
        << "," << fmt3(o.range_sigma_m) << "," << fmt3(o.bearing_sigma_deg) << "," << (o.false_positive ? 1 : 0)
        << "\n";
    ++sum.observations;
  }
  obs_file.commit();
  return sum;
}

}  // namespace natlm::sim
