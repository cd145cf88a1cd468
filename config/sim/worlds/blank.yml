%YAML:1.0
---
# natlm simulator world (keys, units and ranges: docs/sim.md). Colours [r, g, b] 0..255.
name: "blank"
field:                       # SPL field, metres
   length_m: 9.0000
   width_m: 6.0000
   border_m: 0.7000
   line_width_m: 0.0500
   centre_circle_diameter_m: 1.5000
   penalty_area_length_m: 1.6500
   penalty_area_width_m: 4.0000
   goal_area_length_m: 0.6000
   goal_area_width_m: 2.2000
   penalty_mark_distance_m: 1.3000
   penalty_mark_size_m: 0.1000
   goals: 1
   goal_width_m: 1.6000
   goal_height_m: 0.8000
   goal_post_diameter_m: 0.1000
   goal_depth_m: 0.5000
   carpet_colour: [40, 150, 60]
   line_colour: [235, 235, 235]
   goal_colour: [240, 240, 240]
room:                        # wall planes (field frame, m) and ceiling height
   x_min_m: -6.2945
   x_max_m: 6.3001
   y_min_m: -5.4927
   y_max_m: 4.5463
   height_m: 2.8807
   baseboard_height_m: 0.0800
   wall_colour: [223, 213, 221]
   floor_colour: [118, 94, 122]
   ceiling_colour: [33, 27, 44]
   baseboard_colour: [60, 60, 60]
segments:                    # coloured wall rectangles; from/to along the wall (x on north/south, y on east/west)
   north_panel_0: { wall: "north", kind: "panel", from_m: 2.9280, to_m: 4.0409, bottom_m: 0.0945, top_m: 2.7663, colour: [89, 46, 133] }
   south_shelf_0: { wall: "south", kind: "shelf", from_m: -4.8794, to_m: -4.1417, bottom_m: 0.0000, top_m: 1.6642, colour: [181, 132, 96] }
dynamic:                     # occluders placed anew in every frame
   robots_min: 0
   robots_max: 2
   people_min: 0
   people_max: 0
   people_band_m: 1.0000
