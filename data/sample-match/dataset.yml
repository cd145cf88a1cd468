%YAML:1.0
---
name: "sample-match"
camera:
   width: 320
   height: 240
   fx: 299.0250
   fy: 299.0250
   cx: 159.5000
   cy: 119.5000
   height_m: 0.500
ring_frames: "ring_frames.csv"
sequence: "sequence.csv"
observations: "observations.csv"
field:
   length_m: 9.00
   width_m: 6.00
