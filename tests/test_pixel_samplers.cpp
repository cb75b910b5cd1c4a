// SPDX-License-Identifier: MIT
// The per-pixel query API: structure of every pixel's samples, determinism, pixel keys
// that do not wrap, decorrelation across pixels (measured), unbiasedness, spectra.
#include <catch2/catch.hpp>

#include <freqmc/freqmc.hpp>
#include <freqmc/core/statistics.hpp>
#include <freqmc/samplers/halton_lattice.hpp>
#include <freqmc/samplers/pixel.hpp>
#include <freqmc/samplers/pmj02.hpp>
#include <freqmc/samplers/sobol.hpp>
#include <freqmc/samplers/jittered.hpp>
#include <freqmc/samplers/poisson.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <set>
#include <thread>
#include <type_traits>
#include <vector>

#include "nets.hpp"

using namespace freqmc;
using namespace freqmc::samplers;

namespace {

// The 2-D pattern of samples first … first + count − 1 of a pixel, dimensions (d, d + 1).
template <class Sampler>
SamplingPattern<2> pixel_pattern(const Sampler& s, Pixel p, std::uint32_t first, std::uint32_t count, std::uint32_t d) {
  PointMatrix<2> x(2, count);
  for (std::uint32_t i = 0; i < count; ++i) {
    x(0, i) = s.value(p, first + i, d);
    x(1, i) = s.value(p, first + i, d + 1);
  }
  return SamplingPattern<2>(std::move(x));
}

// The Pearson correlation of the estimation errors of horizontally neighbouring pixels
// of a 64 × 64 image, spp samples each, for f on dimensions (0, 1).
template <class Sampler, class F>
double neighbour_correlation(const Sampler& s, const F& f, std::uint32_t spp, RunningMoments* errors = nullptr) {
  std::vector<double> e(64 * 64);
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x)
      e[y * 64 + x] = integration_error(pixel_pattern(s, Pixel::at(x, y), 0, spp, 0), f);
  double mean = 0;
  for (double v : e) mean += v / static_cast<double>(e.size());
  double sxy = 0, sxx = 0;
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) {
      const double a = e[y * 64 + x] - mean;
      sxx += a * a;
      if (x + 1 < 64) sxy += a * (e[y * 64 + x + 1] - mean);
      if (errors) errors->add(e[y * 64 + x]);
    }
  if (sxx == 0) return 1.0;  // every pixel the same error: the limit of full correlation
  return sxy / sxx * (64.0 * 64.0) / (64.0 * 63.0);
}

}  // namespace

TEST_CASE("samplers are small trivially copyable objects", "[samplers]") {
  STATIC_REQUIRE(std::is_trivially_copyable_v<SobolSampler>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<SobolSampler::PixelSequence>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<PoissonSampler>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<JitteredSampler>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<ZOrder<SobolSampler>>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<Pmj02Sampler>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<HaltonSampler>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<LatticeSampler>);
  // The seed, its hash (the sampler key, so a query hashes only the pixel), the
  // decorrelation and a setting or a table pointer: half a cache line at most.
  STATIC_REQUIRE(sizeof(Pmj02Sampler) <= 32);
  STATIC_REQUIRE(sizeof(SobolSampler) <= 24);
  STATIC_REQUIRE(sizeof(ZOrder<SobolSampler>) <= 40);
  STATIC_REQUIRE(sizeof(JitteredSampler) <= 32);
}

