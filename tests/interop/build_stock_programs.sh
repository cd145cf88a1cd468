#!/usr/bin/env bash
# Builds the example publisher and subscriber that Debian's fastddsgen generates ("-example CMake")
# from natlm's installed IDL, changed only where docs/topics.md ("Connect your own program") says:
# the participant from natlm's profile file and domain, the topic name, and the two places the
# generated code leaves to its user (fill the sample to send, print the sample received).
# The test (test_stock_interop.cpp) sets the domain in NATLM_INTEROP_DOMAIN, so that it runs in
# domains of its own; docs/topics.md writes the number there (42 / 43).
# Args: BUILD_DIR WORK_DIR. WORK_DIR is kept between runs: unchanged files are not rebuilt.
set -euo pipefail
build=$1; work=$2
prefix=$work/prefix
rm -rf "$prefix"
mkdir -p "$work"
# What a user's machine has after `cmake --install`: share/natlm/idl and share/natlm/config.
cmake --install "$build" --prefix "$prefix" --component natlm_idl >/dev/null
cmake --install "$build" --prefix "$prefix" --component natlm_config >/dev/null
idl=$prefix/share/natlm/idl
profile=$prefix/share/natlm/config/dds/local.xml
for f in HeadingLikelihood.idl TeamSummary.idl PoseHypotheses.idl ColourBands.idl TeamPayload.idl; do
  [ -f "$idl/$f" ] || { echo "not installed: share/natlm/idl/$f"; exit 1; }
done
[ -f "$profile" ] || { echo "not installed: share/natlm/config/dds/local.xml"; exit 1; }
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

# Replaces the text FROM by TO in FILE, failing when FROM is not there (fastddsgen's output changed).
replace() {
  grep -qF "$1" "$3" || { echo "$3: '$1' not found: fastddsgen's output changed"; exit 1; }
  FROM=$1 TO=$2 perl -0pi -e 's/\Q$ENV{FROM}\E/$ENV{TO}/' "$3"
}

now_ns='std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count()'
now_us='std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count()'

for t in HeadingLikelihood TeamSummary; do
  case $t in
    HeadingLikelihood) topic=natlm/heading ;;
    TeamSummary) topic=natlm/team/summary ;;
  esac
  fresh=$work/fresh/$t src=$work/src/$t bin=$work/build/$t
  rm -rf "$fresh"
  mkdir -p "$fresh" "$src"
  fastddsgen -example CMake -replace -d "$fresh" "$idl/$t.idl" >"$work/fastddsgen_$t.log"
  for side in Publisher Subscriber; do
    f=$fresh/$t$side.cxx
    # 1. The participant: natlm's local profile (SHM and UDP on 127.0.0.1), natlm's domain.
    replace 'participant_ = DomainParticipantFactory::get_instance()->create_participant(0, pqos);' \
      "DomainParticipantFactory::get_instance()->load_XML_profiles_file(\"$profile\");
    participant_ = DomainParticipantFactory::get_instance()->create_participant_with_profile(
        std::atoi(std::getenv(\"NATLM_INTEROP_DOMAIN\")), \"natlm_local\");" "$f"
    # 2. The topic name.
    replace "\"${t}Topic\"" "\"$topic\"" "$f"
    sed -i '0,/^#include/s//#include <chrono>\n#include <cstdio>\n#include <cstdlib>\n#include/' "$f"
  done
  # 3. What the user writes where the generated code asks for it.
  case $t in
    HeadingLikelihood)
      replace '/* Initialize your structure here */' "/* Initialize your structure here */
    st.team(9);
    st.player(3);
    st.stamp_us($now_us);
    for (auto it = st.p().begin(); it != st.p().end(); ++it) *it = 1.0f / 360.0f;" "$fresh/${t}Publisher.cxx"
      replace '// Print your structure data here.' "// Print your structure data here.
            std::printf(\"natlm-sample team %d player %d stamp_us %lld source_ns %lld received_ns %lld\\n\",
                        int(st.team()), int(st.player()), static_cast<long long>(st.stamp_us()),
                        static_cast<long long>(info.source_timestamp.to_ns()), static_cast<long long>($now_ns));
            std::fflush(stdout);" "$fresh/${t}Subscriber.cxx"
      ;;
    TeamSummary)
      replace '// Print your structure data here.' "// Print your structure data here.
            std::printf(\"natlm-summary team %d player %d source_ns %lld received_ns %lld payload \",
                        int(st.team()), int(st.player()), static_cast<long long>(info.source_timestamp.to_ns()),
                        static_cast<long long>($now_ns));
            for (unsigned char b : st.payload()) std::printf(\"%02x\", b);
            std::printf(\"\\n\");
            std::fflush(stdout);" "$fresh/${t}Subscriber.cxx"
      ;;
  esac
  if [ $t = HeadingLikelihood ]; then
    # A second subscriber that keeps Fast DDS's default participant (builtin transports, multicast
    # discovery): only the domain and the topic changed. Run in a network namespace of its own by
    # default_participant_test.sh: natlm_local's unicast announcements alone must find it.
    f=$fresh/${t}SubscriberDefault.cxx
    cp "$fresh/${t}Subscriber.cxx" "$f"
    replace "DomainParticipantFactory::get_instance()->load_XML_profiles_file(\"$profile\");
    participant_ = DomainParticipantFactory::get_instance()->create_participant_with_profile(
        std::atoi(std::getenv(\"NATLM_INTEROP_DOMAIN\")), \"natlm_local\");" \
      'participant_ = DomainParticipantFactory::get_instance()->create_participant(
        std::atoi(std::getenv("NATLM_INTEROP_DOMAIN")), pqos);' "$f"
    cat >>"$fresh/CMakeLists.txt" <<EOF2
add_executable(${t}Default ${t}PubSubTypes.cxx ${t}Publisher.cxx ${t}SubscriberDefault.cxx ${t}PubSubMain.cxx)
target_link_libraries(${t}Default fastcdr fastrtps ${t}_lib)
EOF2
  fi
  # Only what changed is copied over: make rebuilds nothing when the IDL and the docs' lines did not.
  for f in "$fresh"/*; do
    cmp -s "$f" "$src/$(basename "$f")" || cp "$f" "$src/"
  done
  cmake -S "$src" -B "$bin" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >"$work/configure_$t.log"
  cmake --build "$bin" -j2 >"$work/build_$t.log" || { cat "$work/build_$t.log"; exit 1; }
  [ -x "$bin/$t" ] || { echo "no program built: $bin/$t"; exit 1; }
done
echo "stock programs built in $work/build"
