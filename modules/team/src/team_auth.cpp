// Team channel authentication (team_auth.hpp).
#include "natlm/team/team_auth.hpp"

#include <sodium.h>

#include <chrono>
#include <cstring>
#include <stdexcept>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"

namespace natlm::team {
namespace {

void initSodium() {
  static const int ok = sodium_init();  // (thread-safe, idempotent; 1 when already initialised)
  if (ok < 0) throw std::runtime_error("team auth: libsodium cannot be initialised");
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::uint64_t get64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

void put64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu);
}

}  // namespace

TeamKey demoTeamKey() {
  initSodium();
  static const char kText[] = "natlm demo team key";
  TeamKey k;
  crypto_generichash(k.bytes.data(), k.bytes.size(), reinterpret_cast<const unsigned char*>(kText),
                     sizeof kText - 1, nullptr, 0);
  return k;
}

TeamKey teamKeyFromText(const std::string& text, const std::string& where) {
  if (text == "demo") return demoTeamKey();
  if (text.size() != 2 * kTeamKeyBytes)
    throw ConfigError(where + ": a team key is 64 hex digits (32 bytes) or \"demo\", got " +
                      std::to_string(text.size()) + " characters");
  TeamKey k;
  for (std::size_t i = 0; i < kTeamKeyBytes; ++i) {
    const int hi = hexDigit(text[2 * i]), lo = hexDigit(text[2 * i + 1]);
    if (hi < 0 || lo < 0) throw ConfigError(where + ": a team key is 64 hex digits (0-9, a-f)");
    k.bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return k;
}

TeamKey loadTeamKey(const Config& c) { return teamKeyFromText(c.string("key"), c.origin() + ": key"); }

void teamTag(const TeamKey& key, TeamMessageKind kind, std::span<const std::uint8_t> bytes,
             std::span<std::uint8_t, kTeamTagBytes> tag) {
  crypto_generichash_state st;
  crypto_generichash_init(&st, key.bytes.data(), key.bytes.size(), kTeamTagBytes);
  const auto k = static_cast<unsigned char>(kind);
  crypto_generichash_update(&st, &k, 1);
  crypto_generichash_update(&st, bytes.data(), bytes.size());
  crypto_generichash_final(&st, tag.data(), kTeamTagBytes);
}

TeamAuthenticator::TeamAuthenticator(const TeamKey& key, std::uint8_t team) : key_(key), team_(team) {
  initSodium();
}

std::size_t TeamAuthenticator::seal(TeamMessageKind kind, std::span<std::uint8_t> buf, std::size_t len) {
  if (len < 3 || len + kTeamAuthBytes > buf.size()) return 0;
  const auto now_us = static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                                     std::chrono::system_clock::now().time_since_epoch())
                                                     .count());
  std::uint64_t counter = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    counter = now_us > last_sent_ ? now_us : last_sent_ + 1;
    last_sent_ = counter;
    ++stats_.sealed;
  }
  put64(buf.data() + len, counter);
  teamTag(key_, kind, buf.first(len + kTeamCounterBytes),
          std::span<std::uint8_t, kTeamTagBytes>(buf.data() + len + kTeamCounterBytes, kTeamTagBytes));
  return len + kTeamAuthBytes;
}

const char* TeamAuthenticator::open(TeamMessageKind kind, std::span<const std::uint8_t> message,
                                    std::size_t& payload_len) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (message.size() < 3 + kTeamAuthBytes) {
    ++stats_.malformed;
    return "malformed";
  }
  if (message[1] != team_) {  // (checked first: another team's key would only say "forged")
    ++stats_.foreign_team;
    return "foreign team";
  }
  const std::size_t len = message.size() - kTeamAuthBytes;
  std::array<std::uint8_t, kTeamTagBytes> tag{};
  teamTag(key_, kind, message.first(len + kTeamCounterBytes), tag);
  if (sodium_memcmp(tag.data(), message.data() + len + kTeamCounterBytes, kTeamTagBytes) != 0) {
    ++stats_.forged;
    return "forged";
  }
  const std::uint64_t counter = get64(message.data() + len);
  std::uint64_t& last = last_accepted_[static_cast<std::size_t>(kind) & 3u][message[2]];
  if (counter <= last) {
    ++stats_.replayed;
    return "replayed";
  }
  last = counter;
  ++stats_.accepted;
  payload_len = len;
  return nullptr;
}

TeamAuthStats TeamAuthenticator::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace natlm::team
