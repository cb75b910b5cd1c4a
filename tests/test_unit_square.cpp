// SPDX-License-Identifier: MIT
// The unit-square test functions of the progressive-sampling papers
// (integrands/unit_square.hpp): values, integrals and Fourier coefficients against
// routes that share nothing with the library's.
//
// References.
//   Triangles: the coefficients of [x + y < 1] and [y < x] for integer k by direct
//   integration (inner integral in y, then ∫_0^1 e^{−2πimx} dx = [m = 0] and
//   ∫_0^1 x e^{−2πimx} dx = i/(2πm)):
//     [x + y < 1]: ([k₀ = 0] − [k₀ = k₁])/(2πik₁) (k₁ ≠ 0), −i/(2πk₀) (k₁ = 0 ≠ k₀);
//     [y < x]:     ([k₀ = 0] − [k₀ = −k₁])/(2πik₁) (k₁ ≠ 0), i/(2πk₀) (k₁ = 0 ≠ k₀).
//   Quarter disk: in polar coordinates (the library slices in x),
//     f̂(k) = ∫_0^{π/2} R² E₁(2πRρ(φ)) dφ, ρ = k₀ cos φ + k₁ sin φ,
//     E₁(z) = ∫_0^1 t e^{−izt} dt = ((1 + iz)e^{−iz} − 1)/z² (its series for |z| < 1/2),
//   in long double, composite 20-point Gauss–Legendre in φ built here; and the four
//   reflections of the quarter disk tile the disk: Σ_{s₀,s₁ = ±1} f̂(s₀k₀, s₁k₁) =
//   R J₁(2πR|k|)/|k| (the disk's transform, Bessel from the library's Disk).
//   Quarter-disk ramp: g(r) = (1/d)∫_a^b [r < s] ds, so f̂_ramp(k) = (1/d)∫_a^b
//   f̂_QD(s)(k) ds, Gauss–Legendre in s over the library's Cartesian quarter-disk
//   coefficients (the ramp's own route is polar with closed-form radial moments); and
//   the reflections again: Σ = (1/d)∫_a^b s J₁(2πs|k|)/|k| ds.
#include <freqmc/freqmc.hpp>
#include <freqmc/integrands/unit_square.hpp>

#include <catch2/catch.hpp>

#include "oracle.hpp"

#include <cmath>
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

using namespace freqmc;
using ld = long double;
using cld = std::complex<long double>;

namespace {

constexpr double kPiD = static_cast<double>(oracle::kPi);  // π rounded to a double
constexpr double kU = 0x1.0p-53;

/// ∫_0^1 t e^{−izt} dt in long double.
cld e1(ld z) {
  if (std::abs(z) < 0.5L) {
    cld sum = 0, power = 1;
    for (int j = 0; j < 30; ++j) {
      sum += power / static_cast<ld>(j + 2);
      power *= cld(0, -z) / static_cast<ld>(j + 1);
    }
    return sum;
  }
  const cld e = std::polar(1.0L, -z);
  return ((cld(1, z)) * e - 1.0L) / (z * z);
}

/// The quarter disk's f̂(k) by the polar route, composite Gauss–Legendre in φ.
cld quarter_disk_polar(ld R, const Frequency<2>& k) {
  static const oracle::GaussLegendre rule(20);
  const ld norm = std::hypot(static_cast<ld>(k[0]), static_cast<ld>(k[1]));
  const int panels = 8 + static_cast<int>(norm * R);
  const ld width = oracle::kPi / 2 / panels;
  cld sum = 0;
  for (int p = 0; p < panels; ++p)
    for (std::size_t j = 0; j < rule.node.size(); ++j) {
      const ld phi = width * (p + rule.node[j]);
      const ld rho = k[0] * std::cos(phi) + k[1] * std::sin(phi);
      sum += rule.weight[j] * width * R * R * e1(2 * oracle::kPi * R * rho);
    }
  return sum;
}

std::complex<double> triangle_closed_form(const Frequency<2>& k, bool lower) {
  const double two_pi = 2 * kPiD;
  if (k[0] == 0 && k[1] == 0) return 0.5;
  if (k[1] == 0) return {0.0, (lower ? 1.0 : -1.0) / (two_pi * static_cast<double>(k[0]))};
  const double numerator = (k[0] == 0 ? 1.0 : 0.0) - (k[0] == (lower ? -k[1] : k[1]) ? 1.0 : 0.0);
  return {0.0, -numerator / (two_pi * static_cast<double>(k[1]))};  // n/(2πi k₁) = −i n/(2πk₁)
}

/// Frequencies up to |k| ≈ 500, both signs, axes, diagonals and generic directions.
std::vector<Frequency<2>> test_frequencies() {
  return {{1, 0},     {0, 1},    {-1, 0},    {1, 1},    {1, -1},  {3, -2},   {7, 7},    {17, 5},
          {-40, 33},  {64, 0},   {0, -64},   {120, -7}, {200, 1}, {-1, 250}, {300, 400}, {353, -353},
          {500, 0},   {0, -500}, {499, 17},  {-211, 452}};
}

}  // namespace

