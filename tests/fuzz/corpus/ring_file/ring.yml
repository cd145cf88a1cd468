%YAML:1.0
---
natlm_ring_version: 1
resolution_deg: 45.
bins: 8
rows: 2
row_offset_px: !!opencv-matrix
   rows: 1
   cols: 2
   dt: f
   data: [ -1., 1. ]
y: !!opencv-matrix
   rows: 2
   cols: 8
   dt: f
   data: [ 0., 10., 20., 30., 40., 50., 60., 70., 80., 90., 100., 110.,
       120., 130., 140., 150. ]
u: !!opencv-matrix
   rows: 2
   cols: 8
   dt: f
   data: [ 128., 128., 128., 128., 128., 128., 128., 128., 128., 128.,
       128., 128., 128., 128., 128., 128. ]
v: !!opencv-matrix
   rows: 2
   cols: 8
   dt: f
   data: [ 100., 101., 102., 103., 104., 105., 106., 107., 108., 109.,
       110., 111., 112., 113., 114., 115. ]
weight: !!opencv-matrix
   rows: 1
   cols: 8
   dt: f
   data: [ 1., 1., 1., 0., 1., 1., 1., 1. ]
stability: !!opencv-matrix
   rows: 1
   cols: 8
   dt: f
   data: [ 5.00000000e-01, 5.00000000e-01, 5.00000000e-01,
       5.00000000e-01, 5.00000000e-01, 5.00000000e-01, 5.00000000e-01,
       5.00000000e-01 ]
distance_m: !!opencv-matrix
   rows: 1
   cols: 8
   dt: f
   data: [ 4., 4., 5., 0., 6., 6., 5., 4. ]
