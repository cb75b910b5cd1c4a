// SPDX-License-Identifier: MIT
// patterns: each pattern's spectral signature and structure.
//
// Statistical checks use z-tests on means over M seeded realizations with the
// sample standard deviation; each states its family-wise α (Bonferroni over the
// frequencies tested). The seeds are fixed, so the suite is deterministic; α is the
// chance that a correct implementation fails for a seed drawn at random.
#include <freqmc/freqmc.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "oracle.hpp"

using namespace freqmc;

namespace {

constexpr double kTolerance = 1e-13;  // the exact evaluator's accuracy, × Σ|w|

double sinc(double x) { return x == 0.0 ? 1.0 : std::sin(x) / x; }

/// Mean and standard error of the mean.
struct MeanEstimate {
  double mean, standard_error;
};
MeanEstimate mean_of(const std::vector<double>& v) {
  CompensatedSum s;
  for (double x : v) s.add(x);
  const double m = s.value() / v.size();
  CompensatedSum d;
  for (double x : v) d.add((x - m) * (x - m));
  return {m, std::sqrt(d.value() / (v.size() - 1) / v.size())};
}

/// E|Ŝ(k)|² over M realizations of a generator at the frequencies of a grid, as
/// N·|Ŝ(k)|² samples per frequency.
template <class Generator, int Dim = Generator::dimension>
std::vector<std::vector<double>> power_samples(const Generator& gen, std::size_t N, std::size_t M,
                                               const std::vector<Frequency<Generator::dimension>>& ks) {
  std::vector<std::vector<double>> samples(ks.size());
  for (std::size_t r = 0; r < M; ++r) {
    const auto p = gen(N, r);
    const Eigen::VectorXcd s = direct_spectrum(p, FrequencyList<Dim>(ks));
    for (std::size_t m = 0; m < ks.size(); ++m) samples[m].push_back(N * std::norm(s[static_cast<Eigen::Index>(m)]));
  }
  return samples;
}

}  // namespace

TEST_CASE("a regular grid's spectrum is a Dirac comb", "[regular]") {
  // Ŝ(k) = Π_j e^{−2πi o k_j/n} [n | k_j]. Coordinates (i+o)/n are rounded (2^-53 at
  // most), which moves each phase by at most 2π|k|·2^-53: that is the tolerance,
  // with the evaluator's own.
  for (std::size_t n : {7u, 16u}) {
    for (double offset : {0.0, 0.5, 0.3}) {
      const auto p = patterns::regular_grid<2>(n, offset);
      const std::int64_t K = 3 * static_cast<std::int64_t>(n);
      const Spectrum<2> s = direct_spectrum(p, FrequencyGrid<2>(K));
      const double tolerance = kTolerance + 2.0 * M_PI * 2.0 * K * 0x1.0p-53;
      for (std::size_t f = 0; f < s.size(); ++f) {
        const Frequency<2> k = s.grid().frequency(f);
        std::complex<double> expected = 1.0;
        for (int j = 0; j < 2; ++j)
          expected *= k[j] % static_cast<std::int64_t>(n) == 0
                          ? std::polar(1.0, -2.0 * M_PI * offset * static_cast<double>(k[j]) / n)
                          : 0.0;
        REQUIRE(std::abs(s[f] - expected) <= tolerance);
      }
    }
  }
  CHECK_THROWS_AS(patterns::regular_grid<1>(0), freqmc::invalid_argument);
  CHECK_THROWS_AS(patterns::regular_grid<1>(4, 1.0), freqmc::invalid_argument);
  CHECK_THROWS_AS(patterns::Regular<2>{}(15, 0), freqmc::invalid_argument);
  CHECK_THROWS_WITH(patterns::regular_grid<3>(std::size_t{1} << 22), Catch::Matchers::Contains("too large"));
}

TEST_CASE("Poisson sampling has a flat expected power spectrum, E|Ŝ(k)|² = 1/N", "[poisson][statistics]") {
  // N|Ŝ(k)|² has mean exactly 1 for k ≠ 0 (independent uniform points). α = 1e-3
  // over 12 frequencies: |z| < 3.94.
  const std::vector<Frequency<2>> ks = {{1, 0}, {0, 1}, {1, 1}, {3, -2}, {8, 0}, {16, 16},
                                        {-5, 7}, {31, 1}, {64, 0}, {2, 100}, {-37, -37}, {1000, 3}};
  const auto samples = power_samples(patterns::Poisson<2>{42}, 64, 3000, ks);
  for (std::size_t m = 0; m < ks.size(); ++m) {
    const auto e = mean_of(samples[m]);
    INFO("k = (" << ks[m][0] << ", " << ks[m][1] << "): mean " << e.mean << " ± " << e.standard_error);
    CHECK(std::abs(e.mean - 1.0) < 3.94 * e.standard_error);
  }
}

