// SPDX-License-Identifier: MIT
// Halton sequences (unscrambled, random digit permutations, Owen's scrambling) and
// rank-1 lattices (Fibonacci, Korobov, caller's vector, the extensible sequence).
//
// References are independent of the code under test: published radical inverses,
// exact rational arithmetic in 128-bit integers (elementary intervals are checked
// exactly, not with a floating-point floor), brute-force dual lattices and Zaremba
// indices, closed forms. Statistical checks are z- and χ²-tests at a stated
// family-wise α (Bonferroni over the checks of one test case), with fixed seeds, so the
// suite is deterministic; α is the chance that a correct implementation fails for
// seeds drawn at random.
#include <freqmc/freqmc.hpp>
#include <freqmc/core/statistics.hpp>
#include <freqmc/patterns/halton.hpp>
#include <freqmc/patterns/lattice.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

using namespace freqmc;
using patterns::HaltonRandomization;

namespace {

__extension__ typedef unsigned __int128 u128;

constexpr HaltonRandomization kAllRandomizations[] = {HaltonRandomization::none, HaltonRandomization::permutation,
                                                       HaltonRandomization::owen};

const char* name(HaltonRandomization r) {
  switch (r) {
    case HaltonRandomization::none: return "none";
    case HaltonRandomization::permutation: return "permutation";
    case HaltonRandomization::owen: return "owen";
  }
  return "?";
}

/// x ∈ [0, 1) as M·2^-e with M < 2^53 an integer (exact: every such double is one).
void split(double x, std::uint64_t& mantissa, int& exponent) {
  int e = 0;
  const double m = std::frexp(x, &e);  // x = m·2^e, m ∈ [1/2, 1)
  mantissa = static_cast<std::uint64_t>(std::ldexp(m, 53));
  exponent = 53 - e;  // x = mantissa·2^-exponent, exponent ≥ 54
}

/// ⌊x·q⌋ exactly, for x ∈ [0, 1) and q < 2^64.
std::uint64_t exact_cell(double x, std::uint64_t q) {
  if (x == 0.0) return 0;
  std::uint64_t m = 0;
  int e = 0;
  split(x, m, e);
  if (e >= 128) return 0;  // x·q < 2^53·2^64·2^-128 < 1
  return static_cast<std::uint64_t>((static_cast<u128>(m) * q) >> e);
}

/// The sign of x − p/q, exactly (p < q < 2^32, x ∈ [0, 1)).
int compare(double x, std::uint64_t p, std::uint64_t q) {
  if (x == 0.0) return p == 0 ? 0 : -1;
  std::uint64_t m = 0;
  int e = 0;
  split(x, m, e);
  if (e >= 96) return p == 0 ? 1 : -1;  // 0 < x < 2^-43 < 1/q ≤ p/q unless p = 0
  const u128 left = static_cast<u128>(m) * q, right = static_cast<u128>(p) << e;
  return left < right ? -1 : (left > right ? 1 : 0);
}

/// x is the smallest double ≥ p/q.
bool rounded_up_from(double x, std::uint64_t p, std::uint64_t q) {
  return compare(x, p, q) >= 0 && (x == 0.0 || compare(std::nextafter(x, 0.0), p, q) < 0);
}

/// φ_b(i) = p/q by an independent digit loop (q = b^(number of digits of i)).
void radical_inverse(std::uint64_t i, std::uint64_t b, std::uint64_t& p, std::uint64_t& q) {
  p = 0;
  q = 1;
  for (; i != 0; i /= b) {
    p = p * b + i % b;
    q *= b;
  }
}

double coordinate(HaltonRandomization r, std::uint64_t i, std::uint32_t d, std::uint64_t seed) {
  return detail::halton_value(i, d, r, seed);
}

/// Φ^{-1}(1 − p) for small p, by Newton on the complementary error function.
double normal_quantile_upper(double p) {
  double z = std::sqrt(-2.0 * std::log(p));  // a start above the root
  for (int k = 0; k < 50; ++k) {
    const double f = 0.5 * std::erfc(z / std::sqrt(2.0)) - p;
    const double density = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
    z += f / density;
  }
  return z;
}

/// The χ²_df quantile at upper tail p by the Wilson–Hilferty approximation
/// (χ²/df)^{1/3} ≈ N(1 − 2/(9df), 2/(9df)); within 1 % for df ≥ 10 at these tails.
double chi_square_quantile_upper(double df, double p) {
  const double v = 2.0 / (9.0 * df), z = normal_quantile_upper(p);
  return df * std::pow(1.0 - v + z * std::sqrt(v), 3.0);
}

double torus_distance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

}  // namespace

