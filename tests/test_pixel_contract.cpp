// SPDX-License-Identifier: MIT
// The PixelSampler contract and the bridge from a renderer's draws to the analyses:
// every sampler keeps the contract; a pixel's pattern is its value() calls, bit for
// bit; the pattern generators are the samplers' pixels under the one seeding
// function; a sampler written in another library's style plugs in with a few lines
// and is analysed; bad requests are refused.
#include <catch2/catch.hpp>

#include <freqmc/freqmc.hpp>
#include <freqmc/analysis/power.hpp>
#include <freqmc/samplers/bridge.hpp>
#include <freqmc/samplers/contract.hpp>
#include <freqmc/samplers/halton_lattice.hpp>
#include <freqmc/samplers/pmj02.hpp>
#include <freqmc/samplers/sobol.hpp>
#include <freqmc/samplers/jittered.hpp>
#include <freqmc/samplers/poisson.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "nets.hpp"

using namespace freqmc;
using namespace freqmc::samplers;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The values of `pattern` are value(pixel, i, dims[j]), every bit.
template <int Dim, class Sampler>
bool pattern_is_draws(const SamplingPattern<Dim>& pattern, const Sampler& s, Pixel p, const Dimensions<Dim>& dims,
                      std::uint32_t first = 0) {
  for (std::size_t i = 0; i < pattern.size(); ++i)
    for (int j = 0; j < Dim; ++j)
      if (!same_bits(pattern.point(i)(j), s.value(p, first + static_cast<std::uint32_t>(i), dims[static_cast<std::size_t>(j)])))
        return false;
  return true;
}

template <int Dim, class A, class B>
bool same_patterns(const A& a, const B& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int j = 0; j < Dim; ++j)
      if (!same_bits(a.point(i)(j), b.point(i)(j))) return false;
  return true;
}

// A sampler in another library's style: a per-pixel object with get1D/get2D calls that
// advance its own dimension counter (here independent uniforms from a 64-bit LCG
// hashed by SplitMix64's finalizer: written for the test, nothing of freqmc's).
class ForeignSampler {
 public:
  ForeignSampler(std::uint32_t px, std::uint32_t py, std::uint32_t sample) : state_(seed(px, py, sample)) {}
  float get1D() { return static_cast<float>(next() >> 40) * 0x1.0p-24f; }
  std::array<float, 2> get2D() { return {get1D(), get1D()}; }
  void skip(int n) {
    for (int k = 0; k < n; ++k) (void)next();
  }