TEST_CASE("every pair of a Sobol pixel is a (0 2)-sequence: its aligned blocks are nets", "[samplers][sobol][structure]") {
  for (const Decorrelation d : {Decorrelation::shared, Decorrelation::scramble})
    for (const Pixel p : {Pixel::at(0, 0), Pixel::at(1, 0), Pixel::at(1u << 31, 7), Pixel::from_key(~0ull)})
      for (std::uint32_t pair = 0; pair < 4; ++pair)
        for (int m : {1, 4, 7, 10}) {
          const SobolSampler s(3, d);
          for (std::uint32_t block = 0; block < 3; ++block) {
            INFO("decorrelation " << static_cast<int>(d) << ", pixel " << p.key << ", pair " << pair << ", m " << m
                                  << ", block " << block);
            CHECK(nets::is_net(pixel_pattern(s, p, block << m, 1u << m, 2 * pair)));
          }
        }
  // PMJ02 through its shared table, shuffled and scrambled per pixel and pair.
  for (const Decorrelation d : {Decorrelation::shared, Decorrelation::scramble})
    for (std::uint32_t pair = 0; pair < 3; ++pair)
      for (int m : {2, 5, 8}) {
        const Pmj02Sampler s(3, d, 10);
        for (std::uint32_t block = 0; block < 3; ++block) {
          INFO("PMJ02, decorrelation " << static_cast<int>(d) << ", pair " << pair << ", m " << m << ", block " << block);
          CHECK(nets::is_net(pixel_pattern(s, Pixel::at(6, 1), block << m, 1u << m, 2 * pair)));
        }
      }
  // The exact Owen scramble and the digital shift keep it as well.
  CHECK(nets::is_net(pixel_pattern(BasicSobolSampler<patterns::SobolRandomization::owen>(5), Pixel::at(3, 4), 256, 256, 2)));
  CHECK(nets::is_net(pixel_pattern(BasicSobolSampler<patterns::SobolRandomization::digital_shift>(5), Pixel::at(3, 4), 0, 512, 4)));
  // Without randomization the sampler is the plain sequence (dimensions 2 and 3 are not
  // a (0, 2)-sequence: the check can fail).
  const BasicSobolSampler<patterns::SobolRandomization::none> plain;
  CHECK(plain.value(Pixel::at(9, 9), 1000, 1023) == std::ldexp(static_cast<double>(0x1E400000u), -32));
  bool all_nets = true;
  for (int m = 1; m <= 10; ++m) all_nets = all_nets && nets::is_net(pixel_pattern(plain, Pixel{}, 0, 1u << m, 2));
  CHECK_FALSE(all_nets);
}

TEST_CASE("z-order pixels of a quadtree node together hold one net", "[samplers][z-order][structure]") {
  const ZOrder<SobolSampler> z(SobolSampler(8, Decorrelation::scramble), 16, 99);
  for (std::uint32_t side : {2u, 4u, 8u})
    for (const auto& corner : {std::pair<std::uint32_t, std::uint32_t>{0, 0}, {8, 16}, {1u << 20, 3u << 20}}) {
      PointMatrix<2> x(2, side * side * 16);
      Eigen::Index k = 0;
      for (std::uint32_t dy = 0; dy < side; ++dy)
        for (std::uint32_t dx = 0; dx < side; ++dx)
          for (std::uint32_t i = 0; i < 16; ++i, ++k) {
            const Pixel p = Pixel::at(corner.first + dx, corner.second + dy);
            x(0, k) = z.value(p, i, 0);
            x(1, k) = z.value(p, i, 1);
          }
      INFO("side " << side << ", corner " << corner.first << ", " << corner.second);
      CHECK(nets::is_net(SamplingPattern<2>(std::move(x))));
    }
  // The same over PMJ02's table of 2^12 samples: tiles of 2^8 pixels.
  const ZOrder<Pmj02Sampler> zp(Pmj02Sampler(8, Decorrelation::scramble, 12), 16, 99);
  PointMatrix<2> xp(2, 4 * 4 * 16);
  Eigen::Index kp = 0;
  for (std::uint32_t dy = 0; dy < 4; ++dy)
    for (std::uint32_t dx = 0; dx < 4; ++dx)
      for (std::uint32_t i = 0; i < 16; ++i, ++kp) {
        xp(0, kp) = zp.value(Pixel::at(12 + dx, 4 + dy), i, 2);
        xp(1, kp) = zp.value(Pixel::at(12 + dx, 4 + dy), i, 3);
      }
  CHECK(nets::is_net(SamplingPattern<2>(std::move(xp))));
  // Each pixel's own 16 samples are a net too, and pixels in different tiles (2^28
  // pixels apart along the curve) do not share samples.
  CHECK(nets::is_net(pixel_pattern(z, Pixel::at(5, 6), 0, 16, 2)));
  CHECK(z.value(Pixel::at(5, 6), 3, 0) != z.value(Pixel::at(5 + (1u << 14), 6), 3, 0));
  CHECK(z.value(Pixel::at(5, 6), 3, 0) != z.value(Pixel::at(5, 6 + (1u << 14)), 3, 0));
}

