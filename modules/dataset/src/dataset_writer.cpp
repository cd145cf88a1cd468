// Writing the heading dataset format from camera frames: see dataset_writer.hpp.
#include "natlm/dataset/dataset_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "natlm/core/error.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/dataset/occluder_boxes.hpp"
#include "natlm/horizon/yuv.hpp"
#include "natlm/interfaces/representations.hpp"

namespace fs = std::filesystem;

namespace natlm::dataset {
namespace {

std::uint8_t byteOf(float x) { return static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L)); }

std::string cell(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

std::string horizonCells(const HorizonLine& h) {
  return cell(h.u0) + "," + cell(h.v0) + "," + cell(h.u1) + "," + cell(h.v1);
}

std::string boxesOf(const CameraFrame& f) {
  return formatOccluderBoxes(std::vector<ImageBox>(f.occluders.begin(), f.occluders.begin() + f.n_occluders));
}

}  // namespace

void writeDatasetYml(const std::string& path, const std::string& name, const CameraIntrinsics& cam,
                     double field_length_m, double field_width_m, const std::string& extra,
                     bool with_frames) {
  if (name.find_first_of("\"\\\n\r") != std::string::npos)
    throw std::invalid_argument("dataset name must not hold a quote, a backslash or a line break");
  AtomicFile file(path);
  std::ostream& out = file.stream();
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "%%YAML:1.0\n---\nname: \"%s\"\ncamera:\n   width: %d\n   height: %d\n   fx: %.4f\n   fy: %.4f\n"
      "   cx: %.4f\n   cy: %.4f\n   height_m: %.3f\n",
      name.c_str(), cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy, cam.height_m);
  out << buf << "ring_frames: \"ring_frames.csv\"\n";
  if (with_frames) out << "frames: \"frames.csv\"\n";
  out << extra;
  std::snprintf(buf, sizeof buf, "field:\n   length_m: %.2f\n   width_m: %.2f\n", field_length_m,
                field_width_m);
  out << buf;
  file.commit();
}

cv::Mat toBgr(const ImageView& im) {
  if (im.data == nullptr || im.width < 1 || im.height < 1) throw std::invalid_argument("empty image");
  const std::size_t bpp = im.format == PixelFormat::kBgr8 ? 3 : 2;
  if (im.stride < static_cast<std::size_t>(im.width) * bpp)
    throw std::invalid_argument("image stride too small");
  if (im.format == PixelFormat::kBgr8)
    return cv::Mat(im.height, im.width, CV_8UC3, const_cast<std::uint8_t*>(im.data), im.stride).clone();
  if (im.width % 2 != 0) throw std::invalid_argument("YUYV width must be even");
  cv::Mat out(im.height, im.width, CV_8UC3);
  for (int r = 0; r < im.height; ++r) {
    const std::uint8_t* p = im.data + static_cast<std::size_t>(r) * im.stride;
    auto* q = out.ptr<std::uint8_t>(r);
    for (int c = 0; c < im.width; c += 2, p += 4) {  // Y0 U Y1 V: two pixels share U and V
      for (int k = 0; k < 2; ++k) {
        float b = 0.0f, g = 0.0f, rr = 0.0f;
        horizon::yuvToBgr({static_cast<float>(p[2 * k]), static_cast<float>(p[1]), static_cast<float>(p[3])},
                          b, g, rr);
        std::uint8_t* px = q + 3 * (c + k);
        px[0] = byteOf(b);
        px[1] = byteOf(g);
        px[2] = byteOf(rr);
      }
    }
  }
  return out;
}

DatasetRecorder::DatasetRecorder(const std::string& dir, const std::string& name,
                                 const CameraIntrinsics& camera, double field_length_m, double field_width_m)
    : dir_(dir), camera_(camera) {
  if (camera.width < 2 || camera.height < 2 || !(camera.fx > 0.0) || !std::isfinite(camera.fx))
    throw std::invalid_argument("dataset recorder: implausible camera size or focal length");
  const fs::path root(dir);
  for (const char* f : {"dataset.yml", "ring_frames.csv", "frames.csv"})
    if (fs::exists(root / f))
      throw InputError((root / f).string(), 0, "",
                       "a dataset is already recorded here; choose a new folder (nothing was overwritten)");
  std::error_code ec;
  fs::create_directories(root / "images", ec);
  if (ec) throw InputError(dir, 0, "", "cannot create the folder: " + ec.message());
  ring_csv_ = std::make_unique<AppendFile>((root / "ring_frames.csv").string(), true);
  ring_csv_->write("image,u0,v0,u1,v1,x,y,heading_deg,occluders\n");
  frames_csv_ = std::make_unique<AppendFile>((root / "frames.csv").string(), true);
  frames_csv_->write("image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg,occluders\n");
  // (dataset.yml last: a folder with one is a complete recording, even if it holds no frame yet)
  writeDatasetYml((root / "dataset.yml").string(), name, camera, field_length_m, field_width_m);
}

std::string DatasetRecorder::writeImage(const CameraFrame& f, const char* kind, int index) {
  if (f.image.width != camera_.width || f.image.height != camera_.height)
    throw std::invalid_argument("frame is " + std::to_string(f.image.width) + "x" +
                                std::to_string(f.image.height) + ", the dataset's camera " +
                                std::to_string(camera_.width) + "x" + std::to_string(camera_.height));
  const HorizonLine& h = f.horizon;
  if (!std::isfinite(h.u0) || !std::isfinite(h.v0) || !std::isfinite(h.u1) || !std::isfinite(h.v1))
    throw std::invalid_argument("horizon line is not finite");
  if (int box = -1; const char* why = occluderProblem(f, box))
    throw std::invalid_argument(box < 0 ? std::string(why)
                                        : "occluder box " + std::to_string(box) + ": " + why);
  char name[64];
  std::snprintf(name, sizeof name, "images/%s_%04d.png", kind, index);
  writePng((fs::path(dir_) / name).string(), toBgr(f.image));
  return name;
}

std::string DatasetRecorder::addRingFrame(const CameraFrame& frame, double heading_deg) {
  if (!std::isfinite(heading_deg)) throw std::invalid_argument("calibration heading is not finite");
  const std::string image = writeImage(frame, "ring", ring_count_);
  ring_csv_->write(image + "," + horizonCells(frame.horizon) + ",0.000,0.000," + cell(heading_deg) + "," +
                   boxesOf(frame) + "\n");
  ++ring_count_;
  return image;
}

std::string DatasetRecorder::addFrame(const CameraFrame& frame) {
  const std::string image = writeImage(frame, "frame", frame_count_);
  frames_csv_->write(image + "," + horizonCells(frame.horizon) + ",,,,,,," + boxesOf(frame) + "\n");
  ++frame_count_;
  return image;
}

}  // namespace natlm::dataset
