%YAML:1.0
---
# natlm ring module: the 360-degree ring recorded on the centre spot.
resolution_deg: 0.25  # angular size of a ring bin, degrees, must divide 360, [0.01, 10]
align:                # the calibration views registered by their overlaps before stitching (docs/heading.md)
  enabled: 1          # 1: correct the recorded headings; 0: trust them
  max_correction_deg: 8.0   # largest turn error searched between two overlapping views, degrees, [0.1, 30]
  step_deg: 0.05      # search step, degrees, [0.01, 1]
  min_overlap_deg: 4.0      # pairs overlapping less are not measured, degrees, [0.5, 90]
  min_score: 0.45     # normalised correlation a pair's best turn needs to be used, [0, 1]
  measure_sigma_deg: 0.3    # uncertainty of one pair measurement, degrees, [0.01, 10]
  prior_sigma_deg: 4.0      # how far a recorded heading is expected off, degrees, [0.01, 90]
  min_contrast: 4.0   # overlap standard deviation (0..255) below which a channel is ignored, [0, 255]
  photometric: 1      # 1: also a Y gain (exposure) and U, V offsets (white balance) per frame from the overlaps' mean colours
  gain_prior: 0.3     # expected spread of the log Y gain between frames, [0.001, 5]
  offset_prior: 15.0  # expected spread of the U, V offsets between frames, 0..255 units, [0.01, 255]
  vertical: 1         # 1: also each frame's horizon against its kinematic line, from the overlaps' 2-D correlation (the ring keeps one horizon: the frames' mean)
  max_vertical_px: 16.0     # largest vertical shift searched between two overlapping frames, reference pixels (horizon.yml), [0.5, 40]
  vertical_min_score: 0.5   # 2-D normalised correlation a pair's best shift needs to be used, [0, 1]
  vertical_sigma_px: 1.0    # uncertainty of one pair's vertical measurement, reference pixels, [0.01, 20]
  vertical_prior_px: 8.0    # how far a frame's horizon is expected off, reference pixels, [0.01, 100]
floor:                # natlm ring distances: distances of the surroundings by ground contact (docs/heading.md)
  bottom_rows: 8      # rows at the image's bottom giving the carpet colour, pixels, [1, 100]
  carpet_chroma_tol: 12.0  # carpet: U, V within this of that colour, 0..255
  carpet_luma_tol: 40.0    # carpet: Y within this of it, 0..255
  carpet_gap_px: 6    # non-carpet runs (field lines) stepped over, pixels, [0, 100]
  floor_chroma_tol: 10.0   # floor beyond the carpet: U, V within this of its colour, 0..255
  floor_luma_tol: 25.0     # ... and Y, 0..255
  floor_gap_px: 2     # non-floor runs stepped over beyond the carpet, pixels, [0, 100]
  floor_probe_px: 2   # that floor's colour is sampled this far above the carpet's edge, pixels, [1, 50]
  max_distance_m: 50.0  # contacts farther than this are dropped, metres, (0, 1000]
