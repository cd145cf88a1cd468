%YAML:1.0
---
# sim_source module (modules/sim/src/sim_source_module.cpp): a simulated robot's camera, odometry,
# field features and the referee's pick-up. Tick it at the match rate (sim.yml match.rate_hz: one
# row per tick). Paths are relative to this file.
world: "../sim/worlds/lab.yml"   # world file
sim_config: "../sim/sim.yml"     # simulator parameters
horizon_config: "../horizon.yml" # the sampler's band: the rows rendered
robots: 3                        # robots in the match (this one: the host's robot.player), [1, 7]
seconds: 60                      # match length, seconds, [1, 3600]
start_s: 0                       # the first tick plays the row at this match time (a robot that rejoins), seconds, [0, seconds]
seed: 1                          # match seed (the same for every robot of a match), [0, 2147483647]
band_margin_px: 3                # rows rendered beyond the sampler's band, pixels, [0, 100]
camera_every_n: 1                # a camera frame every N rows, [1, 30]
occluders: 1                     # 1 - the teammates are drawn into the frames, 0 - not
pickup_signal: 1                 # 1 - the referee's pick-up is published when the robot is kidnapped, 0 - never