TEST_CASE("unit-square functions: values follow the definitions and wrap periodically", "[unit_square]") {
  const integrands::QuarterDisk disk;
  const integrands::QuarterDiskRamp ramp;
  const integrands::Triangle triangle;
  const integrands::LowerTriangle lower;
  const double r2 = 2.0 / kPiD;
  CHECK(disk({0.0, 0.0}) == 1.0);
  CHECK(disk({std::sqrt(r2) * 0.999, 0.0}) == 1.0);
  CHECK(disk({std::sqrt(r2) * 1.001, 0.0}) == 0.0);
  CHECK(disk({0.6, 0.6}) == 0.0);        // 0.72 > 2/π = 0.6366
  CHECK(disk({1.3, -0.7}) == disk({0.3, 0.3}));
  CHECK(triangle({0.3, 0.69}) == 1.0);
  CHECK(triangle({0.3, 0.71}) == 0.0);
  CHECK(lower({0.5, 0.49}) == 1.0);
  CHECK(lower({0.5, 0.51}) == 0.0);
  CHECK(lower({-0.5, 0.49}) == 1.0);    // −0.5 wraps to 0.5
  CHECK(ramp({0.5, 0.4}) == 1.0);       // r = 0.64
  CHECK(ramp({0.8, 0.0}) == Approx(0.5).margin(4 * kU));
  CHECK(ramp({0.9, 0.1}) == 0.0);
  CHECK(ramp({0.0, 0.85}) == Approx(0.25).margin(4 * kU));
  CHECK_THROWS(integrands::QuarterDisk(0.0));
  CHECK_THROWS(integrands::QuarterDisk(1.5));
  CHECK_THROWS(integrands::QuarterDiskRamp(0.9, 0.7));
  CHECK_THROWS(integrands::QuarterDiskRamp(0.5, 1.1));
  CHECK_THROWS(disk.coefficient({70000, 0}));
  CHECK(std::isinf(disk.tail_bound(3)));
  CHECK(std::isinf(triangle.tail_bound(0)));
  CHECK_THROWS(ramp.tail_bound(-1));
}

TEST_CASE("unit-square functions: integrals against slice and midpoint sums", "[unit_square]") {
  // Exact values: 1/2, 1/2, πR²/4 = 1/2 (R² = 2/π) and π(0.49 + 0.63 + 0.81)/12.
  CHECK(integrands::Triangle().integral() == 0.5);
  CHECK(integrands::LowerTriangle().integral() == 0.5);
  const integrands::QuarterDisk disk;
  CHECK(std::abs(disk.integral() - 0.5) <= 2 * kU);
  const integrands::QuarterDiskRamp ramp;
  CHECK(std::abs(ramp.integral() - 0.505272818452358412519L) <= 2 * kU);  // 1.93π/12
  CHECK(std::abs(ramp.integral() - 0.505273) < 5e-7);                  // funcsamp2D's table

  // The quarter disk by the midpoint rule in y of its chord √(R² − y²) (M rows): the
  // chord is concave and smooth but for the square root at y = R, whose cell errs by at
  // most h·√(2Rh); the smooth cells add M·h³·max|c''|/24 over [0, R − h], ≤ h^{3/2}.
  {
    const int M = 1 << 20;
    const ld h = 1.0L / M, R2 = disk.radius_squared();
    ld sum = 0;
    for (int j = 0; j < M; ++j) {
      const ld y = (j + 0.5L) * h;
      if (y * y < R2) sum += h * std::sqrt(R2 - y * y);
    }
    const double bound = 4.0 * static_cast<double>(std::pow(h, 1.5L));
    CHECK(std::abs(static_cast<double>(sum) - disk.integral()) <= bound);
  }
  // The ramp by the 2-D midpoint rule (M² cells): g is Lipschitz (1/d = 5) with
  // |∂²g| ≤ 1/(d·a) < 8 off the circles r = a, b; the cells a circle crosses (≤ 2M each,
  // a monotone arc) err by ≤ 5h·h², the others by ≤ 8h⁴/12: in all ≤ 20h² + h².
  {
    const int M = 4096;
    const double h = 1.0 / M;
    CompensatedSum sum;
    for (int i = 0; i < M; ++i)
      for (int j = 0; j < M; ++j) sum.add(ramp({(i + 0.5) * h, (j + 0.5) * h}));
    CHECK(std::abs(sum.value() * h * h - ramp.integral()) <= 21 * h * h);
    // ∫f² = π(3a² + 2ab + b²)/24 the same way (g² has Lipschitz constant 10, |∂²g²| < 60).
    CompensatedSum squares;
    for (int i = 0; i < M; ++i)
      for (int j = 0; j < M; ++j) {
        const double v = ramp({(i + 0.5) * h, (j + 0.5) * h});
        squares.add(v * v);
      }
    CHECK(std::abs(squares.value() * h * h - ramp.squared_norm()) <= 50 * h * h);
  }
}

