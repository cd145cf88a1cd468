#pragma once
// Resampling one row of a HorizonScan at uniform bearing steps, so it can be compared with a ring
// sample by sample.
#include <vector>

#include "natlm/interfaces/horizon_scan.hpp"

namespace natlm::heading {

/// The row's pixels at bearings start_deg + j * step_deg (j = 0..count-1), increasing bearing, i.e.
/// from the image's right border to its left; start_deg is the rightmost column's bearing.
struct ResampledLine {
  double start_deg = 0.0;
  double step_deg = 0.0;
  int count = 0;
  std::vector<float> y, u, v;
  std::vector<unsigned char> valid;
  void reserve(int n);
};

/// Resamples `row` of `scan` (or the mean over all rows when row < 0). Allocation-free once
/// `out` has reserved enough.
void resampleByBearing(const HorizonScan& scan, int row, double step_deg, ResampledLine& out);

}  // namespace natlm::heading
