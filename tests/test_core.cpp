// SPDX-License-Identifier: MIT
// core: the random streams, summation, phases, patterns, grids and traits.
#include <freqmc/freqmc.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <iterator>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <limits>
#include <vector>

#include "oracle.hpp"

using namespace freqmc;

TEST_CASE("Philox4x32-10 reproduces the Random123 known-answer vectors", "[random]") {
  // Random123 1.09, tests/kat_vectors: counter[4] key[2] -> output[4].
  using W = std::array<std::uint32_t, 4>;
  CHECK(detail::philox4x32_10({0, 0, 0, 0}, {0, 0}) == W{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8});
  CHECK(detail::philox4x32_10({0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff}, {0xffffffff, 0xffffffff}) ==
        W{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd});
  CHECK(detail::philox4x32_10({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}) ==
        W{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1});
}

TEST_CASE("a random stream is a pure function of (seed, realization, dimension, index)", "[random]") {
  const RandomStream a(7, 3, 1), b(7, 3, 1);
  for (std::uint64_t i : {0ull, 1ull, 2ull, 12345ull, (1ull << 33) - 1})  // any order, any index
    CHECK(a.bits(i) == b.bits(i));
  CHECK(a.bits(0) != RandomStream(8, 3, 1).bits(0));
  CHECK(a.bits(0) != RandomStream(7, 4, 1).bits(0));
  CHECK(a.bits(0) != RandomStream(7, 3, 2).bits(0));
  CHECK(a.bits(0) != a.bits(1));
  // Domains separate streams whatever the seeds; indices go to 2^40 without wrapping.
  CHECK(a.bits(0) != RandomStream(7, 3, 1, StreamDomain::shift).bits(0));
  CHECK(a.bits(0) != RandomStream(7, 3, 1, StreamDomain::integrand).bits(0));
  CHECK(a.bits(0) != a.bits(std::uint64_t{1} << 33));
  CHECK(a.bits(0) != a.bits(std::uint64_t{1} << 39));
  CHECK(RandomStream(7, RandomStream::max_realization, 1).bits(5) != RandomStream(7, 0, 1).bits(5));
  CHECK_THROWS_AS(RandomStream(7, RandomStream::max_realization + 1, 1), freqmc::invalid_argument);
  // Uniform doubles stay in [0, 1), even for the all-ones word.
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const double u = a.uniform(i);
    CHECK((u >= 0.0 && u < 1.0));
  }
  CHECK(static_cast<double>(~std::uint64_t{0} >> 11) * 0x1.0p-53 < 1.0);
}

TEST_CASE("a stream's block is its two values, from one Philox call", "[random]") {
  // Blocks at the ends of the index range (2^39 − 1 holds values 2^40 − 2 and 2^40 − 1),
  // the largest realization, every domain, and the Random123 vector the block's counter
  // makes for block 0 of seed 0, realization 0, dimension 0.
  const std::uint64_t last_block = detail::kMaxStreamIndex >> 1;
  for (const StreamDomain domain : {StreamDomain::pattern, StreamDomain::shift, StreamDomain::integrand})
    for (const std::uint64_t realization : {std::uint64_t{0}, std::uint64_t{3}, detail::kMaxStreamRealization})
      for (const std::uint64_t block : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{12345}, (std::uint64_t{1} << 32) + 7, last_block}) {
        const detail::StreamBlock b = detail::stream_block(7, realization, 5, domain, block);
        CHECK(b.even == detail::stream_bits(7, realization, 5, domain, 2 * block));
        CHECK(b.odd == detail::stream_bits(7, realization, 5, domain, 2 * block + 1));
      }
  const detail::StreamBlock zero = detail::stream_block(0, 0, 0, StreamDomain::pattern, 0);
  CHECK(zero.even == 0x6627e8d5e169c58dull);
  CHECK(zero.odd == 0xbc57ac4c9b00dbd8ull);
}

