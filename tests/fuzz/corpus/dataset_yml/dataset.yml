%YAML:1.0
---
name: "fuzz"
camera:
   width: 320
   height: 240
   fx: 299.0
   fy: 299.0
   cx: 159.5
   cy: 119.5
   height_m: 0.5
ring_frames: "ring_frames.csv"
frames: "frames.csv"
field:
   length_m: 9.0
   width_m: 6.0
