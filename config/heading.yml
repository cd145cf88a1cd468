%YAML:1.0
---
# natlm heading module: the estimators. "default" is the method recommended for firmware.
bins: 360                 # bins of the output HeadingLikelihood over 360 degrees, [8, 3600]
binning:                  # the report's Region Binning (3.2), kept faithful
  regions: 36             # equal arcs the ring is split into, [2, 3600]
  equal_threshold: 30.0   # |dY|+|dU|+|dV| at or below which two pixels are "equal", [0, 765]
default:                  # the project's estimator (docs/heading.md)
  work_bins: 180          # correlation shifts over 360 degrees (template resolution 2 deg), [36, 3600]
  scales: [0.55, 0.7, 0.85, 1.0, 1.2, 1.45, 1.8, 2.3]  # magnifications of the view against the ring searched (parallax), (0.1, 10)
  view_half_deg: 40.0     # half view angle the warps are tabulated for, degrees, [5, 89]
  centre_sigma_deg: 100.0  # Gaussian weight of columns around the optical axis, view degrees, [1, 180]
  skews: [0.0]            # oblique-view skews searched: view bearing = s*d*(1 + skew*s*d/30deg), unitless
  obliques_deg: []        # circle warp (docs/heading.md) when not empty: view obliquities searched, degrees, (-80, 80)
  ring_rows_px: [-15.0, -5.0, 5.0, 15.0]  # template rows, reference pixels (horizon.yml) from the horizon in the ring frames (+ is down)
  offsets_px: [-20.0, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0]  # horizon errors searched, reference pixels (5.24 per degree)
  adaptive_offsets: 1     # 1: the three offsets nearest the search's centre always (0, or the tracked horizon), the outer ones only while the best fit sits at the outermost one tried (docs/heading.md, "How it works"); 0: all
  horizon_track_rate: 0.0  # >0: the search's centre follows the horizon found in confident frames (a head calibration that is off), this share of the way per frame (a running mean at first); 0: every frame searched around 0, [0, 1]
  horizon_track_confidence: 0.3  # ... frames at least this confident move it, [0, 1]
  band_half_px: 3.0       # vertical averaging around each template row, reference pixels (ring space), [0, 100]
  parts: 3                # the view's line cut into this many parts; all but the middle one may slide (parallax), [1, 16]
  part_slack_deg: 2.0     # how far an outer part may slide against the middle one, ring degrees (rounded to work bins), [0, 30]
  prescreen_keep: 0       # hypotheses kept after a pass on the horizon row alone (0: all; needs coarse_peaks: 0), [0, 10000]
  coarse_peaks: 0         # >0: coarse to fine (docs/heading.md, "Coarse to fine"; measured, not yet faster enough to ship): the full model only for the best magnifications of this many peaks of a coarse pass (every magnification, the middle offset, one rigid template); 0: the full model everywhere (the full search), [0, 8]
  coarse_step_deg: 4.0    # ... the coarse pass's shift step, degrees, [360 / work_bins, 10]
  coarse_scales: 3        # ... magnifications given the full model per peak (the coarse pass's best there), [1, 32]
  coarse_separation_deg: 15.0  # ... peaks at least this far apart, degrees, [0, 180]
  fine_reach_bins: 4      # ... work bins either side of a peak whose score is the full model's alone; elsewhere at least the coarse score fitted to the full model's, [0, work_bins / 4]
  marginalise: 0          # 1: sum the likelihoods of the hypotheses; 0: take the best hypothesis per heading
  temperature: 0.8         # correlation-score units per e-fold of probability, [1e-4, 100]
  calibration_temperature: [0.106, -0.238, -0.248, -0.468]  # the temperature times exp(t0 + t1 (0.75 - q) + t2 (1 - usable) + t3 (1 - terms / max)), from the best match's score per term q, the share of its view usable and the terms that correlated (docs/heading.md, "How it works"); []: none
  calibration_floor: [-2.84, -1.60, 8.46, 2.67]  # ... and a uniform share of uniform_floor + (1 - uniform_floor) sigma(f0 + f1 margin + f2 (q - 0.75) + f3 (1 - usable)), margin the best score over the best 15 degrees away; []: none
  uniform_floor: 0.02     # share of a uniform distribution mixed in, [0, 1]
  gap_quantile: 0.9       # headings the ring has no data for (a gap) score at least this quantile of the others' scores, [0, 1]
  gap_reach_deg: 25.0     # ... a gap: more than half of +- this around the heading unseen, degrees, [1, 90]
  peak_blur_deg: 0.0      # Gaussian smoothing of the distribution, degrees sd (1.0: lower NLL, fewer local maxima), [0, 30]
  parallax_blur_deg: 1.5  # Gaussian smoothing per doubling (or halving) of the winning magnification, degrees sd, [0, 30]
  min_contrast: 2.0       # line standard deviation (0..255) below which a channel is ignored, [0, 255]
  channel_weight: [1.0, 1.0, 1.0, 0.0]  # Y, U, V, dY/dbearing, [0, 10] each; 0 skips the channel
  fixed_point: 1          # 1: correlate in int16 fixed point (twice as fast; scores within ~1e-4 of float); 0: float
  kernel_isa: "auto"      # vector code: auto (the fastest this CPU runs), avx512, avx2, sse2 (a Nao V6), portable; the same output, only the time differs
  mean_weight: 0.45       # ZNCC drops each row's mean colour, brightness and contrast: penalties for their disagreement with the ring window's, in a form an exposure change leaves alone; score units at one tolerance; 0: off (docs/heading.md, "How it works"), [0, 100]
  mean_chroma_tol: 20.0   # difference of 128 (U - 128) / Y (and of V) costing mean_weight, 0..255 units at Y 128, [0.1, 255]
  mean_luma_ratio: 1.6    # brightness ratio costing mean_weight where the rows disagree (the vertical profile of brightness), [1.01, 100]
  mean_gain_ratio: 3.0    # a brightness ratio common to all rows (an exposure change) costs mean_weight only at this ratio, [1.01, 1e6]
  mean_cap: 2.0           # the penalty stops growing at mean_weight * this (tolerances squared), [0.01, 1e6]
  contrast_weight: 0.15   # ... the contrast: per row and channel, the line's std against the ring window's, less the row's brightness ratio, score units at one tolerance; 0: off, [0, 100]
  contrast_ratio: 1.6     # std ratio costing contrast_weight, [1.01, 100]
  contrast_cap: 2.0       # the penalty stops growing at contrast_weight * this (tolerances squared), [0.01, 1e6]
  positions:              # with a ring that knows distances (ring build --distances): predict the view
    spacing_m: 1.5        # grid of hypothesised positions, metres apart; 0 never warps, [0, 100]
    half_length_m: 4.5    # grid extent along x from the centre, metres, [0, 100]
    half_width_m: 3.0     # grid extent along y from the centre, metres, [0, 100]
    min_clearance_m: 0.5  # positions nearer the surroundings than this are skipped, metres
    min_coverage: 0.8     # share of ring bins with a distance needed to warp, [0, 1]
    keep_positions: 0     # >0: only this many positions, the best on a horizon-row look, are matched fully
    scales: [0.85, 1.0, 1.18]  # residual magnifications searched against each position's panorama
