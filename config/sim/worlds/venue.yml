%YAML:1.0
---
# natlm simulator world (keys, units and ranges: docs/sim.md). Colours [r, g, b] 0..255.
name: "venue"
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
   x_min_m: -8.6016
   x_max_m: 8.6092
   y_min_m: -8.0536
   y_max_m: 6.7631
   height_m: 2.8807
   baseboard_height_m: 0.0800
   wall_colour: [223, 213, 221]
   floor_colour: [118, 94, 122]
   ceiling_colour: [33, 27, 44]
   baseboard_colour: [60, 60, 60]
segments:                    # coloured wall rectangles; from/to along the wall (x on north/south, y on east/west)
   north_panel_0: { wall: "north", kind: "panel", from_m: 4.3288, to_m: 5.4417, bottom_m: 0.0945, top_m: 2.7663, colour: [89, 46, 133] }
   north_poster_1: { wall: "north", kind: "poster", from_m: -6.7869, to_m: -5.6112, bottom_m: 0.3691, top_m: 1.3249, colour: [28, 41, 145] }
   north_window_2: { wall: "north", kind: "window", from_m: -2.3879, to_m: -0.7750, bottom_m: 0.9791, top_m: 2.3000, colour: [152, 199, 242] }
   south_door_0: { wall: "south", kind: "door", from_m: -4.7138, to_m: -3.5085, bottom_m: 0.0000, top_m: 2.0039, colour: [195, 148, 92] }
   south_poster_1: { wall: "south", kind: "poster", from_m: 4.4245, to_m: 5.2649, bottom_m: 0.8508, top_m: 1.8339, colour: [116, 47, 40] }
   east_shelf_0: { wall: "east", kind: "shelf", from_m: -7.8832, to_m: -6.9802, bottom_m: 0.0000, top_m: 0.9007, colour: [145, 106, 47] }
   east_panel_1: { wall: "east", kind: "panel", from_m: -7.7517, to_m: -5.3116, bottom_m: 0.2622, top_m: 2.5753, colour: [158, 47, 55] }
   east_panel_2: { wall: "east", kind: "panel", from_m: 5.2141, to_m: 6.2308, bottom_m: 0.1894, top_m: 2.6419, colour: [46, 128, 191] }
   east_panel_3: { wall: "east", kind: "panel", from_m: 0.4384, to_m: 1.9035, bottom_m: 0.3139, top_m: 2.6115, colour: [60, 110, 68] }
   east_panel_4: { wall: "east", kind: "panel", from_m: 1.6223, to_m: 3.1606, bottom_m: 0.0948, top_m: 2.8244, colour: [171, 76, 225] }
   west_panel_0: { wall: "west", kind: "panel", from_m: 0.1820, to_m: 2.1137, bottom_m: 0.2678, top_m: 2.8634, colour: [224, 96, 198] }
   west_poster_1: { wall: "west", kind: "poster", from_m: -3.9777, to_m: -3.3303, bottom_m: 1.0179, top_m: 1.9366, colour: [53, 76, 104] }
objects:                     # static objects outside the carpet
   desk_0: { shape: "desk", x_m: -6.9853, y_m: -1.0238, yaw_deg: -31.3394, size_x_m: 1.2828, size_y_m: 0.7491, bottom_m: 0.0000, height_m: 0.7532, colour: [239, 222, 216] }
   box_1: { shape: "box", x_m: -7.6547, y_m: -0.8876, yaw_deg: 0.0000, size_x_m: 0.3203, size_y_m: 1.0946, bottom_m: 0.0000, height_m: 1.1557, colour: [147, 91, 41] }
   desk_2: { shape: "desk", x_m: 6.9872, y_m: -4.5355, yaw_deg: 0.0000, size_x_m: 1.2376, size_y_m: 0.6281, bottom_m: 0.0000, height_m: 0.7262, colour: [231, 240, 218] }
   cylinder_3: { shape: "cylinder", x_m: 6.8445, y_m: 1.3466, yaw_deg: -1.3428, radius_m: 0.2227, bottom_m: 0.0000, height_m: 1.4099, colour: [65, 152, 87] }
   cylinder_4: { shape: "cylinder", x_m: -4.8099, y_m: -7.1493, yaw_deg: 0.0000, radius_m: 0.2123, bottom_m: 0.0000, height_m: 2.8807, colour: [182, 182, 189] }
   cylinder_5: { shape: "cylinder", x_m: 3.4334, y_m: -6.5917, yaw_deg: 0.0000, radius_m: 0.2505, bottom_m: 0.0000, height_m: 2.8807, colour: [195, 115, 71] }
dynamic:                     # occluders placed anew in every frame
   robots_min: 3
   robots_max: 7
   people_min: 8
   people_max: 25
   people_band_m: 2.5000
