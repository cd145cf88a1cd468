// Links the installed libraries, reads the installed config and runs the default estimator once.
#include <cstdio>

#include "natlm/core/config.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/ring/view_alignment.hpp"

int main() {
  const auto cfg = natlm::Config::load(std::string(NATLM_CONFIG_DIR) + "/heading.yml");
  const auto hp =
      natlm::horizon::loadSamplerParams(natlm::Config::load(std::string(NATLM_CONFIG_DIR) + "/horizon.yml"));
  natlm::ring::Ring ring;
  ring.bins = 360;
  ring.resolution_deg = 1.0;
  ring.rows = 1;
  ring.row_offset_px = {0.0f};
  for (int k = 0; k < 360; ++k) {
    ring.y.push_back(static_cast<float>((k * 37) % 200));
    ring.u.push_back(128.0f);
    ring.v.push_back(static_cast<float>((k * 11) % 90 + 80));
    ring.weight.push_back(1.0f);
    ring.stability.push_back(1.0f);
  }
  // Calibration as a firmware does it on the robot: two overlapping views, registered, stitched.
  natlm::HorizonScan a, b;
  for (natlm::HorizonScan* s : {&a, &b}) {
    s->resize(1, 200);
    s->row_offset_px[0] = 0.0f;
    for (int c = 0; c < 200; ++c) {
      s->bearing_deg[static_cast<std::size_t>(c)] = 30.0f - 0.3f * static_cast<float>(c);
      s->y[static_cast<std::size_t>(c)] = s->u[static_cast<std::size_t>(c)] =
          s->v[static_cast<std::size_t>(c)] = 128.0f;
      s->valid[static_cast<std::size_t>(c)] = 1;
    }
  }
  std::vector<natlm::ring::CalibrationView> views{{&a, 0.0}, {&b, 40.0}};
  natlm::ring::applyAlignment(
      natlm::ring::alignViews(views, natlm::ring::loadAlignParams(
                                         natlm::Config::load(std::string(NATLM_CONFIG_DIR) + "/ring.yml"))),
      views);
  const natlm::ring::Ring stitched = natlm::ring::buildRing(views, 0.25);
  std::printf("consumer: calibration ring of %d bins from %zu views\n", stitched.bins, views.size());
  auto est = natlm::heading::makeEstimator("default", &cfg);
  est->prepare(ring);
  std::printf("consumer: %s estimator ready, band of %d rows\n", std::string(est->name()).c_str(),
              hp.band_rows);
  return est->name() == "default" ? 0 : 1;
}