TEST_CASE("Halton's bases are the primes 2 3 5 … and the 1024th is 8161", "[halton]") {
  const std::uint32_t first[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47};
  for (std::uint32_t d = 0; d < 15; ++d) CHECK(detail::halton_base(d) == first[d]);
  CHECK(detail::halton_base(999) == 7919);   // the 1000th prime
  CHECK(detail::halton_base(1023) == 8161);  // the 1024th prime
  // Brute force: every base is prime and there is no prime between consecutive bases.
  auto is_prime = [](std::uint32_t n) {
    for (std::uint32_t p = 2; p * p <= n; ++p)
      if (n % p == 0) return false;
    return n >= 2;
  };
  for (std::uint32_t d = 1; d < detail::kHaltonDimensions; ++d) {
    REQUIRE(is_prime(detail::halton_base(d)));
    for (std::uint32_t n = detail::halton_base(d - 1) + 1; n < detail::halton_base(d); ++n) REQUIRE(!is_prime(n));
  }
}

TEST_CASE("the unscrambled Halton sequence starts with the published radical inverses", "[halton]") {
  // van der Corput (1935) and Halton (1960): φ_2 = 0, 1/2, 1/4, 3/4, 1/8, 5/8, …
  struct Fraction {
    std::uint64_t p, q;
  };
  const Fraction base2[] = {{0, 1}, {1, 2}, {1, 4}, {3, 4}, {1, 8}, {5, 8}, {3, 8}, {7, 8}, {1, 16}, {9, 16}};
  const Fraction base3[] = {{0, 1}, {1, 3}, {2, 3}, {1, 9}, {4, 9}, {7, 9}, {2, 9}, {5, 9}, {8, 9}, {1, 27}};
  const Fraction base5[] = {{0, 1}, {1, 5}, {2, 5}, {3, 5}, {4, 5}, {1, 25}, {6, 25}, {11, 25}, {16, 25}, {21, 25}};
  for (std::uint64_t i = 0; i < 10; ++i) {
    INFO("index " << i);
    // Dyadic values are exact; the others are the smallest double above p/q (the
    // sequence rounds upward so that points stay in their elementary intervals).
    CHECK(detail::halton_value(i, 0) == static_cast<double>(base2[i].p) / static_cast<double>(base2[i].q));
    CHECK(rounded_up_from(detail::halton_value(i, 1), base3[i].p, base3[i].q));
    CHECK(rounded_up_from(detail::halton_value(i, 2), base5[i].p, base5[i].q));
  }
  CHECK(detail::halton_value(1, 1) > 1.0 / 3.0);  // 1/3 itself rounds to nearest below 1/3
  // Large indices in small and large bases, against an independent digit loop.
  RandomSequence draw(RandomStream(2024, 0));
  for (std::uint32_t d : {0u, 1u, 2u, 3u, 25u, 1023u}) {
    const std::uint64_t b = detail::halton_base(d);
    for (int t = 0; t < 200; ++t) {
      // Indices below b^⌊32/log2 b⌋ ≤ 2^32, so that q < 2^32 for compare().
      std::uint64_t limit = 1;
      while (limit <= (std::uint64_t{1} << 32) / b) limit *= b;
      const std::uint64_t i = draw.below(limit);
      std::uint64_t p = 0, q = 0;
      radical_inverse(i, b, p, q);
      INFO("dimension " << d << ", index " << i);
      REQUIRE(rounded_up_from(detail::halton_value(i, d), p, q));
    }
  }
}

TEST_CASE("every randomization keeps one point per elementary interval of each axis", "[halton][stratification]") {
  // Halton's dimension in base b is a (0,1)-sequence: every aligned block of b^k
  // consecutive points, [c·b^k, (c+1)·b^k), puts one point in each interval
  // [m/b^k, (m+1)/b^k). Digit permutations (nested or not) are bijections on the
  // prefixes, so they keep it. Intervals are found exactly (128-bit integers).
  for (HaltonRandomization r : kAllRandomizations) {
    for (std::uint64_t seed : {0ull, 1ull, 0xDEADBEEFull}) {
      for (std::uint32_t d : {0u, 1u, 2u, 3u, 10u, 100u}) {
        const std::uint64_t b = detail::halton_base(d);
        for (std::uint64_t q = b; q <= 8192; q *= b) {
          for (std::uint64_t c : {0ull, 1ull, 5ull}) {
            std::vector<int> count(q, 0);
            for (std::uint64_t i = c * q; i < (c + 1) * q; ++i) {
              const double x = coordinate(r, i, d, seed);
              REQUIRE((x >= 0.0 && x < 1.0));
              ++count[exact_cell(x, q)];
            }
            INFO(name(r) << ", seed " << seed << ", base " << b << ", block " << c << " of " << q << " points");
            REQUIRE(std::all_of(count.begin(), count.end(), [](int n) { return n == 1; }));
          }
        }
      }
    }
  }
  // The largest base: 8161 intervals, then 8161² for a scrambled sequence.
  for (HaltonRandomization r : kAllRandomizations) {
    const std::uint64_t q = 8161;
    std::vector<int> count(q, 0);
    for (std::uint64_t i = 0; i < q; ++i) ++count[exact_cell(coordinate(r, i, 1023, 9), q)];
    INFO(name(r));
    REQUIRE(std::all_of(count.begin(), count.end(), [](int n) { return n == 1; }));
  }
  // Base 1009 (dimension 168): 1009² intervals hold the first 1009² scrambled points.
  std::uint32_t d1009 = 0;
  while (detail::halton_base(d1009) != 1009) ++d1009;
  CHECK(d1009 == 168);
  for (HaltonRandomization r : {HaltonRandomization::permutation, HaltonRandomization::owen}) {
    std::vector<std::uint8_t> seen(1009u * 1009u, 0);
    for (std::uint64_t i = 0; i < seen.size(); ++i) ++seen[exact_cell(coordinate(r, i, d1009, 9), seen.size())];
    INFO(name(r));
    CHECK(std::all_of(seen.begin(), seen.end(), [](std::uint8_t n) { return n == 1; }));
  }
}

