%YAML:1.0
---
# heading module (modules/heading/src/heading_module.cpp). Paths are relative to this file.
method: "default"                    # estimator - binning | xcorr | default
ring: "../../data/ring.yml"          # ring recorded on the centre spot (natlm ring build)
horizon_config: "../horizon.yml"     # horizon sampler parameters
heading_config: "../heading.yml"     # estimator parameters