 private:
  static std::uint64_t seed(std::uint32_t px, std::uint32_t py, std::uint32_t sample) {
    return (std::uint64_t{px} * 73856093u) ^ (std::uint64_t{py} * 19349663u) ^ (std::uint64_t{sample} * 83492791u);
  }
  std::uint64_t next() {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

// The adaptor: the few lines that make it a PixelSampler.
struct ForeignAdaptor {
  double value(Pixel p, std::uint32_t index, std::uint32_t dimension) const {
    ForeignSampler s(p.x(), p.y(), index);
    s.skip(static_cast<int>(dimension));
    return s.get1D();
  }
  int index_bits() const { return 32; }
  std::uint64_t samples_per_pixel() const { return std::uint64_t{1} << 32; }
  std::uint64_t dimensions() const { return 64; }
};

}  // namespace

TEST_CASE("every sampler keeps the PixelSampler contract, with a noexcept value()", "[contract]") {
  STATIC_REQUIRE(is_pixel_sampler_v<SobolSampler>);
  STATIC_REQUIRE(is_pixel_sampler_v<BasicSobolSampler<SobolRandomization::owen>>);
  STATIC_REQUIRE(is_pixel_sampler_v<BasicSobolSampler<SobolRandomization::none>>);
  STATIC_REQUIRE(is_pixel_sampler_v<Pmj02Sampler>);
  STATIC_REQUIRE(is_pixel_sampler_v<PoissonSampler>);
  STATIC_REQUIRE(is_pixel_sampler_v<JitteredSampler>);
  STATIC_REQUIRE(is_pixel_sampler_v<HaltonSampler>);
  STATIC_REQUIRE(is_pixel_sampler_v<LatticeSampler>);
  STATIC_REQUIRE(is_pixel_sampler_v<ZOrder<SobolSampler>>);
  STATIC_REQUIRE(is_pixel_sampler_v<ForeignAdaptor>);
  STATIC_REQUIRE_FALSE(is_pixel_sampler_v<ForeignSampler>);
  STATIC_REQUIRE_FALSE(is_pixel_sampler_v<patterns::Sobol<2>>);
  const Pixel p = Pixel::at(1, 2);
  STATIC_REQUIRE(noexcept(std::declval<const SobolSampler&>().value(p, 0, 0)));
  STATIC_REQUIRE(noexcept(std::declval<const Pmj02Sampler&>().value(p, 0, 0)));
  STATIC_REQUIRE(noexcept(std::declval<const HaltonSampler&>().value(p, 0, 0)));
  STATIC_REQUIRE(noexcept(std::declval<const LatticeSampler&>().value(p, 0, 0)));
  STATIC_REQUIRE(noexcept(std::declval<const JitteredSampler&>().value(p, 0, 0)));
  STATIC_REQUIRE(noexcept(std::declval<const PoissonSampler&>().value(p, 0, 0)));
  // What each says it holds.
  CHECK(SobolSampler().samples_per_pixel() == (std::uint64_t{1} << 32));
  CHECK(BasicSobolSampler<SobolRandomization::none>().dimensions() == 1024);
  CHECK(Pmj02Sampler(0, Decorrelation::scramble, 10).samples_per_pixel() == 1024);
  CHECK(Pmj02Sampler(0, Decorrelation::scramble, 10).index_bits() == 10);
  CHECK(JitteredSampler(5).samples_per_pixel() == 25);
  CHECK(JitteredSampler(5).index_bits() == 5);  // 16 < 25 ≤ 32
  CHECK(HaltonSampler().dimensions() == 1024);
  CHECK(LatticeSampler().dimensions() == 3600);
  const ZOrder<SobolSampler> z(SobolSampler(3), 16, 7);
  CHECK(z.samples_per_pixel() == 16);
  CHECK(z.index_bits() == 4);
  CHECK(z.dimensions() == SobolSampler().dimensions());
}

TEST_CASE("a pixel's pattern is the sampler's value() calls, bit for bit, any dimensions", "[bridge]") {
  const Pixel p = Pixel::at(17, 0xFFFFFFF0u);
  const Dimensions<3> dims{5, 2, 9};
  const auto check = [&](const auto& s, std::size_t N, std::uint32_t first) {
    CHECK(pattern_is_draws<3>(pixel_pattern<3>(s, p, N, dims, first), s, p, dims, first));
    CHECK(pattern_is_draws<2>(pixel_pattern<2>(s, p, N, 4u), s, p, consecutive_dimensions<2>(4)));
  };
  for (const auto d : {Decorrelation::shared, Decorrelation::scramble, Decorrelation::shift}) {
    INFO("decorrelation " << static_cast<int>(d));
    check(SobolSampler(7, d), 100, 3);
    check(BasicSobolSampler<SobolRandomization::owen>(7, d), 64, 0);
    check(Pmj02Sampler(7, d, 8), 200, 50);
    check(PoissonSampler(7, d), 100, 1000);
    check(JitteredSampler(6, 7, d), 30, 6);
    check(HaltonSampler(7, d), 100, 0);
    check(LatticeSampler(7, d), 100, 0);
  }
  check(ZOrder<SobolSampler>(SobolSampler(7), 64, 3), 60, 4);
  check(ForeignAdaptor{}, 50, 0);
  // Weights 1/N, as every pattern generator's.
  const auto pattern = pixel_pattern<2>(SobolSampler(7), p, 40);
  for (std::size_t i = 0; i < pattern.size(); ++i) CHECK(pattern.weight(i) == 1.0 / 40);
}

TEST_CASE("pattern generators are the samplers' pixels under the one seeding function", "[bridge]") {
  // Realization r of seed s is pixel key r of the sampler of seed s (scramble).
  for (const std::uint64_t r : {std::uint64_t{0}, std::uint64_t{5}, std::uint64_t{0xFFFFFFFFFFFFull} + 17}) {
    INFO("realization " << r);
    const Pixel p = Pixel::from_key(r);
    CHECK(same_patterns<2>(patterns::Sobol<2>{11}(300, r), pixel_pattern<2>(SobolSampler(11), p, 300)));
    CHECK(same_patterns<2>(patterns::Sobol<2>{11, SobolRandomization::owen}(300, r),
                           pixel_pattern<2>(BasicSobolSampler<SobolRandomization::owen>(11), p, 300)));
    CHECK(same_patterns<2>(patterns::Sobol<2>{11, SobolRandomization::digital_shift}(300, r),
                           pixel_pattern<2>(BasicSobolSampler<SobolRandomization::digital_shift>(11), p, 300)));
    CHECK(same_patterns<2>(patterns::Sobol<2>{11, SobolRandomization::none}(300, r),
                           pixel_pattern<2>(BasicSobolSampler<SobolRandomization::none>(11, Decorrelation::shared), p, 300)));
    for (const auto R : {HaltonRandomization::none, HaltonRandomization::permutation, HaltonRandomization::owen}) {
      const HaltonSampler halton(11, R == HaltonRandomization::none ? Decorrelation::shared : Decorrelation::scramble, R);
      CHECK(same_patterns<3>(patterns::Halton<3>{11, R, 4}(200, r), pixel_pattern<3>(halton, p, 200, 4u)));
    }
    CHECK(same_patterns<3>(patterns::LatticeSequence<3>{11, true, 2}(200, r), pixel_pattern<3>(LatticeSampler(11), p, 200, 2u)));
    CHECK(same_patterns<3>(patterns::Poisson<3>{11}(200, r), pixel_pattern<3>(PoissonSampler(11), p, 200)));
  }
  // The shuffle maps the first 2^m indices onto an aligned block of 2^m, so the
  // pattern's first 1024 points are still a (0, 10, 2)-net: one point in every
  // elementary interval 2^-a × 2^-(10−a).
  CHECK(nets::net_failure(patterns::Sobol<2>{3}(1024, 9), 0, 10) == "");
}

TEST_CASE("a sampler is a pattern generator of its pixels: analyses take it directly", "[bridge]") {
  // Independent samples: E P(k) = 1 at every k ≠ 0, for freqmc's sampler and for the
  // foreign one alike. Over R = 400 pixels the mean of P(k) (an exponential variable
  // of mean 1 and standard deviation 1 for independent points) has standard error
  // 1/√400 = 0.05: a band of 5 standard errors (α ≈ 6·10⁻⁷ per frequency, 10⁻⁴ over
  // the 168 frequencies) holds every k ≠ 0.
  const FrequencyGrid<2> grid(6);
  for (const auto& e : {expected_power(pixel_patterns<2>(PoissonSampler(5)), 64, grid, 0, 400),
                        expected_power(pixel_patterns<2>(ForeignAdaptor{}), 64, grid, 0, 400)}) {
    double worst = 0.0;
    for (std::size_t f = 0; f < grid.size(); ++f) {
      const Frequency<2> k = grid.frequency(f);
      if (k[0] == 0 && k[1] == 0) continue;
      worst = std::max(worst, std::abs(e.mean()[f] - 1.0));
    }
    CHECK(worst < 5 * 0.05);
  }
  // A Sobol' pixel integrates a band-limited polynomial to the aliasing at DC of its
  // own spectrum: the error computed from the draws and from the spectrum agree.
  const auto f = integrands::TrigonometricPolynomial<2>::random(3, 17, 0.5);
  const auto pattern = pixel_pattern<2>(SobolSampler(5), Pixel::at(3, 4), 64);
  const AliasingError a = aliasing_error(pattern, f, FrequencyGrid<2>(3));
  CHECK(a.value == Approx(integration_error(pattern, f)).margin(1e-14));
}

TEST_CASE("the bridge refuses what a sampler cannot give", "[bridge]") {
  const Pixel p = Pixel::at(0, 0);
  CHECK_THROWS_WITH(pixel_pattern<2>(SobolSampler(), p, 0), Catch::Contains("N > 0"));
  CHECK_THROWS_WITH(pixel_pattern<2>(JitteredSampler(4), p, 17), Catch::Contains("16 samples per pixel"));
  CHECK_THROWS_WITH(pixel_pattern<2>(JitteredSampler(4), p, 10, consecutive_dimensions<2>(), 7),
                    Catch::Contains("samples 7 … 16"));
  CHECK_THROWS_WITH(pixel_pattern<2>(HaltonSampler(), p, 10, 1023u), Catch::Contains("dimension 1024"));
  CHECK_THROWS_WITH(pixel_pattern<1>(LatticeSampler(), p, 10, Dimensions<1>{5000}), Catch::Contains("3600 dimensions"));
  CHECK_NOTHROW(pixel_pattern<2>(JitteredSampler(4), p, 16));
}