TEST_CASE("Halton pixels stratify in their bases and lattice pixels are shifted lattices", "[samplers][structure]") {
  // Halton, pair (0, 1) in bases (2, 3): the first 2^a·3^b samples of a pixel hold one
  // sample per box 2^-a × 3^-b, under every randomization and decorrelation but shift.
  for (const auto r : {HaltonSampler::Randomization::owen, HaltonSampler::Randomization::permutation})
    for (const Decorrelation d : {Decorrelation::shared, Decorrelation::scramble}) {
      const HaltonSampler s(5, d, r);
      for (int a = 0; a <= 4; ++a)
        for (int b = 0; b <= 3; ++b) {
          const int nx = 1 << a, ny = static_cast<int>(std::pow(3, b));
          std::set<std::pair<int, int>> boxes;
          for (int i = 0; i < nx * ny; ++i)
            boxes.emplace(static_cast<int>(s.value(Pixel::at(4, 4), static_cast<std::uint32_t>(i), 0) * nx),
                          static_cast<int>(s.value(Pixel::at(4, 4), static_cast<std::uint32_t>(i), 1) * ny));
          INFO("randomization " << static_cast<int>(r) << ", decorrelation " << static_cast<int>(d) << ", a " << a << ", b " << b);
          CHECK(boxes.size() == static_cast<std::size_t>(nx * ny));
        }
    }
  // Lattice: the first 64 samples of a pixel, minus sample 0, are closed under addition
  // mod 1 (a lattice), within the rounding of three 53-bit values (4·2^-53).
  for (const Decorrelation d : {Decorrelation::shared, Decorrelation::scramble, Decorrelation::shift}) {
    const LatticeSampler s(5, d);
    const Pixel p = Pixel::at(8, 1);
    auto offset = [&](std::uint32_t i, std::uint32_t dim) {
      const double v = s.value(p, i, dim) - s.value(p, 0, dim);
      return v < 0 ? v + 1 : v;
    };
    int closed = 0;
    for (std::uint32_t i = 0; i < 64; ++i)
      for (std::uint32_t j = 0; j < 64; ++j) {
        bool found = false;
        for (std::uint32_t k = 0; k < 64 && !found; ++k) {
          bool all = true;
          for (std::uint32_t dim = 0; dim < 2; ++dim) {
            double e = std::fmod(offset(i, dim) + offset(j, dim) - offset(k, dim) + 2.0, 1.0);
            e = std::min(e, 1 - e);
            all = all && e < 4 * 0x1.0p-53;
          }
          found = all;
        }
        closed += found;
      }
    INFO("decorrelation " << static_cast<int>(d));
    CHECK(closed == 64 * 64);
  }
}

TEST_CASE("values depend on nothing but pixel index and dimension", "[samplers][determinism]") {
  const SobolSampler sobol(21);
  const JitteredSampler strata(8, 21);
  const PoissonSampler independent(21);
  const ZOrder<SobolSampler> z(sobol, 64);
  const Pmj02Sampler pmj(21, Decorrelation::scramble, 8);
  const HaltonSampler halton(21);
  const LatticeSampler lattice(21);
  auto table = [&](std::uint32_t first_row, std::uint32_t rows, bool reverse) {
    std::vector<double> v(static_cast<std::size_t>(rows) * 64 * 8 * 7);
    for (std::uint32_t r = 0; r < rows; ++r)
      for (std::uint32_t k = 0; k < 64 * 8; ++k) {
        const std::uint32_t kk = reverse ? 64 * 8 - 1 - k : k;
        const std::uint32_t i = kk / 8, d = kk % 8;
        const Pixel p = Pixel::at(first_row + r, 3);
        const std::size_t at = (static_cast<std::size_t>(r) * 512 + kk) * 7;
        v[at] = sobol.value(p, i, d);
        v[at + 1] = strata.value(p, i, d);
        v[at + 2] = independent.value(p, i, d);
        v[at + 3] = z.value(p, i, d);
        v[at + 4] = pmj.value(p, i, d);
        v[at + 5] = halton.value(p, i, d);
        v[at + 6] = lattice.value(p, i, d);
      }
    return v;
  };
  const auto forward = table(0, 16, false);
  CHECK(table(0, 16, true) == forward);
  // Two threads, each computing half of the rows.
  std::vector<double> a, b;
  std::thread t1([&] { a = table(0, 8, false); });
  std::thread t2([&] { b = table(8, 8, true); });
  t1.join();
  t2.join();
  a.insert(a.end(), b.begin(), b.end());
  CHECK(a == forward);
}

