# natlm::team: what a robot tells its teammates within the league's budget (128-byte payloads,
# about 1200 messages per team per game): the team summary and survey codecs, von Mises heading
# modes, the budget limiter, and the team_summary firmware module. No Fast DDS here: the bytes
# travel over modules/dds.
natlm_add_module(NAME team
  SOURCES src/team_summary_codec.cpp src/von_mises.cpp src/budget_limiter.cpp src/survey_codec.cpp
          src/team_auth.cpp
  DEPS natlm::interfaces natlm::core
  PRIVATE_DEPS PkgConfig::SODIUM)
natlm_add_plugin(NAME team_summary SOURCES src/team_summary_module.cpp DEPS natlm::team)
