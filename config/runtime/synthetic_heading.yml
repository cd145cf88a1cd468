%YAML:1.0
---
# synthetic_heading module (modules/runtime/plugins/synthetic_heading_module.cpp): a stand-in source.
turn_deg_per_s: 30.0   # how fast the peak turns, degrees per second, [-720, 720]
kappa: 40.0            # von Mises concentration of the peak (about 9 degrees), [0, 5000]
peak_weight: 0.7       # mass of the peak, the rest is uniform, [0, 1]
