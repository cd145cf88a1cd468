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
   north_poster_1: { wall: "north", kind: "poster", from_m: -5.0022, to_m: -3.8265, bottom_m: 0.3691, top_m: 1.3249, colour: [28, 41, 145] }
   north_window_2: { wall: "north", kind: "window", from_m: -1.9197, to_m: -0.3069, bottom_m: 0.9791, top_m: 2.3000, colour: [152, 199, 242] }
   north_poster_3: { wall: "north", kind: "poster", from_m: 3.8863, to_m: 4.9811, bottom_m: 0.8205, top_m: 1.2361, colour: [18, 169, 175] }
   north_panel_4: { wall: "north", kind: "panel", from_m: 2.5516, to_m: 5.0053, bottom_m: 0.2785, top_m: 2.6830, colour: [20, 70, 92] }
   north_panel_5: { wall: "north", kind: "panel", from_m: -4.2513, to_m: -2.8067, bottom_m: 0.0672, top_m: 2.8758, colour: [109, 85, 60] }
   south_poster_0: { wall: "south", kind: "poster", from_m: -0.4259, to_m: 1.9877, bottom_m: 0.3244, top_m: 1.3363, colour: [137, 47, 228] }
   south_poster_1: { wall: "south", kind: "poster", from_m: -0.9976, to_m: 0.6880, bottom_m: 1.2614, top_m: 2.1902, colour: [48, 140, 170] }
   south_shelf_2: { wall: "south", kind: "shelf", from_m: 1.3812, to_m: 3.3263, bottom_m: 0.0000, top_m: 1.5996, colour: [174, 140, 98] }
   south_panel_3: { wall: "south", kind: "panel", from_m: -4.5681, to_m: -4.0443, bottom_m: 0.2550, top_m: 2.5685, colour: [135, 198, 96] }
   south_poster_4: { wall: "south", kind: "poster", from_m: 4.4358, to_m: 5.9308, bottom_m: 0.9818, top_m: 1.8931, colour: [96, 20, 75] }
   south_door_5: { wall: "south", kind: "door", from_m: -3.5372, to_m: -2.5071, bottom_m: 0.0000, top_m: 2.0140, colour: [145, 96, 62] }
   east_shelf_0: { wall: "east", kind: "shelf", from_m: -3.3272, to_m: -2.6149, bottom_m: 0.0000, top_m: 1.2889, colour: [128, 97, 60] }
   east_panel_1: { wall: "east", kind: "panel", from_m: 1.7965, to_m: 2.7680, bottom_m: 0.0531, top_m: 2.5661, colour: [69, 161, 160] }
   east_poster_2: { wall: "east", kind: "poster", from_m: -2.3333, to_m: -0.7975, bottom_m: 0.5269, top_m: 1.1531, colour: [100, 203, 148] }
   east_panel_3: { wall: "east", kind: "panel", from_m: 1.2498, to_m: 3.5476, bottom_m: 0.1651, top_m: 2.5962, colour: [182, 49, 28] }
   east_poster_4: { wall: "east", kind: "poster", from_m: -2.5274, to_m: -0.5092, bottom_m: 0.8132, top_m: 1.7046, colour: [70, 187, 93] }
   west_panel_0: { wall: "west", kind: "panel", from_m: -0.4106, to_m: 1.0654, bottom_m: 0.0082, top_m: 2.6878, colour: [43, 103, 79] }
   west_window_1: { wall: "west", kind: "window", from_m: -4.3368, to_m: -3.1482, bottom_m: 1.0481, top_m: 2.3000, colour: [188, 191, 233] }
   west_panel_2: { wall: "west", kind: "panel", from_m: -2.5552, to_m: -1.6135, bottom_m: 0.3241, top_m: 2.6493, colour: [49, 121, 128] }
   west_poster_3: { wall: "west", kind: "poster", from_m: -0.0534, to_m: 1.3779, bottom_m: 1.2080, top_m: 2.1189, colour: [39, 81, 119] }
   west_panel_4: { wall: "west", kind: "panel", from_m: -1.0666, to_m: -0.1246, bottom_m: 0.3196, top_m: 2.7718, colour: [35, 120, 96] }
objects:                     # static objects outside the carpet
   cylinder_0: { shape: "cylinder", x_m: 2.4849, y_m: -4.4350, yaw_deg: 0.0000, radius_m: 0.2505, bottom_m: 0.0000, height_m: 2.8807, colour: [195, 115, 71] }
   desk_1: { shape: "desk", x_m: 2.2519, y_m: -4.6671, yaw_deg: -6.9072, size_x_m: 1.1484, size_y_m: 0.8509, bottom_m: 0.0000, height_m: 0.7472, colour: [184, 121, 99] }
   box_3: { shape: "box", x_m: -5.7764, y_m: 2.2433, yaw_deg: 0.0000, size_x_m: 0.5845, size_y_m: 0.3789, bottom_m: 0.0000, height_m: 0.7377, colour: [168, 101, 63] }
   cylinder_4: { shape: "cylinder", x_m: -4.8684, y_m: 4.3304, yaw_deg: 0.0000, radius_m: 0.1106, bottom_m: 0.0000, height_m: 1.7409, colour: [73, 73, 67] }
   box_5: { shape: "box", x_m: 0.4138, y_m: -4.5903, yaw_deg: -30.8975, size_x_m: 0.9274, size_y_m: 0.7315, bottom_m: 0.0000, height_m: 0.5999, colour: [19, 166, 178] }
   box_6: { shape: "box", x_m: -2.0689, y_m: -4.7195, yaw_deg: -43.4817, size_x_m: 0.8900, size_y_m: 0.3494, bottom_m: 0.0000, height_m: 0.7069, colour: [224, 231, 233] }
dynamic:                     # occluders placed anew in every frame
   robots_min: 2
   robots_max: 5
   people_min: 0
   people_max: 2
   people_band_m: 1.0000