TEST_CASE("consecutive blocks in SIMD lanes are the blocks one by one, on every path", "[random]") {
  // Counts of 0 to 19 (whole vectors of 4 and 8 and the scalar rest), across the carry
  // of the block's low word into word 3 (2^32 − 5 …), up to the last block, at the
  // largest realization, for every domain and a seed with both words set.
  const std::uint64_t last_block = detail::kMaxStreamIndex >> 1, seed = 0x0123456789ABCDEFull;
  const std::uint64_t firsts[] = {0, 1, 12345, (std::uint64_t{1} << 32) - 5, last_block - 18};
  auto check = [&](const char* path, auto&& blocks) {
    for (const StreamDomain domain : {StreamDomain::pattern, StreamDomain::shift, StreamDomain::integrand})
      for (const std::uint64_t realization : {std::uint64_t{3}, detail::kMaxStreamRealization})
        for (const std::uint64_t first : firsts)
          for (std::size_t count = 0; count <= 19; ++count) {
            constexpr std::uint64_t sentinel = 0xA5A5A5A5A5A5A5A5ull;  // what no path may write over
            std::uint64_t even[24], odd[24];
            std::fill(std::begin(even), std::end(even), sentinel);
            std::fill(std::begin(odd), std::end(odd), sentinel);
            const std::size_t made = blocks(realization, domain, first, count, even, odd);
            INFO(path << ": first " << first << ", count " << count);
            for (std::size_t j = 0; j < made; ++j) {
              const detail::StreamBlock b = detail::stream_block(seed, realization, 9, domain, first + j);
              INFO("block " << j);
              CHECK(even[j] == b.even);
              CHECK(odd[j] == b.odd);
            }
            for (std::size_t j = made; j < 24; ++j) CHECK((even[j] == sentinel && odd[j] == sentinel));
          }
  };
  check("stream_blocks", [&](std::uint64_t r, StreamDomain d, std::uint64_t first, std::size_t count, std::uint64_t* e, std::uint64_t* o) {
    detail::stream_blocks(seed, r, 9, d, first, count, e, o);
    return count;
  });
#if FREQMC_PHILOX_LANES
  check("SSE2 lanes", [&](std::uint64_t r, StreamDomain d, std::uint64_t first, std::size_t count, std::uint64_t* e, std::uint64_t* o) {
    detail::stream_blocks_sse2(seed, r, 9, d, first, count / 4, e, o);
    return count / 4 * 4;
  });
#if defined(__AVX2__) || FREQMC_CPU_DISPATCH
#if FREQMC_CPU_DISPATCH
  const bool runs_avx2 = detail::cpu_runs_avx2();
#else
  const bool runs_avx2 = true;  // a build for AVX2
#endif
  if (runs_avx2)
    check("AVX2 lanes", [&](std::uint64_t r, StreamDomain d, std::uint64_t first, std::size_t count, std::uint64_t* e, std::uint64_t* o) {
      detail::stream_blocks_avx2(seed, r, 9, d, first, count / 8, e, o);
      return count / 8 * 8;
    });
#endif
#endif
}

TEST_CASE("uniform values have the moments of U(0,1) (α = 1e-6 per check)", "[random]") {
  // n = 2^20 values: the mean has sd 1/√(12n) = 2.8e-4, the mean of u² sd √(4/45 n) = 2.9e-4;
  // |z| < 4.9 at α = 1e-6.
  const RandomStream s(2026, 0, 0);
  const std::size_t n = std::size_t{1} << 20;
  CompensatedSum m1, m2;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = s.uniform(i);
    m1.add(u);
    m2.add(u * u);
  }
  CHECK(std::abs(m1.value() / n - 0.5) < 4.9 / std::sqrt(12.0 * n));
  CHECK(std::abs(m2.value() / n - 1.0 / 3.0) < 4.9 * std::sqrt(4.0 / 45.0 / n));
}

TEST_CASE("below(n) is exactly uniform on small ranges (chi-square, α = 1e-6)", "[random]") {
  RandomSequence seq(RandomStream(5, 0, 0));
  const std::uint64_t bins = 7;
  std::vector<double> count(bins, 0.0);
  const int draws = 70000;
  for (int i = 0; i < draws; ++i) {
    const auto v = seq.below(bins);
    REQUIRE(v < bins);
    count[v] += 1;
  }
  double chi2 = 0;
  for (double c : count) chi2 += (c - draws / 7.0) * (c - draws / 7.0) / (draws / 7.0);
  CHECK(chi2 < 35.9);  // χ²(6) quantile at 1 − 1e-6
}

