%YAML:1.0
---
# team_summary module (modules/team/src/team_summary_module.cpp).
stale_ms: 1000.0    # pose / heading older than this is not flagged valid, milliseconds, [1, 60000]
# The budget limiter, as in config/dds/team.yml:
budget:
  team_messages_per_game: 1200   # messages per team per game, league rule; 1..100000
  robots: 5                      # robots sharing the team budget; 1..20
  game_s: 1200.0                 # seconds of play (2 x 600 s); 1..36000
  reserve_fraction: 0.1          # share of a robot's budget kept for the end / urgent news; 0..0.5
  reserve_open_s: 60.0           # the reserve opens this many seconds before the end; 0..36000
  burst: 3                       # messages the pacing may run ahead of its line; 0..100
  min_interval_s: 1.0            # seconds between two messages of one robot, at least; 0..600
  heartbeat_s: 10.0              # seconds - send at least this often when the budget allows; 0..3600
  pose_change_m: 0.5             # metres - a pose move this large is news; 0..20
  theta_change_deg: 20.0         # degrees - a heading change this large is news; 0..180
  mode_change_deg: 20.0          # degrees - a heading mode moving this much is news; 0..180
  confidence_change: 0.25        # heading confidence change that is news; 0..1
  max_payload_bytes: 128         # bytes, league limit on one message; >= 48 (the codec's size)
