// SPDX-License-Identifier: MIT
// The bad-input battery of the per-pixel samplers (samplers/): constructors with
// settings they cannot honour (decorrelations and randomizations that are none of
// theirs, strata counts, table sizes, samples per pixel), and value(pixel, index,
// dimension) at the extremes — pixels at the 32-bit limits, indices past what a sampler
// holds, dimensions past a table, seeds 0 and UINT64_MAX. A legal extreme is checked by
// a structural property (values in [0, 1), nets and strata of a pixel's samples, a
// closed form, determinism), counted with exact floors, independent of the library.
//
// value()'s preconditions (an index or a dimension past what a sampler holds) are
// FREQMC_ASSERTs: this file routes them to a handler that throws freqmc::invalid_argument
// naming the condition (and FREQMC_NOEXCEPT to nothing), so that every out-of-range
// query is seen to reach its check.
[[noreturn]] void battery_precondition_failed(const char* condition);
#define FREQMC_ASSERT(condition) ((condition) ? static_cast<void>(0) : battery_precondition_failed(#condition))
#define FREQMC_NOEXCEPT
#include <freqmc/core/error.hpp>

void battery_precondition_failed(const char* condition) { freqmc::detail::fail("precondition failed: ", condition); }

#include <freqmc/samplers/halton_lattice.hpp>
#include <freqmc/samplers/pixel.hpp>
#include <freqmc/samplers/pmj02.hpp>
#include <freqmc/samplers/sobol.hpp>
#include <freqmc/samplers/jittered.hpp>
#include <freqmc/samplers/poisson.hpp>

#include "battery/battery.hpp"
#include "nets.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

using namespace freqmc;
using namespace freqmc::samplers;

namespace {

__extension__ typedef __float128 quad;

constexpr std::uint64_t kU64Max = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint32_t kU32Max = std::numeric_limits<std::uint32_t>::max();
const Pixel kCorner = Pixel::at(kU32Max, kU32Max);
const Decorrelation kBadDecorrelation = static_cast<Decorrelation>(3);
using SR = freqmc::SobolRandomization;

/// ⌊x·n⌋ exactly (__float128 holds the 53 × 32-bit product).
std::uint64_t exact_floor(double x, std::uint64_t n) {
  return static_cast<std::uint64_t>(static_cast<quad>(x) * static_cast<quad>(n));
}

/// Samples first … first + count − 1 of a pixel, dimensions (d, d + 1), as pairs.
template <class Sampler>
std::vector<std::pair<double, double>> pairs(const Sampler& s, Pixel pixel, std::uint32_t first, std::uint32_t count,
                                             std::uint32_t d) {
  std::vector<std::pair<double, double>> out(count);
  for (std::uint32_t i = 0; i < count; ++i) out[i] = {s.value(pixel, first + i, d), s.value(pixel, first + i, d + 1)};
  return out;
}

/// Every value finite and in [0, 1).
bool in_unit_square(const std::vector<std::pair<double, double>>& p) {
  for (const auto& [x, y] : p)
    if (!(x >= 0.0 && x < 1.0 && y >= 0.0 && y < 1.0)) return false;
  return true;
}

/// Values of one dimension: one in each of n strata of width 1/n.
bool one_per_stratum(const std::vector<double>& x, std::uint64_t n) {
  if (x.size() != n) return false;
  std::vector<char> seen(n, 0);
  for (const double v : x) {
    if (!(v >= 0.0 && v < 1.0)) return false;
    const std::uint64_t s = exact_floor(v, n);
    if (s >= n || seen[s]++) return false;
  }
  return true;
}

/// Samples 0 … count − 1 of dimension d of a pixel.
template <class Sampler>
std::vector<double> column(const Sampler& s, Pixel pixel, std::uint32_t count, std::uint32_t d) {
  std::vector<double> x(count);
  for (std::uint32_t i = 0; i < count; ++i) x[i] = s.value(pixel, i, d);
  return x;
}

/// value() twice gives the same bits, and lies in [0, 1).
template <class Sampler>
bool stable_unit_value(const Sampler& s, Pixel pixel, std::uint32_t index, std::uint32_t d) {
  const double a = s.value(pixel, index, d), b = s.value(pixel, index, d);
  return a == b && a >= 0.0 && a < 1.0;
}

}  // namespace