TEST_CASE("compensated summation keeps what naive summation loses", "[summation]") {
  // 1 + 10^6 copies of 1e-16 + (−1): the plain loop returns 0; the exact sum is
  // 10^6·fl(1e-16) ≈ 1e-10. The compensation term is itself a plain sum of the 10^6
  // rounding errors (each the whole 1e-16), so its error is at most n·u·1e-10.
  CompensatedSum s;
  double naive = 1.0;
  s.add(1.0);
  for (int i = 0; i < 1000000; ++i) {
    s.add(1e-16);
    naive += 1e-16;
  }
  s.add(-1.0);
  naive -= 1.0;
  CHECK(naive == 0.0);
  const long double exact = 1e6L * static_cast<long double>(1e-16);
  CHECK(std::abs(static_cast<long double>(s.value()) - exact) <= (1e6 + 2) * 0x1.0p-53 * 1e-10);
  // Merged shards equal one pass up to the final rounding.
  CompensatedSum a, b, whole;
  for (int i = 0; i < 1000; ++i) {
    const double x = std::sin(i) * std::pow(10.0, i % 17 - 8);
    (i < 400 ? a : b).add(x);
    whole.add(x);
  }
  a.merge(b);
  CHECK(a.value() == Approx(whole.value()).epsilon(1e-15));
}

TEST_CASE("phases k·x mod 1 keep every digit at |k| up to 2^40", "[phase]") {
  // Against the exact integer reduction of the oracle: the only error is the final
  // rounding of a value below 1 plus the residual add, |error| ≤ 2^-53.
  const RandomStream s(11, 0, 0);
  for (int trial = 0; trial < 20000; ++trial) {
    const double x = s.uniform(2 * trial);
    const std::int64_t k = static_cast<std::int64_t>(s.bits(2 * trial + 1) >> 24) - (std::int64_t{1} << 39);
    const long double exact = oracle::turns(k, x);
    long double got = detail::phase(static_cast<double>(k), x);
    long double diff = got - exact;
    diff -= std::round(diff);  // phases are equal modulo 1
    REQUIRE(std::abs(static_cast<double>(diff)) <= 0x1.0p-53);
  }
}

TEST_CASE("sin and cos of 2πt are within 1.5 ulp of the scale", "[phase]") {
  // Absolute error against long double, in units of 2^-53: the polynomial's
  // truncation is below 1e-19 and Horner's rounding about one unit.
  double worst = 0;
  const RandomStream s(12, 0, 0);
  for (int trial = 0; trial < 200000; ++trial) {
    const double scale = trial % 3 == 0 ? 1e-3 : trial % 3 == 1 ? 4.0 : 0x1.0p20;  // large t: exact reduction
    const double t = (s.uniform(trial) - 0.5) * scale;
    double sv, cv;
    detail::sincos_turn(t, sv, cv);
    const long double a = 2.0L * oracle::kPi * (t - std::round(static_cast<long double>(t)));
    worst = std::max({worst, std::abs(static_cast<double>(sv - std::sin(a))),
                      std::abs(static_cast<double>(cv - std::cos(a)))});
  }
  CHECK(worst <= 1.5 * 0x1.0p-53);
  // Quarter turns are exact.
  double sv, cv;
  detail::sincos_turn(0.25, sv, cv);
  CHECK((sv == 1.0 && cv == 0.0));
  detail::sincos_turn(0.5, sv, cv);
  CHECK((sv == 0.0 && cv == -1.0));
  detail::sincos_turn(0.0, sv, cv);
  CHECK((sv == 0.0 && cv == 1.0));
}