TEST_CASE("jitter has E|Ŝ(k)|² = (1 − sinc²(πk/N))/N in 1-D and the product form in 2-D",
          "[jittered][statistics]") {
  // α = 1e-3 over 10 + 10 frequencies: |z| < 4.06. The strong low-frequency dip
  // (the blue-noise-like signature) is also checked against Poisson's 1.
  const std::size_t N = 32;
  const std::vector<Frequency<1>> k1 = {{1}, {2}, {5}, {16}, {31}, {32}, {33}, {64}, {100}, {-7}};
  const auto s1 = power_samples(patterns::Jittered<1>{7}, N, 3000, k1);
  for (std::size_t m = 0; m < k1.size(); ++m) {
    const double expected = 1.0 - std::pow(sinc(M_PI * k1[m][0] / double(N)), 2);  // N·E|Ŝ|²
    const auto e = mean_of(s1[m]);
    INFO("k = " << k1[m][0] << ": mean " << e.mean << " ± " << e.standard_error << ", expected " << expected);
    CHECK(std::abs(e.mean - expected) < 4.06 * e.standard_error + 1e-12);
  }
  const std::size_t n = 8;  // 8 × 8 strata
  const std::vector<Frequency<2>> k2 = {{1, 0}, {0, 1}, {1, 1}, {3, -2}, {8, 0}, {8, 8}, {4, 9}, {-5, 2}, {16, 1}, {12, -13}};
  const auto s2 = power_samples(patterns::Jittered<2>{8}, n * n, 3000, k2);
  for (std::size_t m = 0; m < k2.size(); ++m) {
    const double expected =
        1.0 - std::pow(sinc(M_PI * k2[m][0] / double(n)) * sinc(M_PI * k2[m][1] / double(n)), 2);
    const auto e = mean_of(s2[m]);
    INFO("k = (" << k2[m][0] << ", " << k2[m][1] << "): mean " << e.mean << " ± " << e.standard_error);
    CHECK(std::abs(e.mean - expected) < 4.06 * e.standard_error + 1e-12);
  }
  CHECK(mean_of(s1[0]).mean < 0.01);  // at k = 1, (1 − sinc²(π/32)) ≈ 0.0032, far below 1
  CHECK_THROWS_WITH(patterns::Jittered<2>{}(50, 0), Catch::Matchers::Contains("N = 50"));
}

TEST_CASE("Latin hypercube puts one point in every stratum of every axis", "[lhs]") {
  const std::size_t N = 97;
  for (std::uint64_t r = 0; r < 5; ++r) {
    const auto p = patterns::LatinHypercube<3>{3}(N, r);
    for (int j = 0; j < 3; ++j) {
      std::vector<int> count(N, 0);
      for (std::size_t i = 0; i < N; ++i) ++count[static_cast<std::size_t>(p.coordinate(j, i) * N)];
      for (int c : count) REQUIRE(c == 1);
    }
  }
  // Different realizations differ; the same realization repeats bit for bit.
  const auto a = patterns::LatinHypercube<2>{3}(N, 1), b = patterns::LatinHypercube<2>{3}(N, 1),
             c = patterns::LatinHypercube<2>{3}(N, 2);
  CHECK(a.points() == b.points());
  CHECK(a.points() != c.points());
}

TEST_CASE("generators are reproducible and progressive where they should be", "[generators]") {
  const auto a = patterns::Poisson<2>{9}(100, 5), b = patterns::Poisson<2>{9}(100, 5);
  CHECK(a.points() == b.points());
  CHECK(a.points() != patterns::Poisson<2>{9}(100, 6).points());
  CHECK(a.points() != patterns::Poisson<2>{10}(100, 5).points());
  // Poisson is progressive: the first 40 of 100 points are the 40-point pattern.
  CHECK(patterns::Poisson<2>{9}(40, 5).points() == a.points().leftCols(40));
  const auto j = patterns::Jittered<2>{1}(256, 3);
  for (std::size_t i = 0; i < j.size(); ++i) {
    REQUIRE(static_cast<std::size_t>(j.coordinate(0, i) * 16) == i % 16);  // its cell
    REQUIRE(static_cast<std::size_t>(j.coordinate(1, i) * 16) == i / 16);
  }
}

