#pragma once
// Conversions between the C++ representations (interfaces/) and the IDL types fastddsgen
// generates from interfaces/idl/ at build time. The generated headers need Fast CDR only, not
// Fast DDS. toIdl returns false when the C++ value does not fit the bounded type (wrong bin
// count, too many entries); fromIdl returns nullptr or the reason the IDL value is malformed.
// Neither allocates once `out` is sized (a HeadingLikelihood's p is resized to 360 once).
#include <cstdint>

#include "natlm/dds/idl/CameraFrame.h"
#include "natlm/dds/idl/ColourBands.h"
#include "natlm/dds/idl/FieldFeatures.h"
#include "natlm/dds/idl/GameEvent.h"
#include "natlm/dds/idl/HeadingLikelihood.h"
#include "natlm/dds/idl/Odometry.h"
#include "natlm/dds/idl/PoseHypotheses.h"
#include "natlm/dds/idl/TeamSummary.h"
#include "natlm/interfaces/motion_and_features.hpp"
#include "natlm/interfaces/representations.hpp"
#include "natlm/team/team_auth.hpp"

namespace natlm::dds {

inline constexpr int kIdlHeadingBins = 360;

bool toIdl(const HeadingLikelihood& in, std::uint8_t team, idl::HeadingLikelihood& out);
const char* fromIdl(const idl::HeadingLikelihood& in, HeadingLikelihood& out);

bool toIdl(const PoseHypotheses& in, idl::PoseHypotheses& out);
const char* fromIdl(const idl::PoseHypotheses& in, PoseHypotheses& out);

/// The TeamSummary topic is authenticated (team/team_auth.hpp): toIdl seals the payload with the
/// process's team authenticator, fromIdl opens it and fails with "foreign team", "forged" or
/// "replayed" (a bus counts those as dropped_invalid; teamSummaryAuthStats() counts them by cause).
bool toIdl(const TeamSummary& in, idl::TeamSummary& out);
const char* fromIdl(const idl::TeamSummary& in, TeamSummary& out);

/// The key and this robot's team for the TeamSummary topic, for the whole process (one team
/// participant per robot process; the replay window is the process's). Until it is called: the
/// demo key (team_auth.hpp) and team 0, as config/dds/team_auth.yml and team_summary.yml ship.
/// Resets the counters and the replay window.
void configureTeamSummaryAuth(const team::TeamKey& key, std::uint8_t team);
/// What the process's TeamSummary receivers accepted and dropped (foreign team, forged, replayed).
team::TeamAuthStats teamSummaryAuthStats();

bool toIdl(const ColourBands& in, idl::ColourBands& out);
const char* fromIdl(const idl::ColourBands& in, ColourBands& out);

/// The largest image a CameraFrame sample carries: 1280 x 960 pixels (a Nao V6 camera's full
/// resolution) in YUYV, 640 x 480 in BGR; toIdl refuses larger ones.
inline constexpr int kIdlFrameMaxWidth = 1280, kIdlFrameMaxHeight = 960;
inline constexpr std::size_t kIdlFrameMaxPixelBytes = 2457600;
/// The image's rows are copied into out.pixels (packed: the stride dropped); `team` is the key.
bool toIdl(const CameraFrame& in, std::uint8_t team, idl::CameraFrame& out);
/// out.image points into in.pixels(): valid while `in` is unchanged.
const char* fromIdl(const idl::CameraFrame& in, CameraFrame& out);

/// The firmware's inputs (odometry, field features, game events): `team` is the key. toIdl refuses
/// a feature count outside 0..32; fromIdl a count or feature kind out of range, an unknown event.
bool toIdl(const Odometry& in, std::uint8_t team, idl::Odometry& out);
const char* fromIdl(const idl::Odometry& in, Odometry& out);
bool toIdl(const FieldFeatures& in, std::uint8_t team, idl::FieldFeatures& out);
const char* fromIdl(const idl::FieldFeatures& in, FieldFeatures& out);
bool toIdl(const GameEvent& in, std::uint8_t team, idl::GameEvent& out);
const char* fromIdl(const idl::GameEvent& in, GameEvent& out);

}  // namespace natlm::dds