TEST_CASE("battery samplers: constructors with settings they cannot honour", "[battery]") {
  battery::Run run("samplers/constructors");
  // A Decorrelation that is none of the three.
  run.refuses("SobolSampler decorrelation 3", [] { (void)SobolSampler(0, kBadDecorrelation); }, {"decorrelation", "3"});
  run.refuses("Owen Sobol sampler decorrelation 3", [] { (void)BasicSobolSampler<SR::owen>(0, kBadDecorrelation); },
              {"decorrelation"});
  run.refuses("digital-shift Sobol sampler decorrelation 3", [] { (void)BasicSobolSampler<SR::digital_shift>(0, kBadDecorrelation); },
              {"decorrelation"});
  run.refuses("Pmj02Sampler decorrelation 3", [] { (void)Pmj02Sampler(0, kBadDecorrelation, 4); }, {"decorrelation", "3"});
  run.refuses("HaltonSampler decorrelation 3", [] { (void)HaltonSampler(0, kBadDecorrelation); }, {"decorrelation"});
  run.refuses("LatticeSampler decorrelation 3", [] { (void)LatticeSampler(0, kBadDecorrelation); }, {"decorrelation"});
  run.refuses("PoissonSampler decorrelation 255", [] { (void)PoissonSampler(0, static_cast<Decorrelation>(255)); },
              {"decorrelation", "255"});
  run.refuses("JitteredSampler decorrelation 3", [] { (void)JitteredSampler(4, 0, kBadDecorrelation); }, {"decorrelation"});
  // Randomizations that are none, or none of the listed values.
  run.refuses("plain Sobol sampler with scramble", [] { (void)BasicSobolSampler<SR::none>(0, Decorrelation::scramble); },
              {"Decorrelation::shared"});
  run.refuses("plain Sobol sampler with shift", [] { (void)BasicSobolSampler<SR::none>(0, Decorrelation::shift); },
              {"Decorrelation::shared"});
  run.refuses("plain Halton sampler with scramble",
              [] { (void)HaltonSampler(0, Decorrelation::scramble, HaltonSampler::Randomization::none); }, {"Decorrelation::shared"});
  run.refuses("HaltonSampler randomization 7",
              [] { (void)HaltonSampler(0, Decorrelation::scramble, static_cast<HaltonSampler::Randomization>(7)); },
              {"Halton randomization", "7"});
  // Table sizes and strata counts.
  run.refuses("Pmj02Sampler 2^-1 samples", [] { (void)Pmj02Sampler(0, Decorrelation::scramble, -1); }, {"2^-1"});
  run.refuses("Pmj02Sampler 2^25 samples", [] { (void)Pmj02Sampler(0, Decorrelation::scramble, 25); }, {"2^25"});
  run.refuses("Pmj02Sampler 2^INT_MIN samples", [] { (void)Pmj02Sampler(0, Decorrelation::scramble, INT_MIN); }, {"-2147483648"});
  run.refuses("JitteredSampler 0 strata", [] { (void)JitteredSampler(0); }, {"got 0"});
  run.refuses("JitteredSampler 65536 strata (n² past 2^32)", [] { (void)JitteredSampler(65536); }, {"got 65536"});
  run.refuses("JitteredSampler UINT32_MAX strata", [] { (void)JitteredSampler(kU32Max); }, {"got 4294967295"});
  // Z-order: samples per pixel a power of two, within the sampler's index bits, over scramble.
  run.refuses("ZOrder 0 samples per pixel", [] { (void)ZOrder<SobolSampler>(SobolSampler(), 0); }, {"power of two", "got 0"});
  run.refuses("ZOrder 3 samples per pixel", [] { (void)ZOrder<SobolSampler>(SobolSampler(), 3); }, {"got 3"});
  run.refuses("ZOrder 6 samples per pixel", [] { (void)ZOrder<SobolSampler>(SobolSampler(), 6); }, {"got 6"});
  run.refuses("ZOrder 2^31 + 1 samples per pixel", [] { (void)ZOrder<SobolSampler>(SobolSampler(), (1u << 31) + 1); },
              {"got 2147483649"});
  run.refuses("ZOrder 2^17 samples of a 2^16 PMJ02 table", [] { (void)ZOrder<Pmj02Sampler>(Pmj02Sampler(), 1u << 17); },
              {"131072", "2^16"});
  run.refuses("ZOrder 2 samples of a one-sample PMJ02 table",
              [] { (void)ZOrder<Pmj02Sampler>(Pmj02Sampler(0, Decorrelation::scramble, 0), 2); }, {"2^0"});
  run.refuses("ZOrder over a shared sampler", [] { (void)ZOrder<SobolSampler>(SobolSampler(0, Decorrelation::shared), 4); },
              {"scramble"});
  run.refuses("ZOrder over a shifted sampler", [] { (void)ZOrder<Pmj02Sampler>(Pmj02Sampler(0, Decorrelation::shift), 4); },
              {"scramble"});
  // Legal extremes of the constructors.
  run.holds("JitteredSampler 1 stratum: one sample per pixel, in [0, 1)", [] {
    return stable_unit_value(JitteredSampler(1, kU64Max), kCorner, 0, kU32Max);
  });
  run.holds("Pmj02Sampler of one sample", [] {
    return stable_unit_value(Pmj02Sampler(kU64Max, Decorrelation::shift, 0), kCorner, 0, kU32Max);
  });
  run.holds("ZOrder of 2^31 samples per pixel over Sobol'", [] {
    const ZOrder<SobolSampler> z(SobolSampler(kU64Max), 1u << 31, kU64Max);
    return z.samples_per_pixel() == (1u << 31) && stable_unit_value(z, kCorner, (1u << 31) - 1, kU32Max);
  });
  run.holds("ZOrder of one sample per pixel over a one-sample PMJ02 table", [] {
    const ZOrder<Pmj02Sampler> z(Pmj02Sampler(3, Decorrelation::scramble, 0), 1);
    return stable_unit_value(z, kCorner, 0, 1) && stable_unit_value(z, Pixel::at(0, 0), 0, 0);
  });
  run.report();
}

