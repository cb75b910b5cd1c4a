// SPDX-License-Identifier: MIT
// One input of the PFM reader under fuzzing (the seeded mutation loop of
// test_fuzz_readers and the libFuzzer target fuzz_pfm): the reader either refuses it with
// freqmc::invalid_argument, or returns an image that the writer accepts and that reads
// back to the same bits. Anything else escapes as an exception other than
// freqmc::invalid_argument (std::logic_error for a mismatch).
#pragma once

#include <freqmc/image/float_image.hpp>

#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fuzz {

enum class PfmOutcome { loaded, refused };

inline PfmOutcome pfm(const std::string& bytes) {
  freqmc::FloatImage image;
  try {
    std::istringstream in(bytes);
    image = freqmc::read_pfm(in, "the fuzzed input");
  } catch (const freqmc::invalid_argument&) {
    return PfmOutcome::refused;
  }
  std::ostringstream out;
  freqmc::write_pfm(out, image);  // an image read is one the writer accepts
  std::istringstream again(out.str());
  const freqmc::FloatImage back = freqmc::read_pfm(again, "the round trip");
  if (back.width != image.width || back.height != image.height || back.channels != image.channels ||
      back.data.size() != image.data.size() ||
      (!image.data.empty() && std::memcmp(back.data.data(), image.data.data(), image.data.size() * sizeof(float)) != 0))
    throw std::logic_error("a PFM image read does not read back to the same bits");
  return PfmOutcome::loaded;
}

}  // namespace fuzz
