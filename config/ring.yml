%YAML:1.0
---
# natlm ring module: the 360-degree ring recorded on the centre spot.
resolution_deg: 0.25  # angular size of a ring bin, degrees, must divide 360, [0.01, 10]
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
