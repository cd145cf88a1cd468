%YAML:1.0
---
# natlm simulator world (keys, units and ranges: docs/sim.md). Colours [r, g, b] 0..255.
name: "lab-uncluttered"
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
   south_door_1: { wall: "south", kind: "door", from_m: -4.1515, to_m: -3.0550, bottom_m: 0.0000, top_m: 2.1777, colour: [100, 100, 106] }
   south_shelf_2: { wall: "south", kind: "shelf", from_m: -0.2856, to_m: 0.7641, bottom_m: 0.0000, top_m: 1.4574, colour: [195, 148, 92] }
   east_panel_0: { wall: "east", kind: "panel", from_m: -1.6035, to_m: 0.5675, bottom_m: 0.2551, top_m: 2.8751, colour: [46, 98, 82] }
   west_panel_0: { wall: "west", kind: "panel", from_m: -4.6881, to_m: -4.1624, bottom_m: 0.0470, top_m: 2.7883, colour: [219, 64, 147] }
   west_panel_1: { wall: "west", kind: "panel", from_m: 1.7646, to_m: 2.3159, bottom_m: 0.2672, top_m: 2.4860, colour: [41, 92, 124] }
objects:                     # static objects outside the carpet
   box_0: { shape: "box", x_m: 3.0367, y_m: -4.5342, yaw_deg: 35.7213, size_x_m: 0.7871, size_y_m: 0.8374, bottom_m: 0.0000, height_m: 1.0437, colour: [124, 124, 127] }
   desk_1: { shape: "desk", x_m: -0.4473, y_m: -4.5408, yaw_deg: 8.1863, size_x_m: 1.2147, size_y_m: 0.8863, bottom_m: 0.0000, height_m: 0.7056, colour: [117, 117, 121] }
   cylinder_2: { shape: "cylinder", x_m: -3.4961, y_m: -4.8322, yaw_deg: -42.1009, radius_m: 0.1967, bottom_m: 0.0000, height_m: 2.8807, colour: [160, 85, 44] }
   cylinder_3: { shape: "cylinder", x_m: 2.4849, y_m: -4.4350, yaw_deg: 0.0000, radius_m: 0.2505, bottom_m: 0.0000, height_m: 2.8807, colour: [195, 115, 71] }
   desk_4: { shape: "desk", x_m: 2.2519, y_m: -4.6671, yaw_deg: -6.9072, size_x_m: 1.1484, size_y_m: 0.8509, bottom_m: 0.0000, height_m: 0.7472, colour: [184, 121, 99] }
dynamic:                     # occluders placed anew in every frame
   robots_min: 0
   robots_max: 2
   people_min: 0
   people_max: 0
   people_band_m: 1.0000
