// expect: ZOrder needs a base-2 sampler whose aligned power-of-two blocks of samples are nets
// SPDX-License-Identifier: MIT
// Z-order splits a base-2 sequence's index bits between pixels: a sampler whose aligned
// power-of-two blocks are not nets (Halton's bases are not all 2) is refused at
// compile time.
#include <freqmc/samplers/halton_lattice.hpp>

int main() {
  const freqmc::samplers::ZOrder<freqmc::samplers::HaltonSampler> z(freqmc::samplers::HaltonSampler{}, 4);
  return static_cast<int>(z.value(freqmc::samplers::Pixel::at(0, 0), 0, 0) * 2);
}
