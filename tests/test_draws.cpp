// SPDX-License-Identifier: MIT
// The draws a renderer makes besides value() (samplers/draws.hpp): pairs, floats that
// are never 1, 32-bit integers, blocks of samples — on every sampler, bit for bit what
// value() gives.
#include <catch2/catch.hpp>

#include <freqmc/samplers/halton_lattice.hpp>
#include <freqmc/samplers/pixel.hpp>
#include <freqmc/samplers/pmj02.hpp>
#include <freqmc/samplers/sobol.hpp>
#include <freqmc/samplers/jittered.hpp>
#include <freqmc/samplers/poisson.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

using namespace freqmc;
using namespace freqmc::samplers;

namespace {

std::uint64_t bits_of(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Every draw of `s` against value() over pixels, indices below `count` and four pairs.
template <class Sampler>
void check_draws(const Sampler& s, std::uint32_t count) {
  const Pixel pixels[] = {Pixel::at(0, 0), Pixel::at(3, 1), Pixel::at(4095, 2160), Pixel::from_key(~0ull)};
  for (const Pixel p : pixels)
    for (std::uint32_t i = 0; i < count; i += 1 + i / 7)
      for (std::uint32_t k = 0; k < 4; ++k) {
        const double x = s.value(p, i, 2 * k), y = s.value(p, i, 2 * k + 1);
        const Point2<double> q = s.pair(p, i, k);
        // The pair is the two values, to the bit.
        REQUIRE(bits_of(q.x) == bits_of(x));
        REQUIRE(bits_of(q.y) == bits_of(y));
        // 32 bits: ⌊x·2^32⌋ (the top 32 binary digits, computed here from the double).
        REQUIRE(s.value_bits(p, i, 2 * k) == static_cast<std::uint32_t>(std::ldexp(x, 32)));
        // A float: the nearest, or the largest below 1 where the nearest is 1.
        const float f = s.value_float(p, i, 2 * k);
        REQUIRE(f < 1.0f);
        REQUIRE((f == static_cast<float>(x) || (static_cast<float>(x) == 1.0f && f == std::nextafter(1.0f, 0.0f))));
        const Point2<float> qf = s.pair_float(p, i, k);
        REQUIRE(qf.x == f);
        REQUIRE(qf.y == s.value_float(p, i, 2 * k + 1));
      }
}

}  // namespace

TEST_CASE("a pair draw is the two values of its dimensions, bit for bit, on every sampler", "[samplers][draws]") {
  for (const auto d : {Decorrelation::scramble, Decorrelation::shared, Decorrelation::shift}) {
    check_draws(SobolSampler(5, d), 300);
    check_draws(BasicSobolSampler<SobolRandomization::owen>(5, d), 40);
    check_draws(BasicSobolSampler<SobolRandomization::digital_shift>(5, d), 300);
    check_draws(Pmj02Sampler(5, d, 10), 1024);
    check_draws(HaltonSampler(5, d), 300);
    check_draws(LatticeSampler(5, d), 300);
    check_draws(JitteredSampler(9, 5, d), 81);
    check_draws(PoissonSampler(5, d), 300);
  }
  check_draws(BasicSobolSampler<SobolRandomization::none>(), 300);
  check_draws(ZOrder<SobolSampler>(SobolSampler(5), 16, 3), 16);
  check_draws(ZOrder<Pmj02Sampler>(Pmj02Sampler(5, Decorrelation::scramble, 12), 16, 3), 16);
}

TEST_CASE("a float draw is never 1, where a plain float(value) is", "[samplers][draws][hard]") {
  // Sobol' dimension 0 is the van der Corput sequence: index 2^32 − 1 is 1 − 2^-32,
  // which rounds to 1.0f.
  const BasicSobolSampler<SobolRandomization::none> plain;
  const double x = plain.value(Pixel{}, 0xFFFFFFFFu, 0);
  REQUIRE(x == 1.0 - std::ldexp(1.0, -32));
  REQUIRE(static_cast<float>(x) == 1.0f);  // what the draw must not do
  CHECK(plain.value_float(Pixel{}, 0xFFFFFFFFu, 0) == std::nextafter(1.0f, 0.0f));
  CHECK(plain.pair_float(Pixel{}, 0xFFFFFFFFu, 0).x == std::nextafter(1.0f, 0.0f));
  CHECK(plain.value_bits(Pixel{}, 0xFFFFFFFFu, 0) == 0xFFFFFFFFu);
  // The edges of the rounding: 1 − 2^-25 is the tie between 1 − 2^-24 and 1 (to even:
  // 1), 1 − 2^-24 a float, and the largest double below 1 rounds to 1 too.
  CHECK(detail::float_below_one(1.0 - std::ldexp(1.0, -25)) == std::nextafter(1.0f, 0.0f));
  CHECK(detail::float_below_one(1.0 - std::ldexp(1.0, -24)) == 1.0f - std::ldexp(1.0f, -24));
  CHECK(detail::float_below_one(std::nextafter(1.0, 0.0)) == std::nextafter(1.0f, 0.0f));
  CHECK(detail::float_below_one(0.0) == 0.0f);
  CHECK(detail::float_below_one(std::ldexp(1.0, -60)) == std::ldexp(1.0f, -60));
}

TEST_CASE("53-bit fractions convert to doubles exactly", "[samplers][draws][hard]") {
  // The conversion builds 1 + m·2^-52 from bits: held to the integer conversion on the
  // extremes of both parts and on a sweep of mixed ones.
  const std::uint32_t digits[] = {0u, 1u, 0x80000000u, 0xFFFFFFFFu, 0x12345678u, 0x7FFFFFFFu};
  const std::uint32_t lows[] = {0u, 1u, 0x100000u, 0x1FFFFFu, 0x0ABCDEu, 0x1FFFFEu};
  for (const std::uint32_t d : digits)
    for (const std::uint32_t l : lows) {
      const double exact = std::ldexp(static_cast<double>((std::uint64_t{d} << 21) | l), -53);
      CHECK(bits_of(detail::fraction_from_bits(d, l)) == bits_of(exact));
    }
  std::uint64_t z = 1;
  for (int n = 0; n < 100000; ++n) {
    z = detail::mix64(z + 0x9E3779B97F4A7C15ull);
    const auto d = static_cast<std::uint32_t>(z >> 32), l = static_cast<std::uint32_t>(z) & 0x1FFFFFu;
    REQUIRE(bits_of(detail::fraction_from_bits(d, l)) == bits_of(std::ldexp(static_cast<double>((std::uint64_t{d} << 21) | l), -53)));
  }
  // Bits above the 21 of `low` are ignored.
  CHECK(detail::fraction_from_bits(7u, 0xFFE00000u) == detail::fraction_from_bits(7u, 0u));
}

namespace {

// A block written by `write` against value() (value_float()) sample by sample, and the
// buffer's slots past the block left as they were (a sentinel NaN).
template <class T, class Sampler, class Write>
void check_block(const Sampler& s, Pixel p, SampleBlock block, const Write& write) {
  constexpr std::size_t kSentinels = 9;
  std::vector<T> out(block.size() + kSentinels, std::numeric_limits<T>::quiet_NaN());
  write(s, p, block, out.data());
  for (std::uint32_t i = 0; i < block.samples; ++i)
    for (std::uint32_t d = 0; d < block.dimensions; ++d) {
      const std::uint32_t index = block.first_index + i, dimension = block.first_dimension + d;
      const T got = out[std::size_t{i} * block.dimensions + d];
      if constexpr (std::is_same<T, double>::value)
        REQUIRE(bits_of(got) == bits_of(s.value(p, index, dimension)));
      else
        REQUIRE(got == s.value_float(p, index, dimension));  // neither is NaN
    }
  for (std::size_t k = block.size(); k < out.size(); ++k) REQUIRE(std::isnan(out[k]));
}

// Every way a block is written — fill(), and both of its versions where this build
// has two and the CPU runs the second — on blocks of whole and partial chunks of 8
// dimensions, at offsets, of one dimension and of none.
// The blocks reach the sampler's last sample and dimension, or 2^16 and 2^20 for the
// samplers that have any.
template <class Sampler>
void check_fill(const Sampler& s) {
  const auto samples_per_pixel = static_cast<std::uint32_t>(std::min<std::uint64_t>(s.samples_per_pixel(), 1u << 16));
  const auto dimensions = static_cast<std::uint32_t>(std::min<std::uint64_t>(s.dimensions(), 1u << 20));
  const std::uint32_t n = samples_per_pixel < 21 ? samples_per_pixel : 21;
  const SampleBlock blocks[] = {
      SampleBlock::of_samples(0, n).with_dimensions(0, 8),
      SampleBlock::of_samples(samples_per_pixel - n, n).with_dimensions(3, 13),
      SampleBlock::of_samples(1, n - 1).with_dimensions(dimensions - 5, 5),
      SampleBlock::of_samples(0, n).with_dimensions(dimensions - 24, 24),
      SampleBlock::of_samples(n / 2, 1),
      SampleBlock::of_samples(0, n).with_dimensions(0, 0),
      SampleBlock::of_samples(0, 0).with_dimensions(0, 8),
  };
  const Pixel pixels[] = {Pixel::at(0, 0), Pixel::at(4095, 2160), Pixel::from_key(~0ull)};
  for (const Pixel p : pixels)
    for (const SampleBlock& b : blocks) {
      auto public_fill = [](const Sampler& t, Pixel q, SampleBlock c, auto* out) { t.fill(q, c, out, c.size()); };
      auto baseline = [](const Sampler& t, Pixel q, SampleBlock c, auto* out) { detail::fill_baseline(t, q, c, out); };
      check_block<double>(s, p, b, public_fill);
      check_block<float>(s, p, b, public_fill);
      check_block<double>(s, p, b, baseline);
      check_block<float>(s, p, b, baseline);
#if FREQMC_CPU_DISPATCH
      if (detail::cpu_runs_avx2()) {
        auto avx2 = [](const Sampler& t, Pixel q, SampleBlock c, auto* out) { detail::fill_avx2(t, q, c, out); };
        check_block<double>(s, p, b, avx2);
        check_block<float>(s, p, b, avx2);
      }
#endif
    }
}

}  // namespace

TEST_CASE("a block fill is value() (value_float()) of each sample and dimension, bit for bit, on every sampler",
          "[samplers][draws][fill]") {
  for (const auto d : {Decorrelation::scramble, Decorrelation::shared, Decorrelation::shift}) {
    check_fill(SobolSampler(5, d));
    check_fill(BasicSobolSampler<SobolRandomization::owen>(5, d));
    check_fill(BasicSobolSampler<SobolRandomization::digital_shift>(5, d));
    check_fill(Pmj02Sampler(5, d, 10));
    check_fill(HaltonSampler(5, d));
    check_fill(LatticeSampler(5, d));
    check_fill(JitteredSampler(9, 5, d));
    check_fill(PoissonSampler(5, d));
  }
  check_fill(BasicSobolSampler<SobolRandomization::none>());
  check_fill(ZOrder<SobolSampler>(SobolSampler(5), 16, 3));
  check_fill(ZOrder<Pmj02Sampler>(Pmj02Sampler(5, Decorrelation::scramble, 12), 16, 3));
}

TEST_CASE("a block's first samples and dimensions are its own, whatever block they are drawn in",
          "[samplers][draws][fill]") {
  // The chunking of dimensions by 8 is the fill's and not the values': a block of 13
  // dimensions from 3 holds, in its first 5, the block of 5 from 3.
  const SobolSampler s(11);
  const Pixel p = Pixel::at(7, 9);
  std::vector<double> wide(16 * 13), narrow(16 * 5);
  s.fill(p, SampleBlock::of_samples(4, 16).with_dimensions(3, 13), wide.data(), wide.size());
  s.fill(p, SampleBlock::of_samples(4, 16).with_dimensions(3, 5), narrow.data(), narrow.size());
  for (std::size_t i = 0; i < 16; ++i)
    for (std::size_t d = 0; d < 5; ++d) REQUIRE(bits_of(wide[i * 13 + d]) == bits_of(narrow[i * 5 + d]));
}

#if FREQMC_CPU_DISPATCH && defined(__linux__)
TEST_CASE("the fill's CPU check says what the kernel says of the CPU", "[samplers][draws][fill]") {
  // Linux lists a CPU's AVX2 among its flags only where the kernel also saves the
  // 256-bit registers: the same question __builtin_cpu_supports answers.
  std::ifstream cpuinfo("/proc/cpuinfo");
  REQUIRE(cpuinfo.good());
  std::string line;
  bool found = false, listed = false;
  while (std::getline(cpuinfo, line))
    if (line.rfind("flags", 0) == 0) {
      std::istringstream words(line.substr(line.find(':') + 1));
      for (std::string w; words >> w;) listed = listed || w == "avx2";
      found = true;
      break;
    }
  REQUIRE(found);
  CHECK(detail::cpu_runs_avx2() == listed);
}
#endif