TEST_CASE("the first 2^a 3^b points of dimensions (2 3) hold one point per box", "[halton][stratification]") {
  // By the Chinese remainder theorem the first 2^a·3^b indices have distinct pairs
  // (i mod 2^a, i mod 3^b), i.e. distinct prefixes in both bases: one point in each of
  // the 2^a × 3^b boxes [m/2^a, (m+1)/2^a) × [n/3^b, (n+1)/3^b), for any randomization.
  for (HaltonRandomization r : kAllRandomizations) {
    for (std::uint64_t seed : {3ull, 4ull}) {
      const patterns::Halton<2> halton{seed, r};
      const auto p = halton(2u * 2 * 2 * 2 * 2 * 2 * 2 * 3 * 3 * 3 * 3 * 3, 1);  // 2^7·3^5 = 31 104
      for (std::uint64_t a = 0; a <= 7; ++a)
        for (std::uint64_t b = 0; b <= 5; ++b) {
          const std::uint64_t nx = std::uint64_t{1} << a, ny = static_cast<std::uint64_t>(std::pow(3, b));
          std::vector<int> count(nx * ny, 0);
          for (std::uint64_t i = 0; i < nx * ny; ++i)
            ++count[exact_cell(p.coordinate(0, i), nx) + nx * exact_cell(p.coordinate(1, i), ny)];
          INFO(name(r) << ", seed " << seed << ": 2^" << a << " × 3^" << b << " boxes");
          REQUIRE(std::all_of(count.begin(), count.end(), [](int n) { return n == 1; }));
        }
    }
  }
}

TEST_CASE("randomized Halton points are uniform over seeds and differ between seeds", "[halton][statistics]") {
  // For a fixed index and dimension, x(seed) over seeds 0 … M−1 is uniform on [0, 1):
  // each digit goes through an independent uniformly placed permutation. Per (randomization,
  // index, dimension): a z-test of the mean (σ = 1/√12 known, so z = (mean − 1/2)√(12M))
  // and a χ² test on 20 equal bins (df = 19). Family-wise α = 1e-3 over
  // 2 × 4 × 4 × 2 = 64 tests: α' = 1.5625e-5, two-sided |z| < 4.32, χ² < the Wilson–Hilferty
  // quantile (≈ 56.6). Consecutive seeds are used on purpose (structured input to the hash).
  const int tests = 64;
  const double alpha = 1e-3 / tests;
  const double z_bound = normal_quantile_upper(alpha / 2), chi_bound = chi_square_quantile_upper(19, alpha);
  CHECK(std::abs(z_bound - 4.32) < 0.01);
  const std::uint64_t M = 40000;
  for (HaltonRandomization r : {HaltonRandomization::permutation, HaltonRandomization::owen})
    for (std::uint64_t i : {0ull, 1ull, 5ull, 1000ull})
      for (std::uint32_t d : {0u, 1u, 4u, 1023u}) {
        std::vector<double> bins(20, 0.0);
        RunningMoments m;
        for (std::uint64_t s = 0; s < M; ++s) {
          const double x = coordinate(r, i, d, s);
          m.add(x);
          bins[static_cast<std::size_t>(x * 20)] += 1;
        }
        const double z = (m.mean() - 0.5) * std::sqrt(12.0 * M);
        double chi = 0;
        for (double n : bins) chi += (n - M / 20.0) * (n - M / 20.0) / (M / 20.0);
        INFO(name(r) << ", index " << i << ", dimension " << d << ": mean " << m.mean() << " (z = " << z << "), χ² = " << chi);
        CHECK(std::abs(z) < z_bound);
        CHECK(chi < chi_bound);
      }
  // Different seeds, different points; the same seed, the same point.
  for (HaltonRandomization r : {HaltonRandomization::permutation, HaltonRandomization::owen}) {
    std::set<double> values;
    for (std::uint64_t s = 0; s < 1000; ++s) values.insert(coordinate(r, 3, 0, s));
    CHECK(values.size() == 1000);
    CHECK(coordinate(r, 3, 0, 77) == coordinate(r, 3, 0, 77));
  }
}

