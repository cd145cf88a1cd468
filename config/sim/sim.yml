%YAML:1.0
---
# natlm simulator parameters (modules/sim, docs/sim.md). Every key is required (a file without the
# detector section gets its defaults).
camera:                      # the Nao's top camera
   width: 320                # pixels [32, 4096]; 640x480 for the full-size camera
   height: 240               # pixels [24, 4096]
   hfov_deg: 56.3            # horizontal field of view, degrees [10, 150]; fx = (width/2)/tan(hfov/2)
   height_m: 0.50            # camera height above the floor, metres [0.1, 3]
pose:                        # random frame poses
   pitch_min_deg: -3.0       # degrees [-45, 45], positive looks down (uniform in [min, max])
   pitch_max_deg: 18.0       # degrees [min, 45]
   roll_sigma_deg: 2.0       # degrees [0, 20], normal
   roll_max_deg: 5.0         # degrees [0, 30], redrawn beyond
   height_sigma_m: 0.01      # camera height jitter, metres [0, 0.2]
   field_margin_m: 0.0       # poses within the field lines plus this margin, metres [-2, 2]
horizon_error:               # joint-angle error behind the kinematic horizon (source report, section 5)
   pitch_sigma_deg: 0.7      # degrees [0, 10]
   roll_sigma_deg: 0.5       # degrees [0, 10] (dev-sim: 0.66 pitch, 0.46 roll rms)
   pitch_offset_deg: 0.0     # a fixed error on top (a head calibration off), degrees [-10, 10]; natlm sim frames
   roll_offset_deg: 0.0      # the same for the roll, degrees [-10, 10]
   offset_random_sign: 0     # 1: each frame's offsets up or down at random (an error of that size either way) (1/0)
   on_ring_frames: 0         # 1: the calibration frames' horizon lines carry the same error; 0: exact (1/0)
effects:                     # photometric effects, drawn per frame
   gain_min: 0.75            # exposure gain (lighting change), [0.1, 3]
   gain_max: 1.25            # [gain_min, 3]
   white_balance_sigma: 0.06 # relative per-channel white-balance error (sigma), [0, 0.5]
   vignetting_min: 0.10      # darkening at the image corners, [0, 0.99]
   vignetting_max: 0.35      # [vignetting_min, 0.99]
   noise_sigma_min: 2.0      # Gaussian sensor noise per channel, grey levels [0, 64]
   noise_sigma_max: 5.0      # [noise_sigma_min, 64]
   blur_probability: 0.6     # share of frames with horizontal motion blur, [0, 1]
   blur_max_px: 12           # blur box length, pixels, uniform in [2, max]; [0, 200]
   chroma_422: 1             # pixel pairs share chroma like the Nao's YUV422 (1/0)
   ring_blur: 0              # blur on calibration frames too (they are taken standing still) (1/0)
   ring_occluders: 0         # robots/people on calibration frames (1/0)
   distortion_k1: -0.05        # radial lens distortion, every frame: undistorted normalised radius r lands at r (1 + k1 r^2); < 0 barrel, [-0.5, 0.5]
   lens_blur_sigma_px: 0.7   # the lens's softness: Gaussian blur of every frame, sd in pixels, [0, 10]
   blur_vertical_probability: 0.3  # share of frames with vertical motion blur (a walk's bob), [0, 1]
   blur_vertical_max_px: 4   # its box length, pixels, uniform in [2, max]; [0, 50]
   drift_gain: 0.9           # the lighting since calibration: every frame (not the ring frames) at this exposure gain, [0.2, 3]
   drift_white_balance: 0.03  # ... and warmer by this share (red x (1 + d), blue x (1 - d)), [-0.5, 0.5]
detector:                    # the framework's robot and person detector: boxes in frames.csv's occluders column
   enabled: 1                # write the column (natlm locate then ignores the band inside the boxes) (1/0)
   probability: 0.9          # chance a visible robot or person is reported, [0, 1]
   box_sigma_px: 2.0         # noise of each box edge, image pixels [0, 100]
   range_max_m: 6.0          # nothing farther is reported, metres [0, 100]
   false_rate: 0.0           # false boxes per frame on average (random size and place), [0, 10]
ring:
   step_deg: 40.0            # calibration frames' left borders at 0, step, ...; degrees [1, 180]
match:                       # natlm sim match
   rate_hz: 30.0             # camera frames (sequence rows) per second per robot, [1, 120]
   walk_speed_max_mps: 0.3   # metres per second [0.01, 2]
   turn_rate_max_dps: 60.0   # degrees per second [1, 360]
   kidnap_rate_per_min: 1.0  # referee pick-ups per robot per minute, [0, 60]
   odom_scale_sigma: 0.05    # per-robot systematic translation scale error (sigma), [0, 0.5]
   odom_drift_deg_per_m: 3.0 # per-robot systematic heading drift per metre (sigma), degrees [0, 90]
   odom_trans_noise: 0.05    # random translation error per step, fraction of the step [0, 1]
   odom_rot_noise: 0.05      # random rotation error per step, fraction of the turn [0, 1]
   odom_rot_per_m_deg: 2.0   # random-walk heading error, sigma in degrees per sqrt(metre walked) [0, 90]
   slip_rate_per_min: 1.0    # foot slips per robot per minute (unodometered motion), [0, 60]
   slip_size_m: 0.10         # slip displacement sigma, metres [0, 2]
   slip_turn_deg: 10.0       # slip rotation sigma, degrees [0, 180]
   detect_probability: 0.6   # chance a visible feature is reported in a frame, [0, 1]
   false_positive_rate: 0.02 # spurious features per frame, [0, 10]
   feature_range_max_m: 5.0  # lines, spots, circle seen up to this range, metres [0.5, 20]
   post_range_max_m: 6.0     # goal posts seen up to this range, metres [0.5, 20]
   range_sigma_frac: 0.08    # range noise sigma, fraction of the range [0, 1]
   range_sigma_min_m: 0.05   # range noise sigma floor, metres [0, 2]
   bearing_sigma_deg: 2.0    # bearing noise sigma, degrees [0, 30]
   sway_pitch_deg: 1.5       # walking sway amplitude of the camera pitch, degrees [0, 20]
   sway_roll_deg: 1.5        # walking sway amplitude of the camera roll, degrees [0, 20]
   head_pitch_deg: 8.0       # mean camera pitch while playing, degrees [-30, 45]
   head_scan_deg: 45.0       # amplitude of the head's side-to-side scan (yaw against the body), degrees [0, 119.5]; 0: straight
   head_scan_period_s: 4.0   # one scan, out and back, seconds [0.5, 60]