TEST_CASE("Simpson's spectrum is a comb plus a half-rate comb: it aliases at n/2", "[simpson]") {
  // Ŝ(k) = (2/3)[n | k] + (1/3) e^{−2πik/n} [n/2 | k] (see quadrature.hpp).
  for (std::size_t n : {2u, 10u, 64u}) {
    const auto p = patterns::simpson(n);
    CHECK(std::abs(oracle::spectrum<1>(p, Frequency<1>{0}) - 1.0) < 1e-15);
    const std::int64_t K = 3 * static_cast<std::int64_t>(n);
    const Spectrum<1> s = direct_spectrum(p, FrequencyGrid<1>(K));
    for (std::int64_t k = -K; k <= K; ++k) {
      const auto nn = static_cast<std::int64_t>(n);
      std::complex<double> expected = 0.0;
      if (k % nn == 0) expected += 2.0 / 3.0;
      if (k % (nn / 2) == 0) expected += std::polar(1.0 / 3.0, -2.0 * M_PI * k / double(n));
      REQUIRE(std::abs(s({k}) - expected) <= kTolerance * oracle::mass(p) + 2 * M_PI * K * 0x1.0p-53);
    }
  }
  CHECK_THROWS_AS(patterns::simpson(7), freqmc::invalid_argument);
  CHECK_THROWS_AS(patterns::simpson(0), freqmc::invalid_argument);
}

namespace {
/// Σ_i w_i P_m(2x_i − 1) with the shifted Legendre polynomial by its recurrence, in
/// long double; ∫_0^1 P_m(2x−1) dx = 0 for m ≥ 1.
long double shifted_legendre_rule(const SamplingPattern<1>& rule, std::size_t m) {
  oracle::LongSum s;
  for (std::size_t i = 0; i < rule.size(); ++i) {
    const long double t = 2.0L * rule.coordinate(0, i) - 1.0L;
    long double previous = 1.0L, current = t;
    for (std::size_t j = 1; j < m; ++j) {
      const long double next = ((2.0L * j + 1.0L) * t * current - j * previous) / (j + 1.0L);
      previous = current;
      current = next;
    }
    s.add(rule.weight(i) * (m == 0 ? 1.0L : current));
  }
  return s.value();
}
}  // namespace

TEST_CASE("Gauss–Legendre integrates polynomials of degree 2n − 1 exactly, not 2n", "[gauss]") {
  // |P_m| ≤ 1 on [−1, 1] and the weights are positive with sum 1, so rounding
  // leaves at most a few units of 1e-16 times the degree's recurrence error (m·2^-64).
  for (std::size_t n = 1; n <= 60; ++n) {
    const auto rule = patterns::gauss_legendre(n);
    for (std::size_t m = 1; m <= 2 * n - 1; ++m) {
      INFO("n = " << n << ", degree " << m);
      REQUIRE(std::abs(static_cast<double>(shifted_legendre_rule(rule, m))) <= 1e-15);
    }
    // Degree 2n: the rule's error is P_2n's, far above rounding.
    INFO("n = " << n);
    CHECK(std::abs(static_cast<double>(shifted_legendre_rule(rule, 2 * n))) > 1e-6);
    for (std::size_t i = 1; i < n; ++i) REQUIRE(rule.coordinate(0, i) > rule.coordinate(0, i - 1));
  }
}

