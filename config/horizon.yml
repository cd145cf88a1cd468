%YAML:1.0
---
# natlm horizon module: how a camera frame is sampled along the kinematic horizon line.
band_rows: 45         # rows in the band around the horizon, odd, [1, 63]
row_spacing_px: 2.0   # perpendicular distance between band rows, pixels, [0.1, 20]
column_step_px: 1.0   # step along the line between samples, pixels, [0.25, 8]
max_cols: 1024        # samples reserved per row at start-up, [16, 8192]
