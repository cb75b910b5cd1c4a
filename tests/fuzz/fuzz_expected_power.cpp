// SPDX-License-Identifier: MIT
// libFuzzer target of ExpectedPower::load (clang: -fsanitize=fuzzer,address,undefined;
// tests/fuzz/README.md): every input, as a 1-, 2- and 3-D shard, from a seekable stream
// and from a pipe, is refused with freqmc::invalid_argument or loaded as a shard that
// saves and loads back to the same bits; anything else aborts.
#include "expected_power_reader.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::expected_power(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