TEST_CASE("pixel keys do not wrap: far-apart pixels get different samples", "[samplers][determinism]") {
  const SobolSampler sobol(4);
  const JitteredSampler strata(4, 4);
  const PoissonSampler independent(4);
  const std::uint32_t x = 17, y = 23;
  const Pixel base = Pixel::at(x, y);
  for (const Pixel other : {Pixel::at(x + 256, y), Pixel::at(x, y + 256), Pixel::at(x + 65536, y),
                            Pixel::at(x, y + (1u << 31)), Pixel::at(x + (1u << 31), y), Pixel::from_key(base.key + (1ull << 63))}) {
    INFO("pixel " << other.x() << ", " << other.y());
    CHECK(sobol.value(base, 5, 0) != sobol.value(other, 5, 0));
    CHECK(strata.value(base, 5, 0) != strata.value(other, 5, 0));
    CHECK(independent.value(base, 5, 0) != independent.value(other, 5, 0));
  }
  CHECK(Pixel::at(0xFFFFFFFFu, 7).x() == 0xFFFFFFFFu);
  CHECK(Pixel::at(0xFFFFFFFFu, 7).y() == 7u);
}

TEST_CASE("stratified samples put one sample per stratum and pairs in unrelated strata", "[samplers][stratified]") {
  for (std::uint32_t n : {1u, 3u, 8u, 13u}) {
    const JitteredSampler s(n, 6);
    const Pixel p = Pixel::at(2, 9);
    for (std::uint32_t pair = 0; pair < 3; ++pair) {
      std::set<std::pair<int, int>> cells;
      for (std::uint32_t i = 0; i < n * n; ++i)
        cells.emplace(static_cast<int>(s.value(p, i, 2 * pair) * n), static_cast<int>(s.value(p, i, 2 * pair + 1) * n));
      INFO("n " << n << ", pair " << pair);
      CHECK(cells.size() == n * n);
    }
  }
  // Pairs 0 and 1 of sample i share a stratum with probability 1/n² = 1/64 if their
  // permutations are independent: over 256 pixels × 64 samples, 256 matches expected,
  // σ ≈ 15.9; 4σ bounds (α ≈ 6e-5). The same permutation for both would give 16384.
  const JitteredSampler s(8, 6);
  int same = 0;
  for (std::uint32_t px = 0; px < 256; ++px)
    for (std::uint32_t i = 0; i < 64; ++i) {
      const Pixel p = Pixel::at(px, 0);
      const int c0 = static_cast<int>(s.value(p, i, 0) * 8) + 8 * static_cast<int>(s.value(p, i, 1) * 8);
      const int c1 = static_cast<int>(s.value(p, i, 2) * 8) + 8 * static_cast<int>(s.value(p, i, 3) * 8);
      same += c0 == c1;
    }
  CHECK(std::abs(same - 256) < 4 * 15.9);
  // The permutation is a bijection for every size (cycle walking), including n = 1, 2.
  for (std::uint32_t n : {1u, 2u, 3u, 5u, 64u, 1000u, 65536u}) {
    std::vector<char> seen(n, 0);
    bool ok = true;
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t j = detail::permute(i, n, 0x1234567890ABCDEFull + n);
      ok = ok && j < n && !seen[j]++;
    }
    INFO("n " << n);
    CHECK(ok);
  }
}