TEST_CASE("patterns refuse bad input with a message naming the value", "[pattern]") {
  using Catch::Matchers::Contains;
  PointMatrix<2> p(2, 3);
  p << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  CHECK_NOTHROW(SamplingPattern<2>(p));
  auto bad = [&](double v) {
    PointMatrix<2> q = p;
    q(1, 2) = v;
    return q;
  };
  CHECK_THROWS_AS(SamplingPattern<2>(bad(std::nan(""))), freqmc::invalid_argument);
  CHECK_THROWS_WITH(SamplingPattern<2>(bad(1.0)), Contains("point 2, coordinate 1 is 1"));
  CHECK_THROWS_WITH(SamplingPattern<2>(bad(-1e-300)), Contains("[0, 1)"));
  CHECK_THROWS_AS(SamplingPattern<2>(bad(std::numeric_limits<double>::infinity())), freqmc::invalid_argument);
  CHECK_THROWS_WITH(SamplingPattern<2>(PointMatrix<2>(2, 0)), Contains("N = 0"));
  CHECK_THROWS_WITH(SamplingPattern<2>(p, Eigen::VectorXd::Ones(2)), Contains("3 points but 2 weights"));
  Eigen::VectorXd w = Eigen::VectorXd::Ones(3);
  w[1] = std::nan("");
  CHECK_THROWS_WITH(SamplingPattern<2>(p, w), Contains("weight 1"));
  // The exception is also a std::invalid_argument.
  CHECK_THROWS_AS(SamplingPattern<2>(bad(2.0)), std::invalid_argument);
  // The largest double below 1 and the smallest subnormal are valid coordinates.
  CHECK_NOTHROW(SamplingPattern<2>(bad(detail::kBelowOne)));
  CHECK_NOTHROW(SamplingPattern<2>(bad(std::numeric_limits<double>::denorm_min())));
}

TEST_CASE("a view reads caller memory in either layout, without copying", "[pattern]") {
  const std::vector<double> by_point = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};  // (x0,y0),(x1,y1),(x2,y2)
  const std::vector<double> by_axis = {0.1, 0.3, 0.5, 0.2, 0.4, 0.6};
  const std::vector<double> weights = {0.5, 0.25, 0.25};
  const SamplingPatternView<2> a(by_point.data(), 3, PointLayout::by_point, weights.data());
  const SamplingPatternView<2> b(by_axis.data(), 3, PointLayout::by_axis);
  for (std::size_t i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) CHECK(a.coordinate(j, i) == b.coordinate(j, i));
  CHECK(a.points().data() == by_point.data());
  CHECK(a.weight(0) == 0.5);
  CHECK(b.weight(0) == 1.0 / 3.0);
  CHECK(b.uniform_weights());
  std::vector<double> broken = by_point;
  broken[3] = 1.5;
  CHECK_THROWS_WITH(SamplingPatternView<2>(broken.data(), 3, PointLayout::by_point),
                    Catch::Matchers::Contains("point 1, coordinate 1 is 1.5"));
  CHECK_THROWS_AS(SamplingPatternView<2>(nullptr, 3, PointLayout::by_point), freqmc::invalid_argument);
  CHECK_THROWS_AS(SamplingPatternView<2>(by_point.data(), 0, PointLayout::by_point), freqmc::invalid_argument);
  // Spectra of a view and of the owning pattern agree bit for bit.
  const SamplingPattern<2> owned(b.points(), Eigen::Map<const Eigen::VectorXd>(weights.data(), 3));
  const SamplingPatternView<2> weighted(by_axis.data(), 3, PointLayout::by_axis, weights.data());
  const auto s1 = direct_spectrum(owned, FrequencyGrid<2>(3)), s2 = direct_spectrum(weighted, FrequencyGrid<2>(3));
  for (std::size_t f = 0; f < s1.size(); ++f) CHECK(s1[f] == s2[f]);
}

TEST_CASE("patterns of any positive dimension compile and validate", "[pattern]") {
  const auto p5 = patterns::Poisson<5>{1}(10, 0);
  CHECK(p5.size() == 10);
  const auto s5 = direct_spectrum(p5, FrequencyGrid<5>(1));
  CHECK(std::abs(s5(Frequency<5>{0, 0, 0, 0, 0}) - 1.0) < 1e-15);
  // Ŝ(k) against the oracle at one frequency of the 5-D grid.
  const Frequency<5> k{1, -1, 0, 1, -1};
  CHECK(std::abs(s5(k) - oracle::spectrum<5>(p5, k)) < 1e-15);
}

