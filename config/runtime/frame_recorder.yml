%YAML:1.0
---
# frame_recorder module (modules/dataset/src/frame_recorder_module.cpp): practice games only (writing
# a PNG takes milliseconds). Paths are relative to this file unless absolute; set `dir` for your robot.
dir: "/tmp/natlm_frames"   # a new folder the frames are written to as a dataset (refused if it holds one)
period_s: 1.0              # one frame per this many seconds, [0.01, 3600]
max_frames: 600            # frames written at most, [1, 100000]
