// SPDX-License-Identifier: MIT
// What a renderer that only draws samples builds: every header of sequences/ and
// samplers/ (the bridge to the analyses aside), compiled by ctest with -fno-exceptions,
// warnings as errors, and nothing but freqmc's include directory on the path (no
// Eigen). Runs too: each sampler's values lie in [0, 1), and a block fill gives them.
#include <freqmc/samplers/contract.hpp>
#include <freqmc/samplers/halton_lattice.hpp>
#include <freqmc/samplers/pixel.hpp>
#include <freqmc/samplers/pmj02.hpp>
#include <freqmc/samplers/sobol.hpp>
#include <freqmc/samplers/jittered.hpp>
#include <freqmc/samplers/poisson.hpp>
#include <freqmc/sequences/bits.hpp>
#include <freqmc/sequences/cell.hpp>
#include <freqmc/sequences/config.hpp>
#include <freqmc/sequences/cpu_dispatch.hpp>
#include <freqmc/sequences/halton.hpp>
#include <freqmc/sequences/hash.hpp>
#include <freqmc/sequences/lattice.hpp>
#include <freqmc/sequences/permutation.hpp>
#include <freqmc/sequences/philox.hpp>
#include <freqmc/sequences/pmj.hpp>
#include <freqmc/sequences/scramble.hpp>
#include <freqmc/sequences/seeding.hpp>
#include <freqmc/sequences/sobol.hpp>

#include <cstdint>
#include <cstdio>

#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#error "this file is meant to be built with -fno-exceptions"
#endif
#if __has_include(<Eigen/Core>)
#error "Eigen is on the include path: the test must show the samplers do without it"
#endif

namespace {

template <class Sampler>
int out_of_range(const Sampler& s, const char* name) {
  static_assert(freqmc::samplers::is_pixel_sampler_v<Sampler>, "a freqmc sampler keeps the contract");
  int bad = 0;
  for (std::uint32_t y = 0; y < 4; ++y)
    for (std::uint32_t i = 0; i < 16; ++i)
      for (std::uint32_t d = 0; d < 8; ++d) {
        const double v = s.value(freqmc::samplers::Pixel::at(y * 3, y), i, d);
        if (!(v >= 0.0 && v < 1.0)) ++bad;
      }
  if (bad != 0) std::printf("%s: %d values outside [0, 1)\n", name, bad);
  // A block fill (its AVX2 version, where the build has one and the CPU runs it) gives
  // value()'s values.
  double block[16 * 11];
  const auto b = freqmc::samplers::SampleBlock::of_samples(0, 16).with_dimensions(2, 11);
  s.fill(freqmc::samplers::Pixel::at(5, 6), b, block, b.size());
  int differ = 0;
  for (std::uint32_t i = 0; i < 16; ++i)
    for (std::uint32_t d = 0; d < 11; ++d)
      if (block[i * 11 + d] != s.value(freqmc::samplers::Pixel::at(5, 6), i, 2 + d)) ++differ;
  if (differ != 0) std::printf("%s: %d filled values differ from value()\n", name, differ);
  return bad + differ;
}

}  // namespace

int main() {
  using namespace freqmc::samplers;
  int bad = out_of_range(SobolSampler(1), "SobolSampler") + out_of_range(Pmj02Sampler(1, Decorrelation::scramble, 8), "Pmj02Sampler") +
            out_of_range(HaltonSampler(1), "HaltonSampler") + out_of_range(LatticeSampler(1), "LatticeSampler") +
            out_of_range(JitteredSampler(4, 1), "JitteredSampler") + out_of_range(PoissonSampler(1), "PoissonSampler") +
            out_of_range(ZOrder<SobolSampler>(SobolSampler(1), 16), "ZOrder");
  std::printf("%s\n", bad == 0 ? "every value in [0, 1), and filled as value() gives it" : "values out of range or filled wrong");
  return bad == 0 ? 0 : 1;
}