TEST_CASE("frequency grids index every k and refuse sizes that overflow or exceed memory", "[frequency]") {
  const FrequencyGrid<3> g(2);
  CHECK(g.size() == 125);
  for (std::size_t f = 0; f < g.size(); ++f) REQUIRE(g.index(g.frequency(f)) == f);
  CHECK(g.frequency(0) == Frequency<3>{-2, -2, -2});
  CHECK(g.frequency(1) == Frequency<3>{-1, -2, -2});  // axis 0 varies fastest
  CHECK_THROWS_AS(FrequencyGrid<1>(-1), freqmc::invalid_argument);
  CHECK_THROWS_WITH(FrequencyGrid<4>(std::int64_t{1} << 20), Catch::Matchers::Contains("overflows"));
  CHECK_THROWS_AS(FrequencyGrid<1>((std::int64_t{1} << 48) + 1), freqmc::invalid_argument);
  CHECK_NOTHROW(FrequencyGrid<1>(std::int64_t{1} << 48));
  // 2^48 frequencies fit in size_t but not in memory.
  CHECK_THROWS_WITH(Spectrum<2>(FrequencyGrid<2>(std::int64_t{1} << 23)), Catch::Matchers::Contains("memory"));
  Spectrum<2> s(FrequencyGrid<2>(1));
  CHECK_THROWS_AS(s.at({2, 0}), freqmc::invalid_argument);
  CHECK_THROWS_AS(FrequencyList<1>(Eigen::Matrix<double, 1, Eigen::Dynamic>::Constant(1, 2, std::nan(""))),
                  freqmc::invalid_argument);
}

namespace {
struct Bare {
  static constexpr int dimension = 2;
  double operator()(const Point<2>& x) const { return x[0]; }
};
struct Complete {
  static constexpr int dimension = 1;
  double operator()(const Point<1>&) const { return 1; }
  double integral() const { return 1; }
  std::complex<double> coefficient(const Frequency<1>& k) const { return k[0] == 0 ? 1.0 : 0.0; }
  double tail_bound(std::int64_t) const { return 0; }
};
}  // namespace

TEST_CASE("traits detect each integrand capability", "[concepts]") {
  STATIC_REQUIRE(is_integrand_v<Bare>);
  STATIC_REQUIRE(!has_integral_v<Bare>);
  STATIC_REQUIRE(!has_fourier_coefficients_v<Bare>);
  STATIC_REQUIRE(is_integrand_v<Complete>);
  STATIC_REQUIRE(has_integral_v<Complete>);
  STATIC_REQUIRE(has_fourier_coefficients_v<Complete>);
  STATIC_REQUIRE(has_tail_bound_v<Complete>);
  STATIC_REQUIRE(!is_integrand_v<int>);
  STATIC_REQUIRE(has_tail_bound_v<integrands::Gaussian<2>>);
  STATIC_REQUIRE(!has_tail_bound_v<integrands::Box>);
  STATIC_REQUIRE(!has_tail_bound_v<integrands::Disk>);
  // A separable product has a tail bound only when every factor has one.
  using Smooth = integrands::Separable<integrands::Gaussian<1>, integrands::Gaussian<1>>;
  using Rough = integrands::Separable<integrands::Gaussian<1>, integrands::Box>;
  STATIC_REQUIRE(has_tail_bound_v<Smooth>);
  STATIC_REQUIRE(has_fourier_coefficients_v<Rough>);
  STATIC_REQUIRE(!has_tail_bound_v<Rough>);
  STATIC_REQUIRE(is_pattern_generator_v<patterns::Poisson<2>>);
  STATIC_REQUIRE(is_pattern_generator_v<patterns::CranleyPatterson<patterns::Regular<2>>>);
  STATIC_REQUIRE(!is_pattern_generator_v<Bare>);
  STATIC_REQUIRE(is_sampling_pattern_v<SamplingPatternView<3>>);
#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
  STATIC_REQUIRE(IntegrandWithSpectrum<Complete>);
  STATIC_REQUIRE(!IntegrandWithSpectrum<Bare>);
#endif
}

