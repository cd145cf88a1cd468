# Tests of modules/team: the team summary codec, the budget limiter, von Mises modes, and the
# representations' verify() (no DDS).
natlm_add_test(NAME test_team_summary SOURCES test_team_summary.cpp test_verify.cpp test_team_auth.cpp DEPS natlm::team LABELS team)