TEST_CASE("Owen-scrambled coordinates of one point are uncorrelated across dimensions", "[halton][statistics]") {
  // E[(x_0 − 1/2)(x_1 − 1/2)] = 0 over seeds for independent uniform coordinates;
  // the product has variance 1/144. z-tests for 3 pairs at family-wise α = 1e-3:
  // |z| < 3.99.
  const std::uint64_t M = 40000;
  const std::pair<std::uint32_t, std::uint32_t> pairs[] = {{0, 1}, {0, 2}, {5, 6}};
  for (const auto& [a, b] : pairs) {
    RunningMoments m;
    for (std::uint64_t s = 0; s < M; ++s)
      m.add((detail::halton_owen_value(7, a, s) - 0.5) * (detail::halton_owen_value(7, b, s) - 0.5));
    const double z = m.mean() * 12.0 * std::sqrt(static_cast<double>(M));
    INFO("dimensions " << a << ", " << b << ": z = " << z);
    CHECK(std::abs(z) < 3.99);
  }
}

TEST_CASE("the conversion keeps every value inside its finest interval", "[halton]") {
  // to_unit(R, u) must satisfy R/b^K ≤ x < (R+1)/b^K exactly, whatever the rounding of
  // R + u and of the division: checked in 128-bit integers (x = M·2^-e, so the bounds
  // are M·b^K ≥ R·2^e and M·b^K < (R+1)·2^e) on the hard cases — R on the edge of
  // coarse intervals (a multiple of b^{K−k}), R ≥ 2^52 (where R + u rounds to R or
  // R + 1), R = b^K − 1, and u = 0, tiny, and just below 1.
  RandomSequence draw(RandomStream(99, 0));
  const double us[] = {0.0, 0x1.0p-60, 1e-17, 0.1, 0.3, 0.5, 0.75, 1.0 - 0x1.0p-53};
  for (std::uint32_t d : {1u, 2u, 3u, 50u, 1023u}) {
    const auto& b = detail::halton_impl::kBases[d];
    std::vector<std::uint64_t> Rs = {b.power - 1, b.power / 2, b.power / 1024};
    for (std::uint64_t q = b.base; q < b.power / 1024; q *= b.base)  // edges of coarse intervals
      Rs.push_back((b.power / q) * (1 + draw.below(q - 1)) );
    for (int t = 0; t < 200; ++t) Rs.push_back(b.power / 1024 + draw.below(b.power - b.power / 1024));
    for (std::uint64_t R : Rs)
      for (double u : us) {
        const double x = detail::halton_impl::to_unit(R, u, b);
        std::uint64_t m = 0;
        int e = 0;
        split(x, m, e);
        REQUIRE(e <= 64);  // x ≥ 2^-11
        const u128 scaled = static_cast<u128>(m) * b.power;
        INFO("base " << b.base << ", R = " << R << ", u = " << u);
        REQUIRE(scaled >= static_cast<u128>(R) << e);
        REQUIRE(scaled < static_cast<u128>(R + 1) << e);
      }
  }
}

TEST_CASE("a node's permutation sends two digits to a uniform pair of distinct digits", "[halton][statistics]") {
  // Points 1 and 2 have first digits 1 and 2 in base 5 (and 7), which go through the same
  // root permutation: (π(1), π(2)) must be uniform over the b(b−1) ordered pairs of
  // distinct digits — a property of the random affine maps (a shift a ↦ a + g alone
  // would fix π(2) − π(1) = 1). χ² over the b(b−1) pairs, for both randomizations and
  // both bases, family-wise α = 1e-3 over 4 tests (Wilson–Hilferty quantiles).
  const std::uint64_t M = 40000;
  for (HaltonRandomization r : {HaltonRandomization::permutation, HaltonRandomization::owen})
    for (std::uint32_t d : {2u, 3u}) {
      const std::uint64_t b = detail::halton_base(d);
      std::vector<double> count(b * b, 0.0);
      for (std::uint64_t s = 0; s < M; ++s)
        count[exact_cell(coordinate(r, 1, d, s), b) * b + exact_cell(coordinate(r, 2, d, s), b)] += 1;
      const double expected = static_cast<double>(M) / static_cast<double>(b * (b - 1));
      double chi = 0;
      for (std::uint64_t a = 0; a < b; ++a)
        for (std::uint64_t c = 0; c < b; ++c) {
          if (a == c) {
            REQUIRE(count[a * b + c] == 0);  // a permutation: distinct digits stay distinct
            continue;
          }
          chi += (count[a * b + c] - expected) * (count[a * b + c] - expected) / expected;
        }
      const double bound = chi_square_quantile_upper(static_cast<double>(b * (b - 1) - 1), 1e-3 / 4);
      INFO(name(r) << ", base " << b << ": χ² = " << chi << " (bound " << bound << ")");
      CHECK(chi < bound);
    }
}