TEST_CASE("Gauss–Legendre stays accurate at n = 100 000", "[gauss][hard]") {
  const std::size_t n = 100000;
  const auto rule = patterns::gauss_legendre(n);
  CHECK(std::abs(oracle::mass(rule) - 1.0) <= 1e-14);
  // Nodes of the lower half, boundary and interior, against the recurrence in
  // __float128, independent of the asymptotic series used inside (t = 2x − 1 is
  // exact there, and 10^5 steps cost 10^-30): the Newton step is below 4 ulps of
  // x, the weight 1/((1 − t²) P_n'(t)²) (on [0, 1]) agrees to 1e-14 relative. The
  // upper half mirrors it: x near 1 is stored as a double, whose absolute rounding
  // (2^-54) is all that differs.
  __extension__ typedef __float128 quad;
  for (std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{9}, std::size_t{10}, std::size_t{11}, std::size_t{21},
                        std::size_t{777}, std::size_t{31415}, n / 2 - 1}) {
    const quad t = 2 * static_cast<quad>(rule.coordinate(0, i)) - 1;
    quad previous = 1, current = t;
    for (std::size_t j = 1; j < n; ++j) {
      const quad next = ((2 * static_cast<quad>(j) + 1) * t * current - static_cast<quad>(j) * previous) /
                        (static_cast<quad>(j) + 1);
      previous = current;
      current = next;
    }
    const quad derivative = static_cast<quad>(n) * (previous - t * current) / (1 - t * t);  // P_n'(t)
    const double newton_step_x = static_cast<double>(current / derivative / 2);
    const double weight = static_cast<double>(1 / ((1 - t * t) * derivative * derivative));
    INFO("node " << i << " at x = " << rule.coordinate(0, i));
    CHECK(std::abs(newton_step_x) <= 4 * 0x1.0p-53 * rule.coordinate(0, i));
    CHECK(std::abs(weight / rule.weight(i) - 1.0) <= 1e-14);
    CHECK(rule.weight(i) == rule.weight(n - 1 - i));
    CHECK(std::abs((1.0 - rule.coordinate(0, n - 1 - i)) - rule.coordinate(0, i)) <= 0x1.0p-53);
  }
  // Polynomials: Σ_i w_i P_m(2x_i − 1) = 0 for m ≥ 1. Rounding x_i to a double moves
  // t_i by at most 2^-53, so the sum moves by at most 2^-53 Σ w_i |P_m'(t_i)| ≤ m·2^-53
  // (P_m has at most m monotone pieces on [−1, 1], each of variation ≤ 2).
  for (std::size_t m : {1u, 2u, 3u, 10u, 100u, 1000u}) {
    INFO("degree " << m);
    CHECK(std::abs(static_cast<double>(shifted_legendre_rule(rule, m))) <= m * 0x1.0p-53 + 1e-15);
  }
}

TEST_CASE("importance sampling: the two weightings and their DC", "[importance]") {
  const patterns::LinearDensity ramp(0.8);
  // The quantile inverts the CDF F(x) = (1 − a)x + a x².
  for (double u : {0.0, 1e-12, 0.25, 0.5, 0.999999}) {
    const double x = ramp.quantile(u);
    CHECK(std::abs((1 - 0.8) * x + 0.8 * x * x - u) <= 4e-16);
  }
  const patterns::Importance<patterns::LinearDensity> unnorm{ramp, patterns::ImportanceWeights::unnormalized};
  const patterns::Importance<patterns::LinearDensity> selfnorm{ramp, patterns::ImportanceWeights::self_normalized};
  // Self-normalized weights sum to 1 (one rounding per weight); unnormalized ones do
  // not in any instance, but have E Σ w_i = E[1/p(x)] = 1: a z-test over 2000
  // realizations at α = 1e-3 (|z| < 3.29).
  std::vector<double> dc;
  for (std::uint64_t r = 0; r < 2000; ++r) {
    const auto a = unnorm(50, r), b = selfnorm(50, r);
    REQUIRE(a.points() == b.points());
    REQUIRE(std::abs(oracle::spectrum<1>(b, Frequency<1>{0}).real() - 1.0) <= 50 * 0x1.0p-53);
    dc.push_back(oracle::spectrum<1>(a, Frequency<1>{0}).real());
  }
  const auto e = mean_of(dc);
  CHECK(std::abs(e.mean - 1.0) < 3.29 * e.standard_error);
  CHECK(std::abs(dc[0] - 1.0) > 1e-3);  // Ŝ(0) ≠ 1 in an instance
  // A piecewise-constant density samples only its support, in proportion.
  const patterns::PiecewiseConstantDensity bins({1.0, 0.0, 3.0, 0.0});
  const patterns::Importance<patterns::PiecewiseConstantDensity> pc{bins, patterns::ImportanceWeights::unnormalized};
  const auto q = pc(4000, 0);
  std::size_t in_third = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double x = q.coordinate(0, i);
    REQUIRE(((x >= 0.0 && x < 0.25) || (x >= 0.5 && x < 0.75)));
    in_third += x >= 0.5;
    REQUIRE(q.weight(i) * 4000 == Approx(x < 0.25 ? 1.0 : 1.0 / 3.0));  // 1/p, p = 1 and 3
  }
  // Binomial(4000, 3/4): sd 27.4; |z| < 3.29 at α = 1e-3.
  CHECK(std::abs(static_cast<double>(in_third) - 3000.0) < 3.29 * 27.4);
  CHECK_THROWS_AS(patterns::LinearDensity(1.0), freqmc::invalid_argument);
  CHECK_THROWS_AS(patterns::PiecewiseConstantDensity({0.0, 0.0}), freqmc::invalid_argument);
  CHECK_THROWS_AS(patterns::PiecewiseConstantDensity({1.0, -1.0}), freqmc::invalid_argument);
}

