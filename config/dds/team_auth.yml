%YAML:1.0
---
# Team channel authentication (modules/team/include/natlm/team/team_auth.hpp): every team summary,
# survey chunk and digest carries a counter and a BLAKE2b-128 tag under this key; a receiver drops
# and counts another team's, a forged and a replayed message.
key: "demo"   # 64 hex digits (32 bytes), the team's own secret (e.g. `openssl rand -hex 32`), shared by
              # its robots only; "demo": the published demo/test key, which keeps out other teams by
              # their team number and garbage by its tag, but no attacker
