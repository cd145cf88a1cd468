%YAML:1.0
---
# natlm simulator world (keys, units and ranges: docs/sim.md). Colours [r, g, b] 0..255.
name: "lab"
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
   x_min_m: -7.7073
   x_max_m: 7.2322
   y_min_m: -6.2662
   y_max_m: 6.2758
   height_m: 2.8780
   baseboard_height_m: 0.0800
   wall_colour: [187, 197, 197]
   floor_colour: [134, 91, 123]
   ceiling_colour: [39, 27, 34]
   baseboard_colour: [60, 60, 60]
segments:                    # coloured wall rectangles; from/to along the wall (x on north/south, y on east/west)
   north_door_0: { wall: "north", kind: "door", from_m: -0.5992, to_m: 0.2102, bottom_m: 0.0000, top_m: 2.0704, colour: [182, 136, 93] }
   north_window_1: { wall: "north", kind: "window", from_m: 3.8336, to_m: 5.2703, bottom_m: 0.8621, top_m: 2.3000, colour: [160, 212, 231] }
   north_window_2: { wall: "north", kind: "window", from_m: -7.2384, to_m: -5.7062, bottom_m: 1.0357, top_m: 2.3000, colour: [179, 205, 236] }
   south_panel_0: { wall: "south", kind: "panel", from_m: 3.6868, to_m: 5.3864, bottom_m: 0.2582, top_m: 2.6846, colour: [161, 85, 115] }
   south_panel_1: { wall: "south", kind: "panel", from_m: 3.7501, to_m: 4.7937, bottom_m: 0.0505, top_m: 2.7765, colour: [79, 170, 128] }
   south_panel_2: { wall: "south", kind: "panel", from_m: -0.2532, to_m: 2.1674, bottom_m: 0.2223, top_m: 2.8109, colour: [32, 47, 186] }
   east_panel_0: { wall: "east", kind: "panel", from_m: 0.2760, to_m: 1.7228, bottom_m: 0.3000, top_m: 2.6983, colour: [101, 15, 121] }
   east_poster_1: { wall: "east", kind: "poster", from_m: 2.7933, to_m: 5.3889, bottom_m: 0.7484, top_m: 1.2312, colour: [123, 83, 180] }
   east_panel_2: { wall: "east", kind: "panel", from_m: 0.3425, to_m: 2.5467, bottom_m: 0.1491, top_m: 2.6150, colour: [56, 55, 112] }
   east_panel_3: { wall: "east", kind: "panel", from_m: -1.7315, to_m: -0.9748, bottom_m: 0.2372, top_m: 2.7382, colour: [113, 66, 48] }
   east_poster_4: { wall: "east", kind: "poster", from_m: -2.4417, to_m: -0.0140, bottom_m: 1.2601, top_m: 2.3766, colour: [177, 18, 101] }
   east_panel_5: { wall: "east", kind: "panel", from_m: 0.8283, to_m: 1.3726, bottom_m: 0.0910, top_m: 2.5808, colour: [142, 144, 68] }
   east_window_6: { wall: "east", kind: "window", from_m: 1.8650, to_m: 2.8134, bottom_m: 0.9534, top_m: 2.3000, colour: [186, 193, 241] }
   west_panel_0: { wall: "west", kind: "panel", from_m: 4.0162, to_m: 6.1230, bottom_m: 0.0073, top_m: 2.8559, colour: [165, 53, 218] }
   west_door_1: { wall: "west", kind: "door", from_m: 4.9833, to_m: 6.2758, bottom_m: 0.0000, top_m: 2.1450, colour: [159, 90, 50] }
   west_panel_2: { wall: "west", kind: "panel", from_m: -5.2288, to_m: -2.7194, bottom_m: 0.3390, top_m: 2.7155, colour: [173, 131, 51] }
   west_window_3: { wall: "west", kind: "window", from_m: -1.9396, to_m: -0.6567, bottom_m: 0.9096, top_m: 2.3000, colour: [179, 201, 223] }
objects:                     # static objects outside the carpet
   box_0: { shape: "box", x_m: -4.7528, y_m: 4.6279, yaw_deg: -24.1199, size_x_m: 1.0312, size_y_m: 0.5663, bottom_m: 0.0000, height_m: 1.4150, colour: [137, 88, 39] }
   box_1: { shape: "box", x_m: -6.5934, y_m: 0.3904, yaw_deg: 0.0000, size_x_m: 0.8693, size_y_m: 1.1778, bottom_m: 0.0000, height_m: 1.4230, colour: [91, 118, 182] }
   cylinder_2: { shape: "cylinder", x_m: -4.9957, y_m: -4.2894, yaw_deg: 28.1937, radius_m: 0.2478, bottom_m: 0.0000, height_m: 0.9007, colour: [115, 14, 111] }
   box_3: { shape: "box", x_m: 1.5583, y_m: 4.5801, yaw_deg: 0.0000, size_x_m: 0.5969, size_y_m: 0.9120, bottom_m: 0.0000, height_m: 1.2275, colour: [136, 40, 171] }
   cylinder_4: { shape: "cylinder", x_m: -6.5934, y_m: 3.4579, yaw_deg: -44.8676, radius_m: 0.1718, bottom_m: 0.0000, height_m: 1.9793, colour: [221, 235, 233] }
   box_5: { shape: "box", x_m: 6.0691, y_m: -5.7020, yaw_deg: 0.0000, size_x_m: 0.7091, size_y_m: 0.8260, bottom_m: 0.0000, height_m: 0.7901, colour: [105, 74, 37] }
   box_6: { shape: "box", x_m: 3.3693, y_m: 4.4856, yaw_deg: 0.0000, size_x_m: 0.7739, size_y_m: 0.5455, bottom_m: 0.0000, height_m: 1.5099, colour: [91, 228, 50] }
   desk_7: { shape: "desk", x_m: -6.9210, y_m: 2.1961, yaw_deg: 0.0000, size_x_m: 1.1112, size_y_m: 0.8792, bottom_m: 0.0000, height_m: 0.7225, colour: [228, 243, 225] }
dynamic:                     # occluders placed anew in every frame
   robots_min: 2
   robots_max: 5
   people_min: 0
   people_max: 2
   people_band_m: 1.0000