TEST_CASE("shared sequences give neighbouring pixels the same error and decorrelated ones do not",
          "[samplers][decorrelation][statistics]") {
  // f: a smooth bump on dimensions (0, 1). 64 × 63 neighbour pairs: for independent
  // errors the sample correlation has standard deviation 1/√4032 ≈ 0.0157; |ρ| < 0.063
  // is 4σ (α ≈ 6e-5 per check). Shared: the errors are identical, ρ = 1 up to rounding.
  const auto f = integrands::Gaussian<2>::isotropic(Point<2>(0.45, 0.6), 0.2);
  struct Case {
    const char* name;
    std::function<double()> rho;
    bool shared;
  };
  const Case cases[] = {
      {"sobol shared", [&] { return neighbour_correlation(SobolSampler(1, Decorrelation::shared), f, 16); }, true},
      {"sobol scramble", [&] { return neighbour_correlation(SobolSampler(1, Decorrelation::scramble), f, 16); }, false},
      {"sobol shift", [&] { return neighbour_correlation(SobolSampler(1, Decorrelation::shift), f, 16); }, false},
      {"stratified shared", [&] { return neighbour_correlation(JitteredSampler(4, 1, Decorrelation::shared), f, 16); }, true},
      {"stratified scramble", [&] { return neighbour_correlation(JitteredSampler(4, 1, Decorrelation::scramble), f, 16); }, false},
      {"stratified shift", [&] { return neighbour_correlation(JitteredSampler(4, 1, Decorrelation::shift), f, 16); }, false},
      {"pmj02 shared", [&] { return neighbour_correlation(Pmj02Sampler(1, Decorrelation::shared, 8), f, 16); }, true},
      {"pmj02 scramble", [&] { return neighbour_correlation(Pmj02Sampler(1, Decorrelation::scramble, 8), f, 16); }, false},
      {"pmj02 shift", [&] { return neighbour_correlation(Pmj02Sampler(1, Decorrelation::shift, 8), f, 16); }, false},
      {"halton shared", [&] { return neighbour_correlation(HaltonSampler(1, Decorrelation::shared), f, 16); }, true},
      {"halton scramble", [&] { return neighbour_correlation(HaltonSampler(1, Decorrelation::scramble), f, 16); }, false},
      {"lattice shared", [&] { return neighbour_correlation(LatticeSampler(1, Decorrelation::shared), f, 16); }, true},
      {"lattice scramble", [&] { return neighbour_correlation(LatticeSampler(1, Decorrelation::scramble), f, 16); }, false},
      {"independent shared", [&] { return neighbour_correlation(PoissonSampler(1, Decorrelation::shared), f, 16); }, true},
      {"independent scramble", [&] { return neighbour_correlation(PoissonSampler(1, Decorrelation::scramble), f, 16); }, false},
      {"independent shift", [&] { return neighbour_correlation(PoissonSampler(1, Decorrelation::shift), f, 16); }, false},
  };
  for (const Case& c : cases) {
    const double rho = c.rho();
    INFO(c.name << ": neighbour correlation " << rho);
    if (c.shared)
      CHECK(rho > 0.999);
    else
      CHECK(std::abs(rho) < 0.063);
  }
  // Z-order: neighbours are negatively correlated (their samples complement each other:
  // the error is blue noise on the screen). Measured about −0.4 here; the bound −0.1 is
  // more than 5σ below 0 for uncorrelated errors.
  const double rho = neighbour_correlation(ZOrder<SobolSampler>(SobolSampler(1), 16, 2), f, 16);
  INFO("z-order: neighbour correlation " << rho);
  CHECK(rho < -0.1);
}

