// Links the installed libraries, reads the installed config and runs the default estimator once.
#include <cstdio>

#include "natlm/core/config.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/horizon/params.hpp"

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
  auto est = natlm::heading::makeEstimator("default", &cfg);
  est->prepare(ring);
  std::printf("consumer: %s estimator ready, band of %d rows\n", std::string(est->name()).c_str(),
              hp.band_rows);
  return est->name() == "default" ? 0 : 1;
}
