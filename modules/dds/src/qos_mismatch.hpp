#pragma once
// Incompatible QoS between a natlm endpoint and a remote one (Fast DDS's on_offered_ /
// on_requested_incompatible_qos): printed once per topic, side and policy, with the policy's name,
// so that a peer that never matches says why. Private to modules/dds.
#include <mutex>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace natlm::dds {

/// DDS name of a Fast DDS QosPolicyId_t ("RELIABILITY" for 11, "DEADLINE" for 4, ...).
const char* qosPolicyName(int policy_id);

class QosMismatchLog {
 public:
  /// Called from Fast DDS's listener threads. `writer_side`: a local writer refused a remote reader
  /// (offered), else a local reader refused a remote writer (requested). Prints the first report of
  /// each (topic, side, policy) to stderr and keeps it.
  void report(const std::string& topic, bool writer_side, int policy_id);
  /// Every message printed so far.
  [[nodiscard]] std::vector<std::string> messages() const;

 private:
  mutable std::mutex mutex_;
  std::set<std::tuple<std::string, bool, int>> seen_;
  std::vector<std::string> messages_;
};

}  // namespace natlm::dds
