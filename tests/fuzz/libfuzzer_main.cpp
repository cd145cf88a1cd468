// libFuzzer entry (built only with clang and -DNATLM_FUZZ=ON): NATLM_FUZZ_TARGET picks the target.
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return natlm::fuzz::NATLM_FUZZ_TARGET(data, size);
}
