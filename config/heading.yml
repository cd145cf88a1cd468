%YAML:1.0
---
# natlm heading module: the estimators. "default" is the method recommended for firmware.
bins: 360                 # bins of the output HeadingLikelihood over 360 degrees, [8, 3600]
binning:                  # the report's Region Binning (3.2), kept faithful
  regions: 36             # equal arcs the ring is split into, [2, 3600]
  equal_threshold: 30.0   # |dY|+|dU|+|dV| at or below which two pixels are "equal", [0, 765]
