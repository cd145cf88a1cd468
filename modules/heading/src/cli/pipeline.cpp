#include "pipeline.hpp"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "natlm/core/error.hpp"
#include "natlm/dataset/occluder_boxes.hpp"
#include "natlm/horizon/frame_from_mat.hpp"

namespace natlm::heading::cli {

Configs loadConfigs(const std::string& dir) {
  namespace fs = std::filesystem;
  return {Config::load((fs::path(dir) / "horizon.yml").string()),
          Config::load((fs::path(dir) / "ring.yml").string()),
          Config::load((fs::path(dir) / "heading.yml").string())};
}

ring::Ring loadRingFor(const horizon::HorizonSampler& sampler, const std::string& path) {
  ring::Ring ring = ring::loadRing(path);
  if (const std::string m =
          ring::bandMismatch(ring, sampler.params().band_rows, sampler.params().row_spacing_px);
      !m.empty())
    throw InputError(path, 0, "row_offset_px", m);
  return ring;
}

void scanRow(const dataset::Dataset& ds, const horizon::HorizonSampler& sampler, const std::string& image,
             const HorizonLine& line, long csvLine, const std::string& csv, HorizonScan& out,
             double* sample_us, const std::vector<ImageBox>* occluders) {
  const cv::Mat bgr = dataset::loadImage(ds, image, csvLine, csv);
  CameraFrame frame = horizon::frameFromMat(bgr, line, ds.camera);
  if (occluders != nullptr) dataset::setOccluders(*occluders, frame);
  try {
    const auto t0 = std::chrono::steady_clock::now();
    sampler.sample(frame, out);
    if (sample_us != nullptr)
      *sample_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  } catch (const horizon::NoHorizonInView&) {
    throw;  // not an input error: the caller writes a flat likelihood
  } catch (const std::invalid_argument& e) {
    throw InputError(csv, csvLine, "u0,v0,u1,v1", std::string("cannot sample the horizon: ") + e.what());
  }
}

}  // namespace natlm::heading::cli
