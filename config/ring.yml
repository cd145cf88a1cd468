%YAML:1.0
---
# natlm ring module: the 360-degree ring recorded on the centre spot.
resolution_deg: 0.25  # angular size of a ring bin, degrees, must divide 360, [0.01, 10]
