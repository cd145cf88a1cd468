%YAML:1.0
---
# mhkf module (modules/mhkf/src/mhkf_module.cpp): the filter as a firmware module. Paths are
# relative to this file.
filter_config: "../mhkf.yml"   # the filter's parameters
ring: ""                       # optional: a ring whose distances drive the centre-heading model ("" - none)
use_heading: 1                 # 0 - heading likelihoods are ignored (the symmetric baseline), 1 - used
pickup_signal: 1               # 1 - the referee's pick-up re-seeds the filter at once, 0 - it must notice by itself