TEST_CASE("a Cranley–Patterson shift multiplies the spectrum by a phase", "[shift]") {
  const auto p = patterns::Jittered<2>{4}(64, 0);
  Point<2> u;
  u << 0.3, 0.9;
  const auto q = patterns::cranley_patterson(p, u);
  const Spectrum<2> a = direct_spectrum(p, FrequencyGrid<2>(10)), b = direct_spectrum(q, FrequencyGrid<2>(10));
  for (std::size_t f = 0; f < a.size(); ++f) {
    const Frequency<2> k = a.grid().frequency(f);
    const std::complex<double> phase = std::polar(1.0, -2.0 * M_PI * (k[0] * 0.3 + k[1] * 0.9));
    // Coordinates x + u are rounded: each phase moves by at most 2π|k|·2^-52.
    REQUIRE(std::abs(b[f] - phase * a[f]) <= 2 * kTolerance + 2 * M_PI * 20 * 0x1.0p-52);
  }
  for (std::size_t i = 0; i < q.size(); ++i) REQUIRE((q.coordinate(1, i) >= 0.0 && q.coordinate(1, i) < 1.0));
  // The generator form draws a fresh shift per realization, reproducibly.
  const patterns::CranleyPatterson<patterns::Regular<1>> shifted{{}, 77};
  CHECK(shifted(8, 1).points() == shifted(8, 1).points());
  CHECK(shifted(8, 1).points() != shifted(8, 2).points());
  CHECK_THROWS_AS(patterns::cranley_patterson(p, Point<2>(1.0, 0.0)), freqmc::invalid_argument);
}

TEST_CASE("a random shift makes jitter and Latin hypercube stationary, even with equal seeds",
          "[shift][statistics]") {
  // With u uniform and independent of the pattern, E Ŝ'(k) = 0 for k ≠ 0 and
  // E[Ŝ'(k) conj Ŝ'(k')] = 0 for k ≠ k' (DESIGN §3). Both generators use seed 0: the
  // shift's stream domain keeps u independent of the points. Moments whose frequencies
  // do not sum to 0 vanish: z-tests on the real and imaginary parts of 6 of them over
  // 20 000 realizations, α = 1e-3 over 12 tests: |z| < 3.97.
  const patterns::CranleyPatterson<patterns::Jittered<1>> jitter{};
  const patterns::CranleyPatterson<patterns::LatinHypercube<2>> lhs{};
  std::vector<std::vector<double>> moments(12);
  for (std::uint64_t r = 0; r < 20000; ++r) {
    const auto p = jitter(4, r);
    const auto s1 = oracle::spectrum<1>(p, Frequency<1>{1}), s2 = oracle::spectrum<1>(p, Frequency<1>{2});
    const auto q = lhs(4, r);
    const auto t1 = oracle::spectrum<2>(q, Frequency<2>{1, 0}), t2 = oracle::spectrum<2>(q, Frequency<2>{1, 1});
    const std::complex<double> m[6] = {s1, s1 * std::conj(s2), s1 * s2, t1, t1 * std::conj(t2), t2};
    for (int j = 0; j < 6; ++j) {
      moments[2 * j].push_back(m[j].real());
      moments[2 * j + 1].push_back(m[j].imag());
    }
  }
  for (std::size_t j = 0; j < moments.size(); ++j) {
    const auto e = mean_of(moments[j]);
    INFO("moment " << j / 2 << (j % 2 ? " (imaginary)" : " (real)") << ": " << e.mean << " ± " << e.standard_error);
    CHECK(std::abs(e.mean) < 3.97 * e.standard_error);
  }
}