TEST_CASE("unit-square triangles: the edge formula equals the direct integral", "[unit_square]") {
  const integrands::Triangle triangle;
  const integrands::LowerTriangle lower;
  // Edge formula: a few units of 2^-53 times the perimeter (2 + √2) per coefficient.
  const double tol = 16 * kU * (2 + std::sqrt(2.0));
  double worst = 0;
  for (int k0 = -24; k0 <= 24; ++k0)
    for (int k1 = -24; k1 <= 24; ++k1) {
      const Frequency<2> k{k0, k1};
      worst = std::max(worst, std::abs(triangle.coefficient(k) - triangle_closed_form(k, false)));
      worst = std::max(worst, std::abs(lower.coefficient(k) - triangle_closed_form(k, true)));
    }
  for (const auto& k : test_frequencies()) {
    worst = std::max(worst, std::abs(triangle.coefficient(k) - triangle_closed_form(k, false)));
    worst = std::max(worst, std::abs(lower.coefficient(k) - triangle_closed_form(k, true)));
  }
  CHECK(worst <= tol);
  // The two triangles differ: the closed forms are not interchangeable.
  CHECK(std::abs(triangle.coefficient({3, 3}) - lower.coefficient({3, 3})) > 0.01);
}

TEST_CASE("quarter disk: coefficients against the polar route and the disk's Bessel transform", "[unit_square]") {
  for (const double R2 : {2.0 / kPiD, 0.25, 1.0}) {
    const integrands::QuarterDisk disk(R2);
    const double R = disk.radius();
    for (const auto& k : test_frequencies()) {
      const double reach = R * std::hypot(static_cast<double>(k[0]), static_cast<double>(k[1]));
      // The header's accuracy 2^-52·R²(1 + 2π|k|R), with a factor 8 for the reference's own
      // rounding (long double phases of up to 2π·500 rad: below 10^-16).
      const double tol = 8 * 0x1.0p-52 * R2 * (1 + 2 * kPiD * reach);
      const std::complex<double> got = disk.coefficient(k);
      const cld want = quarter_disk_polar(static_cast<ld>(R), k);
      INFO("R² = " << R2 << ", k = (" << k[0] << ", " << k[1] << "), got " << got << ", want "
                   << static_cast<double>(want.real()) << " + " << static_cast<double>(want.imag()) << "i");
      CHECK(std::abs(std::complex<ld>(got.real(), got.imag()) - want) <= tol);
      // Reflections: Σ_{±,±} f̂ = R J₁(2πR|k|)/|k|, the centered disk's coefficient.
      std::complex<double> reflected = 0;
      for (const int s0 : {-1, 1})
        for (const int s1 : {-1, 1}) reflected += disk.coefficient({s0 * k[0], s1 * k[1]});
      if (R < 0.5) {  // the library's Disk takes r < 1/2: the same transform
        const integrands::Disk full({0.0, 0.0}, R);
        CHECK(std::abs(reflected - full.coefficient(k)) <= 4 * tol + 1e-16);
      }
    }
  }
  // A wrong frequency convention (k ↦ −k, the conjugate) is caught: f̂ is not real.
  const integrands::QuarterDisk disk;
  CHECK(std::abs(disk.coefficient({5, 2}) - std::conj(disk.coefficient({5, 2}))) > 1e-3);
}