TEST_CASE("Owen's permutations depend on the digits above and the plain ones do not", "[halton][statistics]") {
  // Indices i and i' that differ in digit 0 only (a_1 = 0 for both): with one permutation
  // per position, both second digits are π_1(0), always equal; with Owen's nested
  // scrambling they go through the permutations of two different nodes, independent and
  // uniform, so they agree with probability 1/b. Second digit = ⌊x·b²⌋ mod b, exactly.
  // Binomial z-test over M seeds, family-wise α = 1e-3 over 3 pairs: |z| < 3.99.
  const std::uint64_t M = 20000;
  const std::uint32_t dims[] = {0, 1, 2};
  for (std::uint32_t d : dims) {
    const std::uint64_t b = detail::halton_base(d);
    std::uint64_t equal_owen = 0, equal_permuted = 0;
    for (std::uint64_t s = 0; s < M; ++s) {
      auto second = [&](double x) { return exact_cell(x, b * b) % b; };
      equal_owen += second(detail::halton_owen_value(1, d, s)) == second(detail::halton_owen_value(b - 1 == 1 ? 0 : 2, d, s));
      equal_permuted +=
          second(detail::halton_permuted_value(1, d, s)) == second(detail::halton_permuted_value(b - 1 == 1 ? 0 : 2, d, s));
    }
    const double p = 1.0 / static_cast<double>(b);
    const double z = (static_cast<double>(equal_owen) - M * p) / std::sqrt(M * p * (1 - p));
    INFO("base " << b << ": Owen's second digits agree " << equal_owen << " times of " << M << " (z = " << z << ")");
    CHECK(equal_permuted == M);
    CHECK(std::abs(z) < 3.99);
  }
}

TEST_CASE("Halton patterns are progressive reproducible and checked", "[halton][generators]") {
  const patterns::Halton<3> owen{11, HaltonRandomization::owen, 5};
  const auto a = owen(500, 2), b = owen(500, 2), c = owen(200, 2);
  CHECK(a.points() == b.points());
  CHECK(c.points() == a.points().leftCols(200));
  CHECK(a.points() != owen(500, 3).points());
  // The generator's key: realization r of seed s is the pixel key pixel_seed(s, r)
  // (sequences/seeding.hpp), hashed with each dimension inside the per-value function.
  for (std::size_t i = 0; i < 500; i += 37)
    for (int j = 0; j < 3; ++j)
      CHECK(a.coordinate(j, i) == detail::halton_owen_value(i, 5 + j, detail::pixel_seed(11, 2)));
  // The unrandomized sequence ignores seed and realization.
  const patterns::Halton<2> plain{1, HaltonRandomization::none};
  CHECK(plain(64, 0).points() == patterns::Halton<2>{2, HaltonRandomization::none}(64, 9).points());
  CHECK(plain(64, 0).coordinate(0, 0) == 0.0);
  CHECK_THROWS_AS(plain(0, 0), freqmc::invalid_argument);
  CHECK_THROWS_WITH((patterns::Halton<2>{0, HaltonRandomization::none, 1023}(4, 0)),
                    Catch::Matchers::Contains("1024 dimensions"));
  CHECK_NOTHROW(patterns::Halton<1>{0, HaltonRandomization::owen, 1023}(4, 0));
}

namespace {

/// Fibonacci numbers F_1 = F_2 = 1, …
std::uint64_t fibonacci(int m) {
  std::uint64_t a = 0, b = 1;  // F_0, F_1
  for (int k = 1; k < m; ++k) {
    const std::uint64_t c = a + b;
    a = b;
    b = c;
  }
  return b;
}

/// The residue i·g_j mod N of each point, recovered exactly from an unshifted lattice
/// coordinate x = fl(r/N): r = round(x·N) (|x·N − r| ≤ N·2^-53 < 1/2).
std::uint64_t residue(double x, std::uint64_t N) {
  return static_cast<std::uint64_t>(std::llround(x * static_cast<double>(N))) % N;
}

}  // namespace

