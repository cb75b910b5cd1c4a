// SPDX-License-Identifier: MIT
// libFuzzer target of the PFM reader (clang: -fsanitize=fuzzer,address,undefined;
// tests/fuzz/README.md): every input is refused with freqmc::invalid_argument or read
// as an image that writes and reads back to the same bits; anything else aborts.
#include "pfm_reader.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::pfm(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
