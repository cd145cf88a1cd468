%YAML:1.0
---
# natlm horizon module: how a camera frame is sampled along the kinematic horizon line.
band_rows: 45         # rows in the band around the horizon, odd, [1, 63]
row_spacing_px: 2.0   # perpendicular distance between band rows, pixels, [0.1, 20]
column_step_px: 1.0   # step along the line between samples, pixels, [0.25, 8]
max_cols: 1024        # samples reserved per row at start-up, [16, 8192]
constant_elevation: 0  # 1: each band row keeps one elevation across the image (offsets grow by 1/cos(bearing) to the sides); measured neutral, docs/heading.md
reference_focal_px: 300.0  # the pixel lengths above (and the heading module's) are pixels of a camera with this focal length (a 320x240 Nao image); other cameras scale them by fx / this, pixels; 0: image pixels, [0, 1e5]
occluders:            # masking of robots and people standing on the field (docs/parameters.md)
  enabled: 0          # 1: columns whose field ends below the field boundary are left out of the band
  max_chroma: 120.0   # field green: U and V both at most this (grey is 128), 0..255
  min_luma: 20.0      # field green: Y at least this, 0..255
  chroma_tolerance: 9.0  # ... and U, V within this of the frame's field colour (median at the image's bottom)
  luma_tolerance: 30.0  # ... and Y within this of it, 0..255
  min_depth_px: 8.0   # the field never reaches nearer the horizon than this, pixels, [0, 500]
  max_masked_share: 0.4  # a mask covering more of the view is not trusted and not applied, [0, 1]
  gap_px: 12.0        # non-green run (field lines) the scan up each column steps over, pixels, [0, 200]
  margin_px: 8.0      # field ending this far below the boundary marks an occluder, pixels, [0, 200]
  margin_share: 0.15  # ... plus this share of the boundary's depth below the horizon, [0, 2]
  min_field_share: 0.3  # share of scanned columns that must show field, else nothing is masked, [0, 1]
  column_step_px: 4.0 # columns scanned, pixels apart, [1, 32]
  scan_step_px: 2.0   # step of the scan down each column, pixels, [0.5, 16]
  dilate_px: 3        # masked columns grow by this on each side, pixels, [0, 100]