TEST_CASE("battery samplers: indices and dimensions past what a sampler holds", "[battery]") {
  battery::Run run("samplers/indices");
  run.refuses("JitteredSampler(1) sample 1", [] { (void)JitteredSampler(1).value(kCorner, 1, 0); }, {"precondition", "index < samples_per_pixel()"});
  run.refuses("JitteredSampler(7) sample 49", [] { (void)JitteredSampler(7).value(Pixel{}, 49, 0); }, {"index < samples_per_pixel()"});
  run.refuses("JitteredSampler(65535) sample 65535²", [] {
    (void)JitteredSampler(65535).value(Pixel{}, 65535u * 65535u, 0);
  }, {"index < samples_per_pixel()"});
  run.holds("JitteredSampler(65535) sample 65535² − 1 (the last)", [] {
    return stable_unit_value(JitteredSampler(65535, kU64Max), kCorner, 65535u * 65535u - 1, kU32Max);
  });
  run.refuses("JitteredSampler(3) sample UINT32_MAX", [] { (void)JitteredSampler(3).value(Pixel{}, kU32Max, 0); },
              {"index < samples_per_pixel()"});
  run.refuses("Pmj02Sampler(2^4) sample 16", [] { (void)Pmj02Sampler(0, Decorrelation::scramble, 4).value(kCorner, 16, 0); },
              {"index < samples_per_pixel()"});
  run.refuses("Pmj02Sampler(2^16) sample UINT32_MAX", [] { (void)Pmj02Sampler().value(kCorner, kU32Max, 0); },
              {"index < samples_per_pixel()"});
  run.refuses("Pmj02Sampler(2^0) sample 1", [] { (void)Pmj02Sampler(0, Decorrelation::scramble, 0).value(kCorner, 1, 0); },
              {"index < samples_per_pixel()"});
  run.refuses("ZOrder(16) sample 16", [] { (void)ZOrder<SobolSampler>(SobolSampler(1), 16).value(kCorner, 16, 0); },
              {"index < samples_per_pixel()"});
  run.refuses("ZOrder(16) sample UINT32_MAX", [] { (void)ZOrder<SobolSampler>(SobolSampler(1), 16).value(kCorner, kU32Max, 0); },
              {"index < samples_per_pixel()"});
  run.refuses("plain Sobol sampler dimension 1024", [] { (void)BasicSobolSampler<SR::none>().value(kCorner, 0, 1024); },
              {"dimension < ", "kSobolDimensions"});
  run.refuses("plain Sobol sampler dimension UINT32_MAX", [] { (void)BasicSobolSampler<SR::none>().value(kCorner, 0, kU32Max); },
              {"dimension < ", "kSobolDimensions"});
  run.refuses("HaltonSampler dimension 1024", [] { (void)HaltonSampler(1).value(kCorner, 0, 1024); }, {"dimension < detail::kHaltonDimensions"});
  run.refuses("HaltonSampler dimension UINT32_MAX", [] { (void)HaltonSampler(1).value(kCorner, 0, kU32Max); },
              {"dimension < detail::kHaltonDimensions"});
  run.refuses("LatticeSampler dimension 3600", [] { (void)LatticeSampler(1).value(kCorner, 0, 3600); }, {"dimension < detail::kLatticeSequenceDimensions"});
  run.refuses("LatticeSampler dimension UINT32_MAX", [] { (void)LatticeSampler(1).value(kCorner, 0, kU32Max); },
              {"dimension < detail::kLatticeSequenceDimensions"});
  // The largest legal indices and dimensions.
  run.holds("plain Sobol sampler: dimension 0 of sample UINT32_MAX is 1 − 2^-32 (van der Corput)", [] {
    return BasicSobolSampler<SR::none>().value(kCorner, kU32Max, 0) == 1.0 - 0x1.0p-32;
  });
  run.holds("plain Sobol sampler dimension 1023: 1024 samples, one per stratum", [] {
    return one_per_stratum(column(BasicSobolSampler<SR::none>(), kCorner, 1024, 1023), 1024);
  });
  run.holds("plain Halton sampler dimension 1023 is φ_8161, rounded up", [] {
    const HaltonSampler h(0, Decorrelation::shared, HaltonSampler::Randomization::none);
    for (std::uint32_t i = 1; i < 20000; ++i) {
      const quad b = 8161, expected = static_cast<quad>(i % 8161) / b + static_cast<quad>(i / 8161) / (b * b);
      const double x = h.value(kCorner, i, 1023);
      if (!(static_cast<quad>(x) >= expected && static_cast<quad>(std::nextafter(x, 0.0)) < expected)) return false;
    }
    return true;
  });
  run.holds("Owen-scrambled Halton dimension 1023: 8161 samples, one per stratum of base 8161", [] {
    return one_per_stratum(column(HaltonSampler(kU64Max), kCorner, 8161, 1023), 8161);
  });
  run.holds("permuted Halton dimension 1022 (base 8147): one per stratum", [] {
    const HaltonSampler h(0, Decorrelation::scramble, HaltonSampler::Randomization::permutation);
    return one_per_stratum(column(h, kCorner, 8147, 1022), 8147);
  });
  run.holds("LatticeSampler dimension 3599, shared: 1024 samples are a shifted lattice (gaps 2^-10)", [] {
    std::vector<double> x = column(LatticeSampler(kU64Max, Decorrelation::shared), kCorner, 1024, 3599);
    std::sort(x.begin(), x.end());
    for (std::size_t i = 1; i < x.size(); ++i)
      if (std::abs((x[i] - x[i - 1]) - 0x1.0p-10) > 0x1.0p-50) return false;
    return x.front() >= 0.0 && x.back() < 1.0 && x.front() < 0x1.0p-10 + 0x1.0p-50;
  });
  run.holds("SobolSampler sample UINT32_MAX, dimension UINT32_MAX", [] {
    return stable_unit_value(SobolSampler(kU64Max), kCorner, kU32Max, kU32Max);
  });
  run.holds("PoissonSampler sample UINT32_MAX, dimension UINT32_MAX", [] {
    return stable_unit_value(PoissonSampler(kU64Max, Decorrelation::shift), kCorner, kU32Max, kU32Max);
  });
  run.holds("HaltonSampler sample UINT32_MAX, dimension 1023, shifted", [] {
    return stable_unit_value(HaltonSampler(kU64Max, Decorrelation::shift), kCorner, kU32Max, 1023);
  });
  run.holds("LatticeSampler sample UINT32_MAX, dimension 3599, shifted", [] {
    return stable_unit_value(LatticeSampler(kU64Max, Decorrelation::shift), kCorner, kU32Max, 3599);
  });
  run.holds("Pmj02Sampler(2^24): sample 2^24 − 1 holds, 2^24 is refused", [] {
    const Pmj02Sampler s(kU64Max, Decorrelation::scramble, 24);
    if (!stable_unit_value(s, kCorner, (1u << 24) - 1, kU32Max)) return false;
    try {
      (void)s.value(kCorner, 1u << 24, 0);
    } catch (const freqmc::invalid_argument&) {
      return true;
    }
    return false;
  });
  run.report();
}