TEST_CASE("a rank-1 lattice is closed under addition mod 1", "[lattice]") {
  // x_i + x_j ≡ x_{(i+j) mod N}: checked on the exact residues (each coordinate is
  // r/N rounded once, so r is recovered exactly) and on the doubles within rounding
  // (two roundings of 2^-53 and the sum's).
  auto check = [](const SamplingPattern<2>& p, const char* what) {
    const std::size_t N = p.size();
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t j = 0; j < N; ++j)
        for (int axis = 0; axis < 2; ++axis) {
          const std::size_t k = (i + j) % N;
          INFO(what << ": points " << i << " + " << j);
          REQUIRE((residue(p.coordinate(axis, i), N) + residue(p.coordinate(axis, j), N)) % N ==
                  residue(p.coordinate(axis, k), N));
          double s = p.coordinate(axis, i) + p.coordinate(axis, j);
          if (s >= 1.0) s -= 1.0;
          REQUIRE(torus_distance(s, p.coordinate(axis, k)) <= 3 * 0x1.0p-53);
        }
  };
  check(patterns::FibonacciLattice{}(233), "Fibonacci 233");
  check(patterns::Korobov<2>{}(101), "Korobov 101");
  check(patterns::RankOneLattice<2>{0, false, {3, 250}}(256), "rank-1 (3, 250) mod 256");
  // The first 2^m points of the lattice sequence are a lattice: exact dyadic values, so
  // the set itself is closed under exact addition mod 1.
  const auto s = patterns::LatticeSequence<4>{}(256);
  for (int axis = 0; axis < 4; ++axis) {
    std::set<double> set;
    for (std::size_t i = 0; i < 256; ++i) set.insert(s.coordinate(axis, i));
    for (double x : set)
      for (double y : set) {
        const double z = x + y >= 1.0 ? x + y - 1.0 : x + y;  // exact: multiples of 2^-8
        REQUIRE(set.count(z) == 1);
      }
  }
}

TEST_CASE("a lattice's spectrum is the indicator of its dual lattice and a shift keeps its modulus",
          "[lattice][spectrum]") {
  // Ŝ(k) = 1 when k·g ≡ 0 (mod N), else 0 (brute-force dual test on the grid). The
  // coordinates are r/N rounded (≤ 2^-53 each), which moves each phase by at most
  // 2π‖k‖₁·2^-53; plus the evaluator's 1e-13. A shifted lattice has the same |Ŝ(k)|.
  auto check = [](const SamplingPattern<2>& p, const SamplingPattern<2>& shifted, std::uint64_t N, std::uint64_t g0,
                  std::uint64_t g1, const char* what) {
    const std::int64_t K = 40;
    const Spectrum<2> s = direct_spectrum(p, FrequencyGrid<2>(K)), t = direct_spectrum(shifted, FrequencyGrid<2>(K));
    const auto n = static_cast<std::int64_t>(N);
    int dual = 0;
    for (std::size_t f = 0; f < s.size(); ++f) {
      const Frequency<2> k = s.grid().frequency(f);
      const std::int64_t dot = ((k[0] * static_cast<std::int64_t>(g0) + k[1] * static_cast<std::int64_t>(g1)) % n + n) % n;
      const double expected = dot == 0 ? 1.0 : 0.0;
      dual += dot == 0;
      const double tolerance = 1e-13 + 2 * M_PI * (std::abs(k[0]) + std::abs(k[1])) * 0x1.0p-53 * 2;
      INFO(what << ": k = (" << k[0] << ", " << k[1] << ")");
      REQUIRE(std::abs(s[f] - expected) <= tolerance);
      REQUIRE(std::abs(std::abs(t[f]) - expected) <= tolerance);
    }
    CHECK(dual > 1);  // the grid reaches dual vectors beyond k = 0
  };
  check(patterns::FibonacciLattice{}(144), patterns::FibonacciLattice{5, true}(144, 3), 144, 1, 89, "Fibonacci 144");
  const std::uint64_t a = patterns::korobov_multiplier(127, 2);
  check(patterns::Korobov<2>{}(127), patterns::Korobov<2>{8, true}(127, 1), 127, 1, a, "Korobov 127");
  check(patterns::RankOneLattice<2>{0, false, {5, 37}}(60), patterns::RankOneLattice<2>{1, true, {5, 37}}(60, 0), 60, 5,
        37, "rank-1 (5, 37) mod 60");

  // 3-D: the first 512 points of the lattice sequence, g = z mod 512 (z from the
  // published vector), and a shifted copy.
  const auto p = patterns::LatticeSequence<3>{}(512), q = patterns::LatticeSequence<3>{4, true}(512, 2);
  const Spectrum<3> s = direct_spectrum(p, FrequencyGrid<3>(12)), t = direct_spectrum(q, FrequencyGrid<3>(12));
  int dual = 0;
  for (std::size_t f = 0; f < s.size(); ++f) {
    const Frequency<3> k = s.grid().frequency(f);
    std::int64_t dot = 0;
    for (int j = 0; j < 3; ++j) dot += k[j] * static_cast<std::int64_t>(detail::kEmbeddedLatticeVector[j] % 512);
    const double expected = ((dot % 512) + 512) % 512 == 0 ? 1.0 : 0.0;
    dual += expected == 1.0;
    INFO("k = (" << k[0] << ", " << k[1] << ", " << k[2] << ")");
    REQUIRE(std::abs(s[f] - expected) <= 1e-13);  // dyadic points: exact phases
    REQUIRE(std::abs(std::abs(t[f]) - expected) <= 1e-13 + 2 * M_PI * 36 * 0x1.0p-53);
  }
  CHECK(dual > 1);
}

