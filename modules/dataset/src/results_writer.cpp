#include "natlm/dataset/results_writer.hpp"

#include <cmath>
#include <cstdio>

namespace natlm::dataset {

std::string jsonEscape(const std::string& s) {
  std::string o;
  o.reserve(s.size() + 2);
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        o += "\\\"";
        break;
      case '\\':
        o += "\\\\";
        break;
      case '\n':
        o += "\\n";
        break;
      case '\t':
        o += "\\t";
        break;
      case '\r':
        o += "\\r";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        } else {
          o.push_back(static_cast<char>(c));
        }
    }
  }
  return o;
}

void writeResultLine(std::ostream& out, const std::string& image, const std::string& method,
                     const HeadingLikelihood& h, double elapsed_us) {
  double sum = 0.0;
  for (float x : h.p) sum += (std::isfinite(x) && x > 0.0f) ? static_cast<double>(x) : 0.0;
  const std::size_t n = h.p.size();
  char buf[64];
  out << "{\"image\": \"" << jsonEscape(image) << "\", \"method\": \"" << jsonEscape(method)
      << "\", \"likelihood\": [";
  for (std::size_t k = 0; k < n; ++k) {
    double x = static_cast<double>(h.p[k]);
    x = (sum > 0.0 && std::isfinite(x) && x > 0.0) ? x / sum
                                                   : (sum > 0.0 ? 0.0 : 1.0 / static_cast<double>(n));
    std::snprintf(buf, sizeof buf, "%s%.6g", k ? ", " : "", x);
    out << buf;
  }
  std::snprintf(buf, sizeof buf, "%.2f", elapsed_us);
  out << "], \"elapsed_us\": " << buf;
  std::snprintf(buf, sizeof buf, "%.4f", static_cast<double>(h.confidence));
  out << ", \"confidence\": " << buf << ", \"modes\": [";
  for (int m = 0; m < h.n_modes; ++m) {
    const auto& md = h.modes[static_cast<std::size_t>(m)];
    std::snprintf(buf, sizeof buf, "%s[%.2f, %.4f, %.2f]", m ? ", " : "",
                  static_cast<double>(md.centre_heading_deg), static_cast<double>(md.mass),
                  static_cast<double>(md.spread_deg));
    out << buf;
  }
  out << "]}\n";
}

}  // namespace natlm::dataset
