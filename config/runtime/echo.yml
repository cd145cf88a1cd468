%YAML:1.0
---
# echo module (modules/runtime/plugins/echo_module.cpp): republishes the latest input.
max_age_ms: 500.0      # inputs older than this at tick time are not echoed, milliseconds (0 - no limit), [0, 60000]
