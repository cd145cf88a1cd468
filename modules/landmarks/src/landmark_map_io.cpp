// Landmark maps as CSV files (landmark_map_io.hpp).
#include "natlm/landmarks/landmark_map_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"

namespace natlm::landmarks {
namespace {

constexpr const char* kHeader = "x_m,y_m,kind,y,u,v,y2,u2,v2,cov_xx,cov_xy,cov_yy,support";

const char* kindName(FeatureKind k) {
  switch (k) {
    case FeatureKind::kLeftEdge:
      return "left_edge";
    case FeatureKind::kRightEdge:
      return "right_edge";
    case FeatureKind::kCentre:
      break;
  }
  return "centre";
}

}  // namespace

void saveLandmarkMap(const std::vector<Landmark>& map, const std::string& path) {
  AtomicFile file(path);  // (renamed into place whole; WriteError naming `path` on failure)
  std::ostream& out = file.stream();
  out << kHeader << "\n";
  char buf[256];
  for (const Landmark& l : map) {
    std::snprintf(buf, sizeof buf, "%.4f,%.4f,%s,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.6g,%.6g,%.6g,%d\n", l.x_m,
                  l.y_m, kindName(l.kind), static_cast<double>(l.y), static_cast<double>(l.u),
                  static_cast<double>(l.v), static_cast<double>(l.y2), static_cast<double>(l.u2),
                  static_cast<double>(l.v2), l.cov[0], l.cov[1], l.cov[2], l.support);
    out << buf;
  }
  file.commit();
}

std::vector<Landmark> loadLandmarkMap(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot read the landmark map");
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw InputError(path, 1, "", std::string("not a landmark map: the header must be ") + kHeader);
  std::vector<Landmark> map;
  for (long n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::istringstream row(line);
    std::string cell[13];
    int k = 0;
    while (k < 13 && std::getline(row, cell[k], ',')) ++k;
    if (k != 13) throw InputError(path, n, "", "a landmark row has 13 columns");
    Landmark l;
    try {
      l.x_m = std::stod(cell[0]);
      l.y_m = std::stod(cell[1]);
      l.y = std::stof(cell[3]);
      l.u = std::stof(cell[4]);
      l.v = std::stof(cell[5]);
      l.y2 = std::stof(cell[6]);
      l.u2 = std::stof(cell[7]);
      l.v2 = std::stof(cell[8]);
      l.cov = {std::stod(cell[9]), std::stod(cell[10]), std::stod(cell[11])};
      l.support = std::stoi(cell[12]);
    } catch (const std::exception&) {
      throw InputError(path, n, "", "a landmark row holds a value that is not a number");
    }
    if (cell[2] == "centre")
      l.kind = FeatureKind::kCentre;
    else if (cell[2] == "left_edge")
      l.kind = FeatureKind::kLeftEdge;
    else if (cell[2] == "right_edge")
      l.kind = FeatureKind::kRightEdge;
    else
      throw InputError(path, n, "kind", "must be centre, left_edge or right_edge, not '" + cell[2] + "'");
    const bool finite = std::isfinite(l.x_m) && std::isfinite(l.y_m) && std::fabs(l.x_m) < 100.0 &&
                        std::fabs(l.y_m) < 100.0 && std::isfinite(l.cov[0]) && std::isfinite(l.cov[1]) &&
                        std::isfinite(l.cov[2]);
    const bool colours = l.y >= 0.0f && l.y <= 255.0f && l.u >= 0.0f && l.u <= 255.0f && l.v >= 0.0f &&
                         l.v <= 255.0f && l.y2 >= 0.0f && l.y2 <= 255.0f && l.u2 >= 0.0f && l.u2 <= 255.0f &&
                         l.v2 >= 0.0f && l.v2 <= 255.0f;
    if (!finite || !colours || l.support < 1)
      throw InputError(path, n, "",
                       "a landmark outside the field's range, a colour outside 0..255 or support < 1");
    map.push_back(l);
  }
  return map;
}

}  // namespace natlm::landmarks
