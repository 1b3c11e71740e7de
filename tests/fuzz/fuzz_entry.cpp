// libFuzzer's entry point for one target, SHADEPROOF_FUZZ_TARGET (fuzz_targets.hpp), chosen
// when this file is compiled for that target's executable.
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return shadeproof::fuzz::SHADEPROOF_FUZZ_TARGET(data, size);
}