TEST_CASE("error messages write doubles in the fewest digits that read back exactly", "[error]") {
  auto message = [](auto... parts) {
    try {
      detail::fail(parts...);
    } catch (const freqmc::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Shortest round-trip forms (as Python's repr gives them): 15 digits or fewer where
  // they suffice, 16 or 17 where they do not.
  CHECK(message("tolerance ", 1e-12) == "freqmc: tolerance 1e-12");
  CHECK(message(0.1, " ", 1.0 / 3.0) == "freqmc: 0.1 0.3333333333333333");
  CHECK(message(0.1 + 0.2) == "freqmc: 0.30000000000000004");
  CHECK(message(-0.0, " ", 1.7976931348623157e308) == "freqmc: -0 1.7976931348623157e+308");
  CHECK(message(std::numeric_limits<double>::quiet_NaN(), " ", -std::numeric_limits<double>::infinity()) == "freqmc: nan -inf");
  CHECK(message(std::int64_t{-9007199254740993}, " ", std::size_t{18446744073709551615u}) ==
        "freqmc: -9007199254740993 18446744073709551615");
  CHECK(message(detail::text<2>(Point<2>(0.1, 2.0 / 3.0))) == "freqmc: (0.1, 0.6666666666666666)");
  // Any double, normal or subnormal: the text reads back as the same double, and with
  // more than 15 digits only when one digit fewer would not.
  const RandomStream s(31, 0, 0);
  for (std::uint64_t i = 0; i < 2000; ++i) {
    std::uint64_t bits = s.bits(i);
    if (i % 4 == 0) bits &= 0x800FFFFFFFFFFFFFull;  // subnormal
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string text = message(v).substr(8);  // after "freqmc: "
    INFO(text);
    CHECK(std::strtod(text.c_str(), nullptr) == v);
    const std::size_t e = text.find('e');
    std::size_t digits = 0;  // significant: from the first nonzero digit on
    for (std::size_t c = 0; c < (e == std::string::npos ? text.size() : e); ++c)
      if (std::isdigit(static_cast<unsigned char>(text[c])) && (digits > 0 || text[c] != '0')) ++digits;
    CHECK(digits <= 17);
    if (digits > 15) {
      char fewer[400];
      std::snprintf(fewer, sizeof fewer, "%.*g", static_cast<int>(digits) - 1, v);
      CHECK(std::strtod(fewer, nullptr) != v);
    }
  }
  try {
    detail::fail("inner ", 0.25);
  } catch (const freqmc::invalid_argument& e) {
    CHECK_THROWS_WITH(detail::rethrow_with(e, "outer ", 7), "freqmc: outer 7: inner 0.25");
  }
}

TEST_CASE("large arrays of the constructions are on 2 MiB boundaries, small ones as usual", "[core][memory]") {
  // (On Linux, where such arrays are marked for huge pages; whether the kernel gives
  // them is its setting. Elsewhere every array comes from std::allocator.)
  using Allocator = detail::LargePageAllocator<std::uint64_t>;
  constexpr std::size_t huge = Allocator::kHugePage / sizeof(std::uint64_t);
  std::vector<std::uint64_t, Allocator> large(huge + 3);
  for (std::size_t i = 0; i < large.size(); ++i) large[i] = i * 0x9E3779B97F4A7C15ull;
#if defined(__linux__)
  CHECK(reinterpret_cast<std::uintptr_t>(large.data()) % Allocator::kHugePage == 0);
#endif
  // Growing moves the values (from a huge array to a larger one), shrinking to a small
  // one too; every value survives.
  large.resize(3 * huge);
  for (std::size_t i = 0; i < huge + 3; ++i) REQUIRE(large[i] == i * 0x9E3779B97F4A7C15ull);
  std::vector<std::uint64_t, Allocator> small(large.begin(), large.begin() + 100);
  large.clear();
  large.shrink_to_fit();
  for (std::size_t i = 0; i < 100; ++i) REQUIRE(small[i] == i * 0x9E3779B97F4A7C15ull);
  CHECK(Allocator() == detail::LargePageAllocator<double>());
}