TEST_CASE("every sampler and decorrelation is unbiased", "[samplers][statistics]") {
  // Mean error over 4096 pixels (independent across pixels in the decorrelated modes)
  // within 4.42 standard errors: two-sided α = 1e-5 per check, 11 checks (family-wise
  // α < 1e-4). f is a disk (discontinuous: the hard case for stratification).
  const integrands::Disk f(Point<2>(0.5, 0.5), 0.3);
  auto check = [&](const char* name, const auto& sampler) {
    RunningMoments errors;
    neighbour_correlation(sampler, f, 16, &errors);
    INFO(name << ": mean " << errors.mean() << " ± " << errors.standard_error());
    CHECK(std::abs(errors.mean()) < 4.42 * errors.standard_error());
  };
  check("sobol scramble", SobolSampler(2, Decorrelation::scramble));
  check("sobol shift", SobolSampler(2, Decorrelation::shift));
  check("sobol exact owen", BasicSobolSampler<patterns::SobolRandomization::owen>(2));
  check("stratified scramble", JitteredSampler(4, 2));
  check("stratified shift", JitteredSampler(4, 2, Decorrelation::shift));
  check("pmj02 scramble", Pmj02Sampler(2));
  check("pmj02 shift", Pmj02Sampler(2, Decorrelation::shift));
  check("halton scramble", HaltonSampler(2));
  check("lattice scramble", LatticeSampler(2));
  check("independent scramble", PoissonSampler(2));
  check("independent shift", PoissonSampler(2, Decorrelation::shift));
}

TEST_CASE("a pixel's Sobol samples have a low-power zone and independent ones do not", "[samplers][spectrum]") {
  // Periodogram N·|Ŝ(k)|² averaged over 0 < ‖k‖∞ ≤ 4 for 16 pixels, N = 1024, pair 1
  // (dimensions 2, 3). White noise: 1 ± 0.03 (1/√(80·16)); Owen-scrambled (0, 2)-
  // sequences: orders of magnitude lower. Independent samples must come out near 1.
  const FrequencyGrid<2> grid(4);
  auto low_power = [&](const auto& sampler) {
    double sum = 0;
    int count = 0;
    for (std::uint32_t px = 0; px < 16; ++px) {
      const auto S = direct_spectrum(pixel_pattern(sampler, Pixel::at(px, 1), 0, 1024, 2), grid);
      for (int ky = -4; ky <= 4; ++ky)
        for (int kx = -4; kx <= 4; ++kx)
          if (kx != 0 || ky != 0) {
            sum += 1024 * std::norm(S({kx, ky}));
            ++count;
          }
    }
    return sum / count;
  };
  const double sobol = low_power(SobolSampler(12)), independent = low_power(PoissonSampler(12));
  INFO("mean low-frequency power: sobol " << sobol << ", independent " << independent);
  CHECK(sobol < 0.05);
  CHECK(std::abs(independent - 1) < 4 * 0.03);
}

TEST_CASE("samplers refuse settings they cannot honour", "[samplers]") {
  CHECK_THROWS_WITH(JitteredSampler(0), Catch::Matchers::Contains("strata per axis"));
  // Out-of-range queries (sample n² of a stratified sampler, sample spp of a z-order
  // pixel, past a PMJ02 table, past a sequence's dimensions) are value()'s
  // preconditions, FREQMC_ASSERTs: test_pixel_assert.cpp and the sampler battery route
  // them to a throwing handler and see each one caught.
  CHECK_THROWS_WITH(ZOrder<SobolSampler>(SobolSampler(0, Decorrelation::shared), 16), Catch::Matchers::Contains("scramble"));
  CHECK_THROWS_WITH(ZOrder<SobolSampler>(SobolSampler(0), 12), Catch::Matchers::Contains("power of two"));
  CHECK_THROWS_WITH(HaltonSampler(0, Decorrelation::scramble, HaltonSampler::Randomization::none),
                    Catch::Matchers::Contains("Decorrelation::shared"));
  CHECK_THROWS_WITH(Pmj02Sampler(0, Decorrelation::scramble, 25), Catch::Matchers::Contains("2^24"));
  CHECK_THROWS_WITH(ZOrder<Pmj02Sampler>(Pmj02Sampler(0, Decorrelation::scramble, 4), 32), Catch::Matchers::Contains("exceed"));
  CHECK_THROWS_WITH(BasicSobolSampler<patterns::SobolRandomization::none>(0, Decorrelation::scramble),
                    Catch::Matchers::Contains("Decorrelation::shared"));
}