TEST_CASE("quarter-disk ramp: coefficients as the mean of quarter disks over the ramp's radii", "[unit_square]") {
  const integrands::QuarterDiskRamp ramp;
  const double a = ramp.inner_radius(), b = ramp.outer_radius(), d = b - a;
  for (const auto& k : test_frequencies()) {
    const double norm = std::hypot(static_cast<double>(k[0]), static_cast<double>(k[1]));
    // f̂_QD(s) oscillates in s with bandwidth 2π|k|: on [a, b] ω = π|k|d, so 32 + ω nodes
    // (exact to degree 2n − 1 > 2ω) resolve it.
    const oracle::GaussLegendre rule(32 + static_cast<int>(kPiD * norm * d));
    std::complex<ld> mean = 0;
    ld bessel = 0;
    for (std::size_t j = 0; j < rule.node.size(); ++j) {
      const ld s = a + d * rule.node[j];
      const std::complex<double> q = integrands::QuarterDisk(static_cast<double>(s * s)).coefficient(k);
      mean += rule.weight[j] * std::complex<ld>(q.real(), q.imag());
      bessel += rule.weight[j] * s * freqmc::detail::bessel_j1(static_cast<double>(2 * oracle::kPi * s * norm)) / norm;
    }
    const double tol = 8 * 0x1.0p-52 * b * b * (1 + 2 * kPiD * b * norm);
    const std::complex<double> got = ramp.coefficient(k);
    INFO("k = (" << k[0] << ", " << k[1] << "), got " << got << ", want " << static_cast<double>(mean.real()) << " + "
                 << static_cast<double>(mean.imag()) << "i");
    CHECK(std::abs(std::complex<ld>(got.real(), got.imag()) - mean) <= tol);
    std::complex<double> reflected = 0;
    for (const int s0 : {-1, 1})
      for (const int s1 : {-1, 1}) reflected += ramp.coefficient({s0 * k[0], s1 * k[1]});
    CHECK(std::abs(std::complex<ld>(reflected.real(), reflected.imag()) - bessel) <= 4 * tol + 1e-15);
  }
  // Parseval: the partial sums of |f̂|² over ‖k‖∞ ≤ K stay below ∫f².
  double energy = 0;
  for (int k0 = -16; k0 <= 16; ++k0)
    for (int k1 = -16; k1 <= 16; ++k1) energy += std::norm(ramp.coefficient({k0, k1}));
  CHECK(energy <= ramp.squared_norm());
  CHECK(energy >= 0.97 * ramp.squared_norm());
}

TEST_CASE("unit-square functions: aliasing partial sums converge to the integration error", "[unit_square]") {
  // For N independent uniform points, the sum left out beyond ‖k‖∞ > K,
  // T_K = Σ_{‖k‖∞>K} f̂(k) conj(Ŝ(k)) = (1/N)Σ_i t(x_i) with t = f − f_K (f_K the
  // partial Fourier sum; ∫t = 0), is a mean of N independent bounded values of variance
  // ∫t² = ∫f² − Σ_{‖k‖∞≤K}|f̂|² (Parseval): σ_K² = ∫t²/N. As the project's other
  // statistical checks, a two-sided z-test at |z| ≤ 4.1 (p = 4.1·10^-5 each; 12 tests
  // here, family-wise α = 5·10^-4 < 10^-3). A wrong coefficient adds its error times
  // conj Ŝ(k) (size 1/√N) to the partial sums, against σ_K ≪ 1/√N.
  const std::size_t N = 256;
  const SamplingPattern<2> pattern = patterns::Poisson<2>{7}(N, 3);
  const double slack = 4.1;
  const auto check = [&](const auto& f, const char* name) {
    const std::int64_t K = 48;
    const FrequencyGrid<2> grid(K);
    const Spectrum<2> fk = integrand_spectrum(f, grid);
    const AliasingError alias = aliasing_error(pattern, direct_spectrum(pattern, grid), fk);
    const double error = integration_error(pattern, f);
    for (const std::int64_t band : {std::int64_t{12}, std::int64_t{24}, K}) {
      double energy = 0;
      Frequency<2> k;
      for (std::int64_t k0 = -band; k0 <= band; ++k0)
        for (std::int64_t k1 = -band; k1 <= band; ++k1) {
          k = {k0, k1};
          energy += std::norm(fk(k));
        }
      const double sigma = std::sqrt(std::max(0.0, f.squared_norm() - energy) / static_cast<double>(N));
      INFO(name << ": K = " << band << ", error " << error << ", partial sum "
                << alias.partial_sums[static_cast<std::size_t>(band)] << ", σ_K " << sigma);
      CHECK(std::abs(alias.partial_sums[static_cast<std::size_t>(band)] - error) <= slack * sigma);
    }
  };
  check(integrands::QuarterDisk(), "quarter disk");
  check(integrands::QuarterDiskRamp(), "quarter-disk ramp");
  check(integrands::Triangle(), "triangle");
  check(integrands::LowerTriangle(), "lower triangle");
}

TEST_CASE("unit-square functions are not periodic: their aliasing error says the tail is the boundary's", "[unit_square]") {
  static_assert(!integrand_is_periodic<integrands::QuarterDisk>());
  static_assert(!integrand_is_periodic<integrands::QuarterDiskRamp>());
  static_assert(!integrand_is_periodic<integrands::Triangle>());
  static_assert(!integrand_is_periodic<integrands::LowerTriangle>());
  const auto pattern = patterns::Jittered<2>{2}(64, 0);
  const AliasingError e = aliasing_error(pattern, integrands::QuarterDisk(), FrequencyGrid<2>(8));
  CHECK(e.boundary_tail);
  CHECK(std::string(e.truncation()).find("boundary") != std::string::npos);
}
