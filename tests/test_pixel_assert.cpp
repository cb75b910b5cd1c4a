// SPDX-License-Identifier: MIT
// The samplers' hot-path preconditions go through FREQMC_ASSERT: routed here to a
// handler that throws (and value() made potentially-throwing with FREQMC_NOEXCEPT), each
// out-of-range query is caught, and in-range ones are not.
#include <stdexcept>

struct assertion_failed : std::logic_error {
  using std::logic_error::logic_error;
};
#define FREQMC_ASSERT(condition) \
  ((condition) ? static_cast<void>(0) : throw assertion_failed(#condition))
#define FREQMC_NOEXCEPT

#include <catch2/catch.hpp>

#include <freqmc/samplers/halton_lattice.hpp>
#include <freqmc/samplers/pmj02.hpp>
#include <freqmc/samplers/sobol.hpp>
#include <freqmc/samplers/jittered.hpp>
#include <freqmc/samplers/poisson.hpp>

using namespace freqmc::samplers;

TEST_CASE("out-of-range queries reach FREQMC_ASSERT, in-range ones do not", "[assert]") {
  const Pixel p = Pixel::at(2, 3);
  CHECK_THROWS_AS(HaltonSampler().value(p, 0, 1024), assertion_failed);
  CHECK_NOTHROW(HaltonSampler().value(p, 0, 1023));
  CHECK_THROWS_AS(LatticeSampler().value(p, 0, 3600), assertion_failed);
  CHECK_NOTHROW(LatticeSampler().value(p, 0, 3599));
  CHECK_THROWS_AS(Pmj02Sampler(0, Decorrelation::scramble, 4).value(p, 16, 0), assertion_failed);
  CHECK_NOTHROW(Pmj02Sampler(0, Decorrelation::scramble, 4).value(p, 15, 0));
  CHECK_THROWS_AS(JitteredSampler(3).value(p, 9, 0), assertion_failed);
  CHECK_NOTHROW(JitteredSampler(3).value(p, 8, 7));
  const ZOrder<SobolSampler> z(SobolSampler(), 4);
  CHECK_THROWS_AS(z.value(p, 4, 0), assertion_failed);
  CHECK_NOTHROW(z.value(p, 3, 0));
  const BasicSobolSampler<freqmc::SobolRandomization::none> plain(0, Decorrelation::shared);
  CHECK_THROWS_AS(plain.value(p, 0, 1024), assertion_failed);
  CHECK_NOTHROW(plain.value(p, 0, 1023));
}

TEST_CASE("a block fill checks its buffer, its ranges and the sampler's preconditions", "[assert][fill]") {
  const Pixel p = Pixel::at(2, 3);
  double out[64];
  const auto block = SampleBlock::of_samples(0, 8).with_dimensions(0, 8);
  CHECK_NOTHROW(SobolSampler().fill(p, block, out, 64));
  CHECK_THROWS_AS(SobolSampler().fill(p, block, out, 63), assertion_failed);  // the buffer is short
  // Dimensions 2^32 − 2 … 2^32 + 5 would wrap; indices likewise.
  CHECK_THROWS_AS(SobolSampler().fill(p, SampleBlock::of_samples(0, 8).with_dimensions(0xFFFFFFFEu, 8), out, 64),
                  assertion_failed);
  CHECK_THROWS_AS(SobolSampler().fill(p, SampleBlock::of_samples(0xFFFFFFFCu, 8), out, 64), assertion_failed);
  CHECK_NOTHROW(SobolSampler().fill(p, SampleBlock::of_samples(0xFFFFFFF8u, 8), out, 64));
  // The sampler's own: Halton's 1024 dimensions, reached in a partial chunk and in a
  // whole one (whichever version of the fill runs), and PMJ02's 2^m samples.
  CHECK_NOTHROW(HaltonSampler().fill(p, SampleBlock::of_samples(0, 4).with_dimensions(1019, 5), out, 64));
  CHECK_THROWS_AS(HaltonSampler().fill(p, SampleBlock::of_samples(0, 4).with_dimensions(1020, 5), out, 64),
                  assertion_failed);
  CHECK_THROWS_AS(HaltonSampler().fill(p, SampleBlock::of_samples(0, 4).with_dimensions(1017, 8), out, 64),
                  assertion_failed);
  CHECK_THROWS_AS(Pmj02Sampler(0, Decorrelation::scramble, 4).fill(p, SampleBlock::of_samples(12, 5), out, 64),
                  assertion_failed);
  CHECK_NOTHROW(Pmj02Sampler(0, Decorrelation::scramble, 4).fill(p, SampleBlock::of_samples(12, 4), out, 64));
}