TEST_CASE("battery samplers: pixels at the 32-bit limits and extreme seeds keep their structure", "[battery]") {
  battery::Run run("samplers/structure");
  run.holds("Pixel::at(UINT32_MAX, UINT32_MAX) keeps both coordinates", [] {
    return kCorner.x() == kU32Max && kCorner.y() == kU32Max && kCorner.key == kU64Max;
  });
  run.holds("Pixel::at(UINT32_MAX, 0) and at(0, UINT32_MAX) differ and round-trip", [] {
    const Pixel a = Pixel::at(kU32Max, 0), b = Pixel::at(0, kU32Max);
    return a.key != b.key && a.x() == kU32Max && a.y() == 0 && b.x() == 0 && b.y() == kU32Max;
  });
  run.holds("Pixel::from_key(UINT64_MAX) is the corner", [] {
    return Pixel::from_key(kU64Max).x() == kU32Max && Pixel::from_key(kU64Max).y() == kU32Max;
  });
  run.holds("pixels that differ only in their top bits get different Sobol' samples", [] {
    const SobolSampler s(0);
    return s.value(Pixel::at(0, 0), 0, 0) != s.value(Pixel::at(0, 1u << 31), 0, 0) &&
           s.value(Pixel::at(0, 0), 0, 0) != s.value(Pixel::at(1u << 31, 0), 0, 0);
  });
  // Nets of a pixel's pairs: every randomization, shared and scramble, seeds 0 and UINT64_MAX,
  // the corner pixel, the first pair and the last one.
  for (const std::uint64_t seed : {std::uint64_t{0}, kU64Max})
    for (const Decorrelation d : {Decorrelation::shared, Decorrelation::scramble}) {
      const std::string s = std::string(d == Decorrelation::shared ? ", shared" : ", scramble") + ", seed " + std::to_string(seed);
      run.holds("Owen-fast Sobol' pixel at the corner: samples 0 … 255 and 256 … 511 are nets" + s, [&] {
        const SobolSampler x(seed, d);
        return nets::is_net(pairs(x, kCorner, 0, 256, 0)) && nets::is_net(pairs(x, kCorner, 256, 256, kU32Max - 1));
      });
      run.holds("Owen Sobol' pixel at the corner: nets" + s, [&] {
        const BasicSobolSampler<SR::owen> x(seed, d);
        return nets::is_net(pairs(x, kCorner, 0, 128, 0)) && nets::is_net(pairs(x, kCorner, 128, 128, kU32Max - 1));
      });
      run.holds("digital-shift Sobol' pixel at the corner: nets" + s, [&] {
        const BasicSobolSampler<SR::digital_shift> x(seed, d);
        return nets::is_net(pairs(x, kCorner, 0, 256, 0)) && nets::is_net(pairs(x, kCorner, 512, 256, kU32Max - 1));
      });
      run.holds("PMJ02 pixel at the corner: samples 0 … 1023 and 512 … 767 are nets" + s, [&] {
        const Pmj02Sampler x(seed, d, 10);
        return nets::is_net(pairs(x, kCorner, 0, 1024, 0)) && nets::is_net(pairs(x, kCorner, 512, 256, kU32Max - 1));
      });
    }
  run.holds("plain Sobol' sampler: samples 0 … 255 of dimensions (0, 1) are a net", [] {
    return nets::is_net(pairs(BasicSobolSampler<SR::none>(), kCorner, 0, 256, 0));
  });
  for (const std::uint64_t seed : {std::uint64_t{0}, kU64Max}) {
    const std::string s = ", seed " + std::to_string(seed);
    run.holds("JitteredSampler(7) at the corner: one sample per cell of pairs 0 and 2^31 − 1" + s, [&] {
      const JitteredSampler x(7, seed);
      for (const std::uint32_t d : {0u, kU32Max - 1}) {
        std::vector<char> seen(49, 0);
        for (const auto& [u, v] : pairs(x, kCorner, 0, 49, d)) {
          const std::uint64_t cell = exact_floor(u, 7) * 7 + exact_floor(v, 7);
          if (cell >= 49 || seen[cell]++) return false;
        }
      }
      return true;
    });
    run.holds("Owen-scrambled Halton at the corner: 36 samples fill the 4 × 9 boxes of bases 2, 3" + s, [&] {
      std::vector<char> seen(36, 0);
      for (const auto& [u, v] : pairs(HaltonSampler(seed), kCorner, 0, 36, 0)) {
        const std::uint64_t cell = exact_floor(u, 4) * 9 + exact_floor(v, 9);
        if (cell >= 36 || seen[cell]++) return false;
      }
      return true;
    });
    run.holds("PoissonSampler at the corner: deterministic, in [0, 1)" + s, [&] {
      const PoissonSampler x(seed);
      return in_unit_square(pairs(x, kCorner, kU32Max - 64, 64, kU32Max - 1)) &&
             pairs(x, kCorner, 0, 64, 0) == pairs(x, kCorner, 0, 64, 0);
    });
  }
  // Z-order: the four pixels of a 2 × 2 quadtree node at the 32-bit corner hold one net.
  const auto corner_node = [](const auto& z) {
    std::vector<std::pair<double, double>> all;
    for (const std::uint32_t y : {kU32Max - 1, kU32Max})
      for (const std::uint32_t x : {kU32Max - 1, kU32Max})
        for (const auto& p : pairs(z, Pixel::at(x, y), 0, z.samples_per_pixel(), 0)) all.push_back(p);
    return all;
  };
  for (const std::uint64_t seed : {std::uint64_t{0}, kU64Max}) {
    const std::string s = ", seed " + std::to_string(seed);
    run.holds("z-order 2 × 2 node at the corner, 4 samples each: one (0, 4, 2)-net" + s, [&] {
      return nets::is_net(corner_node(ZOrder<SobolSampler>(SobolSampler(seed), 4, seed)));
    });
    run.holds("z-order over PMJ02: 2 × 2 node at the corner, 16 samples each, one (0, 6, 2)-net" + s, [&] {
      return nets::is_net(corner_node(ZOrder<Pmj02Sampler>(Pmj02Sampler(seed), 16, seed)));
    });
  }
  run.report();
}