TEST_CASE("the Fibonacci lattice's Zaremba index is F_{m-2}", "[lattice]") {
  // ρ = min over dual vectors k ≠ 0 of max(1,|k_1|)·max(1,|k_2|) (Zaremba 1966; the
  // Fibonacci lattice F_m has ρ = F_{m−2}, Sloan & Joe 1994 §5). Brute force over
  // k_2 ∈ [−N, N]: k_1 ≡ −k_2·F_{m−1} (mod N), at its two smallest absolute values.
  for (int m = 4; m <= 24; ++m) {
    const std::uint64_t N = fibonacci(m);
    const auto p = patterns::FibonacciLattice{}(N);
    const std::uint64_t g = residue(p.coordinate(1, 1), N);  // the generator, from the points
    REQUIRE(g == fibonacci(m - 1));
    const auto n = static_cast<std::int64_t>(N);
    std::int64_t rho = n;  // k = (N, 0)
    for (std::int64_t k2 = -n; k2 <= n; ++k2) {
      if (k2 == 0) continue;
      const std::int64_t r = ((-k2 * static_cast<std::int64_t>(g)) % n + n) % n;
      for (std::int64_t k1 : {r, r - n}) rho = std::min(rho, std::max<std::int64_t>(1, std::abs(k1)) * std::abs(k2));
    }
    INFO("m = " << m << ", N = " << N);
    CHECK(static_cast<std::uint64_t>(rho) == fibonacci(m - 2));
  }
  CHECK_THROWS_WITH(patterns::FibonacciLattice{}(100), Catch::Matchers::Contains("89 and 144"));
  CHECK_THROWS_AS(patterns::FibonacciLattice{}(0), freqmc::invalid_argument);
}

TEST_CASE("the Korobov multiplier minimizes P_2 and the Korobov lattice is (1 a a^2 …) mod N", "[lattice]") {
  // Independent P_2: fractional parts {i·a^j/N} computed directly, B_2 in long double,
  // over every a coprime with N; the chosen a must attain the minimum (to 1e-12).
  auto p2 = [](std::uint64_t N, std::uint64_t a, int dim) {
    constexpr long double kPi = 3.141592653589793238462643383279502884L;
    long double sum = 0;
    for (std::uint64_t i = 0; i < N; ++i) {
      long double product = 1;
      std::uint64_t g = 1;
      for (int j = 0; j < dim; ++j) {
        const long double x = static_cast<long double>(i * g % N) / N;
        product *= 1 + 2 * kPi * kPi * (x * x - x + 1.0L / 6);
        g = g * a % N;
      }
      sum += product;
    }
    return static_cast<double>(sum / N - 1);
  };
  for (const auto& [N, dim] : std::vector<std::pair<std::uint64_t, int>>{{61, 2}, {128, 2}, {101, 3}, {210, 4}}) {
    const std::uint64_t chosen = patterns::korobov_multiplier(N, dim);
    double best = HUGE_VAL;
    for (std::uint64_t a = 1; a < N; ++a)
      if (std::gcd(a, N) == 1) best = std::min(best, p2(N, a, dim));
    INFO("N = " << N << ", dimension " << dim << ": a = " << chosen);
    CHECK(std::gcd(chosen, N) == 1);
    CHECK(p2(N, chosen, dim) <= best * (1 + 1e-12));
  }
  const auto p = patterns::Korobov<3>{0, false, 7}(50);
  for (std::size_t i = 0; i < 50; ++i) {
    CHECK(residue(p.coordinate(0, i), 50) == i % 50);
    CHECK(residue(p.coordinate(1, i), 50) == i * 7 % 50);
    CHECK(residue(p.coordinate(2, i), 50) == i * 49 % 50);
  }
  CHECK(detail::korobov_component(7, 5, 50) == 16807 % 50);
  CHECK_THROWS_WITH((patterns::Korobov<2>{0, false, 10}(50)), Catch::Matchers::Contains("coprime"));
  CHECK_THROWS_WITH(patterns::korobov_multiplier(1u << 20, 2), Catch::Matchers::Contains("pass a multiplier"));
  CHECK_THROWS_AS(patterns::Korobov<2>{}(0), freqmc::invalid_argument);
}

TEST_CASE("a shifted lattice is the Cranley–Patterson shift of the lattice bit for bit", "[lattice][shift]") {
  const patterns::Korobov<2> plain{0, false, 76};
  const patterns::Korobov<2> shifted{42, true, 76};
  const patterns::CranleyPatterson<patterns::Korobov<2>> wrapped{plain, 42};
  for (std::uint64_t r : {0ull, 1ull, 99ull}) CHECK(shifted(377, r).points() == wrapped(377, r).points());
  CHECK(shifted(377, 0).points() != shifted(377, 1).points());
  // The per-value function agrees with the generator.
  const auto u = wrapped.shift(5);
  const auto p = shifted(377, 5);
  for (std::size_t i = 0; i < 377; i += 13) {
    CHECK(p.coordinate(0, i) == detail::rank1_lattice_value(i, 1, 377, u[0]));
    CHECK(p.coordinate(1, i) == detail::rank1_lattice_value(i + 377 * 1000, 76, 377, u[1]));  // index mod N
  }
}

