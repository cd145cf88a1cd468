#include "natlm/dataset/occluder_boxes.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace natlm::dataset {

bool parseOccluderBoxes(const std::string& cell, std::vector<ImageBox>& boxes, std::string& error) {
  boxes.clear();
  std::size_t pos = 0;
  while (pos < cell.size()) {
    const std::size_t end = std::min(cell.find(';', pos), cell.size());
    const std::string part = cell.substr(pos, end - pos);
    pos = end + 1;
    if (part.find_first_not_of(" \t") == std::string::npos) {  // (a trailing ';' is allowed)
      if (end < cell.size()) {
        error = "empty box (two ';' in a row, or one at the start)";
        boxes.clear();
        return false;
      }
      continue;
    }
    float v[4];
    const char* p = part.c_str();
    for (float& x : v) {
      errno = 0;
      char* q = nullptr;
      const double d = std::strtod(p, &q);
      if (q == p || errno == ERANGE || !std::isfinite(d)) {
        error = "box " + std::to_string(boxes.size()) + " needs four finite numbers u0 v0 u1 v1, got '" +
                part + "'";
        boxes.clear();
        return false;
      }
      x = static_cast<float>(d);
      p = q;
    }
    while (*p == ' ' || *p == '\t') ++p;
    if (*p != '\0') {
      error = "box " + std::to_string(boxes.size()) + " has more than four numbers: '" + part + "'";
      boxes.clear();
      return false;
    }
    if (v[2] < v[0] || v[3] < v[1]) {
      error = "box " + std::to_string(boxes.size()) + " has its corners out of order (u0 <= u1, v0 <= v1)";
      boxes.clear();
      return false;
    }
    if (static_cast<int>(boxes.size()) == CameraFrame::kMaxOccluders) {
      error = "more than " + std::to_string(CameraFrame::kMaxOccluders) + " boxes";
      boxes.clear();
      return false;
    }
    boxes.push_back({v[0], v[1], v[2], v[3]});
  }
  return true;
}

std::string formatOccluderBoxes(const std::vector<ImageBox>& boxes) {
  std::string out;
  char buf[96];
  for (const ImageBox& b : boxes) {
    std::snprintf(buf, sizeof buf, "%s%.1f %.1f %.1f %.1f", out.empty() ? "" : ";", static_cast<double>(b.u0),
                  static_cast<double>(b.v0), static_cast<double>(b.u1), static_cast<double>(b.v1));
    out += buf;
  }
  return out;
}

void setOccluders(const std::vector<ImageBox>& boxes, CameraFrame& frame) {
  frame.n_occluders = 0;
  for (const ImageBox& b : boxes) {
    if (frame.n_occluders == CameraFrame::kMaxOccluders) break;
    frame.occluders[static_cast<std::size_t>(frame.n_occluders++)] = b;
  }
}

}  // namespace natlm::dataset