TEST_CASE("a piecewise-constant density gives every point its own bin's density", "[importance]") {
  // 49 bins: fl(b/49)·49 ≠ b for some b, so a point at a bin's first double must not
  // be looked up in the bin before. Regular bases put u exactly on bin boundaries
  // (u = 0 on the empty bin 0's edge).
  std::vector<double> values(49, 1.0);
  values[0] = 0.0;
  values[1] = 5.0;
  values[30] = 0.0;
  const patterns::PiecewiseConstantDensity density(values);
  const patterns::Importance<patterns::PiecewiseConstantDensity, patterns::Regular<1>> is{
      density, patterns::ImportanceWeights::unnormalized, {}};
  for (std::size_t N : {49u, 98u, 1000u}) {
    const auto p = is(N, 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double x = p.coordinate(0, i);
      const std::size_t b = density.bin(x);
      INFO("N = " << N << ", x = " << x << " in bin " << b);
      REQUIRE(values[b] > 0.0);
      REQUIRE(x >= static_cast<double>(b) / 49.0);
      REQUIRE(x < static_cast<double>(b + 1) / 49.0);
      // w = 1/(N p(x)), up to two roundings.
      REQUIRE(p.weight(i) == Approx(1.0 / (static_cast<double>(N) * density.pdf(x))).epsilon(4 * 0x1.0p-53));
    }
  }
  for (std::size_t b = 0; b < 49; ++b) CHECK(density.bin(static_cast<double>(b) / 49.0) == b);
}

TEST_CASE("a product pattern's spectrum is the product of the spectra", "[product]") {
  const auto a = patterns::gauss_legendre(7);
  const auto b = patterns::simpson(6);
  const auto p = patterns::product(a, b);
  CHECK(p.size() == 42);
  for (Frequency<2> k : std::vector<Frequency<2>>{{0, 0}, {1, 3}, {-4, 2}, {7, -6}}) {
    const auto expected = oracle::spectrum<1>(a, Frequency<1>{k[0]}) * oracle::spectrum<1>(b, Frequency<1>{k[1]});
    CHECK(std::abs(oracle::spectrum<2>(p, k) - expected) <= 1e-15);
  }
}

TEST_CASE("generators are built by name: each with_ call changes one setting", "[patterns][construction]") {
  // The named form against the positional aggregate it stands for, point for point.
  using patterns::SobolRandomization;
  const auto named = patterns::Sobol<2>{}.with_seed(7).with_randomization(SobolRandomization::owen).from_dimension(2);
  const patterns::Sobol<2> positional{7, SobolRandomization::owen, 2};
  CHECK(named(256, 3).points() == positional(256, 3).points());
  CHECK(named.with_seed(8)(256, 3).points() != named(256, 3).points());  // a copy changed, not a no-op
  CHECK(named.seed == 7);                                                // the original untouched
  const auto halton = patterns::Halton<3>{}.with_seed(5).with_randomization(patterns::HaltonRandomization::permutation).from_dimension(4);
  CHECK(halton(100, 1).points() == patterns::Halton<3>{5, patterns::HaltonRandomization::permutation, 4}(100, 1).points());
  const auto lattice = patterns::LatticeSequence<2>{}.with_seed(3).with_random_shift(true).from_dimension(6);
  CHECK(lattice(64, 2).points() == patterns::LatticeSequence<2>{3, true, 6}(64, 2).points());
  const auto korobov = patterns::Korobov<2>{}.with_seed(3).with_random_shift(true).with_multiplier(5);
  CHECK(korobov(64, 2).points() == patterns::Korobov<2>{3, true, 5}(64, 2).points());
  CHECK(patterns::RankOneLattice<2>{}.with_seed(2).with_random_shift(true)(89, 1).points() ==
        patterns::RankOneLattice<2>{2, true}(89, 1).points());
  CHECK(patterns::FibonacciLattice{}.with_seed(2).with_random_shift(true)(89, 1).points() ==
        patterns::FibonacciLattice{2, true}(89, 1).points());
  CHECK(patterns::MultiJittered{}.with_seed(4).with_columns(8)(64, 0).points() == patterns::MultiJittered{4, 8}(64, 0).points());
  CHECK(patterns::CorrelatedMultiJittered{}.with_seed(4).with_columns(8)(64, 0).points() ==
        patterns::CorrelatedMultiJittered{4, 8}(64, 0).points());
  const auto disk = patterns::PoissonDisk<2>::with_radius(0.05).with_seed(1).with_candidates(20);
  CHECK(disk.seed == 1);
  CHECK(disk.radius == 0.05);
  CHECK(disk.candidates == 20);
  const auto best = patterns::BestCandidate<2>{}.with_seed(6).with_candidates_per_point(4);
  CHECK(best(50, 0).points() == patterns::BestCandidate<2>{6, 4}(50, 0).points());
}