TEST_CASE("the lattice sequence is progressive and a rank-1 lattice at every power of two", "[lattice]") {
  // Point i is frac(φ_2(i)·z): its first 2^m points are {k·z/2^m mod 1 : k < 2^m} as a
  // set (k = the m-bit reversal of i), exactly.
  const auto s = patterns::LatticeSequence<5>{}(1u << 12);
  for (int m : {0, 1, 4, 10, 12}) {
    const std::uint64_t N = std::uint64_t{1} << m;
    for (std::uint64_t i = 0; i < N; ++i) {
      std::uint64_t k = 0;
      for (int bit = 0; bit < m; ++bit) k |= ((i >> bit) & 1u) << (m - 1 - bit);
      for (int j = 0; j < 5; ++j)
        REQUIRE(s.coordinate(j, i) ==
                static_cast<double>(k * detail::kEmbeddedLatticeVector[j] % N) / static_cast<double>(N));
    }
  }
  CHECK(patterns::LatticeSequence<5>{}(100).points() == s.points().leftCols(100));
  // first_dimension offsets into the vector; a shift is reproducible and per realization.
  const auto t = patterns::LatticeSequence<2>{0, false, 3598}(8);
  CHECK(t.coordinate(1, 1) == 0.5);  // z_3599 is odd
  CHECK(t.coordinate(0, 2) == static_cast<double>(detail::kEmbeddedLatticeVector[3598] % 4) / 4.0);
  const patterns::LatticeSequence<2> shifted{7, true};
  CHECK(shifted(64, 1).points() == shifted(64, 1).points());
  CHECK(shifted(64, 1).points() != shifted(64, 2).points());
  CHECK(detail::lattice_sequence_value(3, 2, 99) == detail::lattice_sequence_value(3, 2, 99));
  CHECK_THROWS_WITH((patterns::LatticeSequence<2>{0, false, 3599}(8)), Catch::Matchers::Contains("3600 dimensions"));
}

TEST_CASE("shifted lattices and randomized Halton integrate without bias", "[lattice][halton][statistics]") {
  // E[Σ w_i f(x_i)] = ∫f when every point is uniform: shifted lattices (Δ uniform),
  // Owen-scrambled and permuted Halton. A disk (discontinuous: errors of a few 1e-3) and,
  // in 3-D, f(x) = exp(x_0 + 2x_1 − x_2), not periodic, with
  // ∫f = (e − 1)·(e² − 1)/2·(1 − 1/e); 4000 realizations each; z-test of the mean error
  // with the sample standard error. Family-wise α = 1e-3 over 8 tests: |z| < 3.73.
  const integrands::Disk disk(Point<2>(0.4, 0.55), 0.3);
  const auto exponential = integrands::callable<3>([](const Point<3>& x) { return std::exp(x[0] + 2 * x[1] - x[2]); },
                                            std::expm1(1.0) * std::expm1(2.0) / 2 * -std::expm1(-1.0));
  const std::size_t M = 4000;
  auto test = [&](const auto& generator, std::size_t N, const auto& f, const char* what) {
    RunningMoments e;
    for (std::size_t r = 0; r < M; ++r) e.add(integration_error(generator(N, r), f));
    const double z = e.mean() / e.standard_error();
    INFO(what << ": mean error " << e.mean() << " ± " << e.standard_error() << ", z = " << z);
    CHECK(e.standard_error() > 0);
    CHECK(std::abs(z) < 3.73);
  };
  test(patterns::FibonacciLattice{1, true}, 89, disk, "shifted Fibonacci 89");
  test(patterns::Korobov<2>{2, true, 0}, 128, disk, "shifted Korobov 128");
  test(patterns::LatticeSequence<2>{3, true}, 100, disk, "shifted lattice sequence, 100 points");
  test(patterns::Halton<2>{4, HaltonRandomization::owen}, 100, disk, "Owen–Halton 100");
  test(patterns::Halton<2>{5, HaltonRandomization::permutation}, 100, disk, "permuted Halton 100");
  test(patterns::Korobov<3>{6, true, 0}, 101, exponential, "shifted Korobov 101, 3-D exponential");
  test(patterns::LatticeSequence<3>{7, true}, 64, exponential, "shifted lattice sequence 64, 3-D exponential");
  test(patterns::Halton<3>{8, HaltonRandomization::owen}, 64, exponential, "Owen–Halton 64, 3-D exponential");
}
