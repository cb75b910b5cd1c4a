// SPDX-License-Identifier: MIT
// integrands: each family's value, integral, Fourier coefficients and tail bound
// against independent computations.
#include <freqmc/freqmc.hpp>

#include <Eigen/Cholesky>  // the reference solvers
#include <Eigen/Eigenvalues>

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <vector>

#include "oracle.hpp"

using namespace freqmc;
using cld = std::complex<long double>;

namespace {

/// f̂(k) by the M^Dim-point trapezoid rule on f itself. For a smooth periodic f its
/// error is the aliasing Σ_{m≠0} f̂(k + mM) (the revised sampling theorem, in reverse).
template <int Dim, class F>
std::complex<double> trapezoid_coefficient(const F& f, const Frequency<Dim>& k, int M) {
  oracle::LongSum re, im;
  std::array<int, Dim> idx{};
  long double count = 1;
  for (int j = 0; j < Dim; ++j) count *= M;
  for (;;) {
    Point<Dim> x;
    long double t = 0;
    for (int j = 0; j < Dim; ++j) {
      x[j] = static_cast<double>(idx[j]) / M;
      t += oracle::turns(k[j], x[j]);
    }
    const long double v = f(x), a = 2.0L * oracle::kPi * t;
    re.add(v * std::cos(a) / count);
    im.add(-v * std::sin(a) / count);
    int j = 0;
    while (j < Dim && idx[j] == M - 1) idx[j++] = 0;
    if (j == Dim) break;
    ++idx[j];
  }
  return {static_cast<double>(re.value()), static_cast<double>(im.value())};
}

/// Σ_{K < ‖k‖∞ ≤ K2} |f̂(k)| by brute force.
template <int Dim, class F>
double brute_tail(const F& f, std::int64_t K, std::int64_t K2) {
  const FrequencyGrid<Dim> g(K2);
  oracle::LongSum s;
  for (std::size_t flat = 0; flat < g.size(); ++flat) {
    const auto k = g.frequency(flat);
    if (max_norm<Dim>(k) > K) s.add(std::abs(f.coefficient(k)));
  }
  return static_cast<double>(s.value());
}

long double bessel_j1_oracle(long double x) {
  // J_1(x) = (1/2π) ∫_{−π}^{π} cos(τ − x sin τ) dτ: the trapezoid rule on this periodic
  // integrand converges geometrically once the point count exceeds x (error ~ J_M(x)).
  const int M = 2 * (static_cast<int>(x) + 60);
  oracle::LongSum s;
  for (int m = 0; m < M; ++m) {
    const long double t = -oracle::kPi + 2 * oracle::kPi * m / M;
    s.add(std::cos(t - x * std::sin(t)));
  }
  return s.value() / M;
}

}  // namespace

TEST_CASE("J1 is within 1e-15 of its envelope from 0 to 5000", "[bessel]") {
  // The error is measured relative to min(1, √(2/(πx))), the size of J_1 there.
  double worst = 0;
  for (double x = 1e-4; x < 5000; x = x * 1.021 + 0.003) {
    const double scale = std::min(1.0, std::sqrt(2.0 / (M_PI * x)));
    worst = std::max(worst, std::abs(static_cast<double>(detail::bessel_j1(x) - bessel_j1_oracle(x))) / scale);
  }
  CHECK(worst <= 1e-15);
  CHECK(detail::bessel_j1(0.0) == 0.0);
  CHECK(detail::bessel_j1(-3.0) == -detail::bessel_j1(3.0));
}

TEST_CASE("trigonometric polynomials: values, coefficients, integral, exact tail", "[trigonometric]") {
  const auto f = integrands::TrigonometricPolynomial<2>::random(6, 99, 0.25);
  CHECK(f.integral() == 0.25);
  CHECK(f.band() == 6);
  CHECK(std::abs(f.l1_norm() - 1.25) <= 1e-15);
  // f(x) = Σ_k f̂(k) e^{2πik·x} in long double over the whole band.
  const RandomStream s(1, 0, 0);
  for (int trial = 0; trial < 20; ++trial) {
    const Point<2> x(s.uniform(2 * trial), s.uniform(2 * trial + 1));
    oracle::LongSum sum;
    for (std::size_t flat = 0; flat < FrequencyGrid<2>(6).size(); ++flat) {
      const auto k = FrequencyGrid<2>(6).frequency(flat);
      const std::complex<double> c = f.coefficient(k);
      const long double a = 2 * oracle::kPi * (oracle::turns(k[0], x[0]) + oracle::turns(k[1], x[1]));
      sum.add(c.real() * std::cos(a) - c.imag() * std::sin(a));
    }
    CHECK(std::abs(f(x) - static_cast<double>(sum.value())) <= 1e-15);
  }
  // Hermitian coefficients; zero outside the band; the tail is exact.
  CHECK(f.coefficient({-2, 3}) == std::conj(f.coefficient({2, -3})));
  CHECK(f.coefficient({7, 0}) == 0.0);
  CHECK(f.tail_bound(6) == 0.0);
  for (std::int64_t K : {0, 1, 3, 5}) {
    const double brute = brute_tail<2>(f, K, 6);
    CHECK(f.tail_bound(K) >= brute);
    CHECK(f.tail_bound(K) <= brute * (1 + 1e-11) + 1e-300);
  }
  // Terms given twice, as k and −k, add up.
  const integrands::TrigonometricPolynomial<1> g(0.0, {{{2}, {0.5, 0.0}}, {{-2}, {0.25, 0.25}}});
  CHECK(g.coefficient({2}) == std::complex<double>(0.75, -0.25));
  CHECK_THROWS_AS((integrands::TrigonometricPolynomial<1>(0.0, {{{0}, {1.0, 0.0}}})), freqmc::invalid_argument);
  CHECK_THROWS_AS((integrands::TrigonometricPolynomial<1>(std::nan(""), {})), freqmc::invalid_argument);
}

TEST_CASE("power-law spectra: |f̂(k)| = |k|^-α, and the ℓ1 norm diverges exactly when α ≤ Dim",
          "[power_law]") {
  const auto f = integrands::power_law<2>(1.5, 24, 5, 2.0);
  for (Frequency<2> k : std::vector<Frequency<2>>{{1, 0}, {3, 4}, {-5, 12}, {0, -24}}) {
    const double r = std::hypot(double(k[0]), double(k[1]));
    CHECK(std::abs(f.coefficient(k)) == Approx(2.0 * std::pow(r, -1.5)).epsilon(1e-14));
  }
  CHECK(f.coefficient({17, 17}) == 0.0);  // |k| = 24.04 > 24
  CHECK(f.coefficient({0, 0}) == 0.0);
  // ℓ1 over the disk of radius C grows like C^{Dim−α} when α < Dim, like log C at
  // α = Dim, and converges when α > Dim (Σ over the disk ≈ ∫ 2πr·r^{−α} dr): quadrupling
  // C multiplies it by 4^{Dim−α} = 4 (α = 1, Dim = 2), adds 2π·ln 4 ≈ 8.7 (α = 2), and
  // adds only the shrinking tail (α = 3).
  auto l1 = [](double alpha, std::int64_t C) { return integrands::power_law<2>(alpha, C, 1).l1_norm(); };
  CHECK(l1(1.0, 256) / l1(1.0, 64) == Approx(4.0).epsilon(0.02));
  CHECK(l1(2.0, 256) - l1(2.0, 64) == Approx(2 * M_PI * std::log(4.0)).epsilon(0.02));
  // α = 3: the tail beyond C is about 2π/C; from 64 to 256 it moves by 2π(1/64 − 1/256).
  CHECK(l1(3.0, 256) - l1(3.0, 64) == Approx(2 * M_PI * (1.0 / 64 - 1.0 / 256)).epsilon(0.05));
  CHECK_THROWS_AS(integrands::power_law<1>(1.0, 0, 1), freqmc::invalid_argument);
}

TEST_CASE("periodized Gaussians: value, coefficients, integral and a rigorous tail", "[gaussian]") {
  Eigen::Matrix2d cov;
  cov << 0.004, 0.0015, 0.0015, 0.002;  // anisotropic and rotated
  const integrands::Gaussian<2> g(Point<2>(0.9, 0.05), cov);  // wraps around both seams
  CHECK(g.integral() == Approx(2 * M_PI * std::sqrt(cov.determinant())).epsilon(1e-15));
  // The M×M trapezoid of f is the coefficient up to f̂(k ± M) < e^{-2π²·0.0012·64²} ≈ 1e-42.
  for (Frequency<2> k : std::vector<Frequency<2>>{{0, 0}, {1, 0}, {3, -2}, {-7, 5}, {10, 10}})
    CHECK(std::abs(g.coefficient(k) - trapezoid_coefficient<2>(g, k, 64)) <= 1e-15);
  const auto wide = integrands::Gaussian<1>::isotropic(Point<1>(0.3), 0.5);  // evaluated by its series
  const auto narrow = integrands::Gaussian<1>::isotropic(Point<1>(0.3), 0.02);  // by images
  for (Frequency<1> k : std::vector<Frequency<1>>{{0}, {1}, {2}, {-5}}) {
    CHECK(std::abs(wide.coefficient(k) - trapezoid_coefficient<1>(wide, k, 64)) <= 1e-15);
    CHECK(std::abs(narrow.coefficient(k) - trapezoid_coefficient<1>(narrow, k, 512)) <= 1e-15);
  }
  // The tail bound holds, and for a diagonal covariance it is tight within a factor 2
  // (its only slack is the integral that replaces the 1-D tail sum).
  const auto iso = integrands::Gaussian<3>::isotropic(Point<3>(0.5, 0.5, 0.5), 0.08);
  for (std::int64_t K : {0, 1, 2, 4, 6}) {
    INFO("K = " << K);
    const double brute2 = brute_tail<2>(g, K, 40), brute3 = brute_tail<3>(iso, K, 14);
    CHECK(g.tail_bound(K) >= brute2);
    CHECK(iso.tail_bound(K) >= brute3);
    CHECK(iso.tail_bound(K) <= 2 * brute3 + 1e-300);
  }
  CHECK(g.tail_bound(12) < g.tail_bound(6));
  CHECK_THROWS_AS(integrands::Gaussian<1>::isotropic(Point<1>(1.0), 0.1), freqmc::invalid_argument);
  CHECK_THROWS_AS(integrands::Gaussian<1>::isotropic(Point<1>(0.5), 0.0), freqmc::invalid_argument);
  Eigen::Matrix2d indefinite;
  indefinite << 1, 2, 2, 1;
  CHECK_THROWS_AS(integrands::Gaussian<2>(Point<2>(0.5, 0.5), indefinite), freqmc::invalid_argument);
}

TEST_CASE("2-D eigenvalues and Cholesky factors in closed form agree with Eigen's solvers", "[gaussian]") {
  // Against Eigen's SelfAdjointEigenSolver and LLT (a few ulps of ‖Σ‖ each) on random
  // symmetric positive-definite matrices and ill-conditioned ones (condition up to 1e12):
  // λ_max within 8u·λ_max, λ_min within 8u·λ_max + (Eigen's own) 8u·‖Σ‖, the inverse within
  // 8u·cond·‖Σ⁻¹‖, the Cholesky diagonal within 8u·cond·‖Σ‖^½. Relative to itself, the
  // closed form's λ_min is checked by λ_min·λ_max = det within 8u, det = ad − b² from
  // long-double error-free products (each product's remainder is exact in 64 bits: the
  // reference errs by 2^-64 relative, whatever the cancellation).
  const double u = 0x1.0p-53;
  const RandomStream s(77, 0, 0);
  for (std::uint64_t t = 0; t < 2000; ++t) {
    const double angle = s.uniform(3 * t), big = std::exp2(40.0 * s.uniform(3 * t + 1) - 20.0);
    const double ratio = std::exp2(-40.0 * s.uniform(3 * t + 2));  // λ_min/λ_max ∈ [1e-12, 1]
    const double c = std::cos(angle), sn = std::sin(angle);
    Eigen::Matrix2d m;
    m << big * (c * c + ratio * sn * sn), big * (1.0 - ratio) * c * sn, big * (1.0 - ratio) * c * sn,
        big * (sn * sn + ratio * c * c);
    const auto range = detail::symmetric_eigenvalue_range<2>(m);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(m, Eigen::EigenvaluesOnly);
    const double norm = m.cwiseAbs().maxCoeff() * 2.0;
    INFO("t = " << t << ", λ = " << range[0] << ", " << range[1]);
    CHECK(std::abs(range[1] - eigen.eigenvalues().maxCoeff()) <= 8 * u * range[1]);
    CHECK(std::abs(range[0] - eigen.eigenvalues().minCoeff()) <= 8 * u * (range[1] + norm));
    const long double ad = static_cast<long double>(m(0, 0)) * m(1, 1), bb = static_cast<long double>(m(1, 0)) * m(1, 0);
    const long double ad_rest = std::fma(static_cast<long double>(m(0, 0)), static_cast<long double>(m(1, 1)), -ad);
    const long double bb_rest = std::fma(static_cast<long double>(m(1, 0)), static_cast<long double>(m(1, 0)), -bb);
    const long double det = (ad - bb) + (ad_rest - bb_rest);
    CHECK(std::abs(static_cast<long double>(range[0]) * range[1] - det) <= 8 * u * std::abs(det) + 1e-300L);
    const detail::CholeskyFactor<2> chol(m);
    const Eigen::LLT<Eigen::Matrix2d> llt(m);
    REQUIRE(chol.positive_definite == (llt.info() == Eigen::Success));
    if (!chol.positive_definite) continue;
    const Eigen::Matrix2d inverse = llt.solve(Eigen::Matrix2d::Identity());
    const double cond = range[1] / range[0];
    CHECK((chol.inverse - inverse).cwiseAbs().maxCoeff() <= 8 * u * cond * inverse.cwiseAbs().maxCoeff());
    for (int j = 0; j < 2; ++j)
      CHECK(std::abs(chol.diagonal[static_cast<std::size_t>(j)] - llt.matrixLLT()(j, j)) <=
            8 * u * cond * std::sqrt(norm));
  }
  // Not positive definite: a zero, a negative and an indefinite matrix.
  for (const Eigen::Matrix2d& m : {Eigen::Matrix2d(Eigen::Matrix2d::Zero()), Eigen::Matrix2d(-Eigen::Matrix2d::Identity()),
                                   Eigen::Matrix2d((Eigen::Matrix2d() << 1.0, 2.0, 2.0, 1.0).finished())}) {
    CHECK_FALSE(detail::CholeskyFactor<2>(m).positive_definite);
    CHECK(detail::symmetric_eigenvalue_range<2>(m)[0] <= 0.0);
  }
}

/// The 3-D and 4-D eigenvalue range (Jacobi) and Cholesky factor against Eigen's solvers.
template <int Dim>
void check_decompositions_against_eigen(std::uint64_t seed) {
  using Matrix = Eigen::Matrix<double, Dim, Dim>;
  const double u = 0x1.0p-53;
  const RandomStream s(seed, 0, Dim);
  std::uint64_t next = 0;
  for (int t = 0; t < 500; ++t) {
    // Σ = Q diag(λ) Qᵀ, Q orthogonal (the eigenvectors of a random symmetric matrix),
    // λ log-uniform over [1e-12, 1]·scale, so conditions reach 1e12.
    Matrix r;
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j <= i; ++j) r(i, j) = r(j, i) = 2.0 * s.uniform(next++) - 1.0;
    const Eigen::SelfAdjointEigenSolver<Matrix> basis(r);
    const double scale = std::exp2(40.0 * s.uniform(next++) - 20.0);
    Matrix lambda = Matrix::Zero();
    for (int j = 0; j < Dim; ++j) lambda(j, j) = scale * std::exp2(-40.0 * s.uniform(next++));
    const Matrix m = basis.eigenvectors() * lambda * basis.eigenvectors().transpose();
    const Matrix sym = (m + m.transpose()) * 0.5;
    const auto range = detail::symmetric_eigenvalue_range<Dim>(sym);
    const Eigen::SelfAdjointEigenSolver<Matrix> eigen(sym, Eigen::EigenvaluesOnly);
    const double norm = sym.cwiseAbs().maxCoeff() * Dim;
    INFO("Dim = " << Dim << ", t = " << t << ", λ = " << range[0] << ", " << range[1]);
    CHECK(std::abs(range[1] - eigen.eigenvalues().maxCoeff()) <= 8 * Dim * u * norm);
    CHECK(std::abs(range[0] - eigen.eigenvalues().minCoeff()) <= 8 * Dim * u * norm);
    const detail::CholeskyFactor<Dim> chol(sym);
    const Eigen::LLT<Matrix> llt(sym);
    REQUIRE(chol.positive_definite == (llt.info() == Eigen::Success));
    if (!chol.positive_definite) continue;
    const Matrix inverse = llt.solve(Matrix::Identity());
    const double cond = eigen.eigenvalues().maxCoeff() / eigen.eigenvalues().minCoeff();
    CHECK((chol.inverse - inverse).cwiseAbs().maxCoeff() <= 8 * Dim * u * cond * inverse.cwiseAbs().maxCoeff());
    for (int j = 0; j < Dim; ++j)
      CHECK(std::abs(chol.diagonal[static_cast<std::size_t>(j)] - llt.matrixLLT()(j, j)) <=
            8 * Dim * u * cond * std::sqrt(norm));
  }
  // Not positive definite: zero, negative definite, and indefinite with λ_min = −1
  // exactly ([[1, 2], [2, 1]] in the leading block, 1 elsewhere).
  Matrix indefinite = Matrix::Identity();
  indefinite(0, 1) = indefinite(1, 0) = 2.0;
  for (const Matrix& m : {Matrix(Matrix::Zero()), Matrix(-Matrix::Identity()), indefinite})
    CHECK_FALSE(detail::CholeskyFactor<Dim>(m).positive_definite);
  CHECK(detail::symmetric_eigenvalue_range<Dim>(Matrix(-Matrix::Identity()))[0] == -1.0);
  CHECK(detail::symmetric_eigenvalue_range<Dim>(indefinite)[0] == Approx(-1.0).epsilon(1e-15));
  CHECK(detail::symmetric_eigenvalue_range<Dim>(indefinite)[1] == Approx(3.0).epsilon(1e-15));
}

TEST_CASE("3-D and 4-D eigenvalues (Jacobi) and Cholesky factors agree with Eigen's solvers", "[gaussian]") {
  check_decompositions_against_eigen<3>(78);
  check_decompositions_against_eigen<4>(79);
}

TEST_CASE("boxes and steps: exact coefficients, f at the jumps, no tail bound", "[step]") {
  const integrands::Box box(0.8, 0.15);  // wraps through 0
  CHECK(box.integral() == Approx(0.35).epsilon(1e-15));
  CHECK(box(Point<1>(0.8)) == 1.0);  // [a, b): closed at a
  CHECK(box(Point<1>(0.15)) == 0.0);
  CHECK(box(Point<1>(0.0)) == 1.0);
  CHECK(box(Point<1>(0.5)) == 0.0);
  // f̂(k) = ∫_a^{b+1} e^{−2πikx} dx = (e^{−2πika} − e^{−2πikb})/(2πik), in long double.
  for (std::int64_t k : {1, -1, 2, 17, -1000, 999999}) {
    const long double ta = oracle::turns(k, 0.8), tb = oracle::turns(k, 0.15);
    const cld ea = std::polar(1.0L, -2 * oracle::kPi * ta), eb = std::polar(1.0L, -2 * oracle::kPi * tb);
    const cld expected = (ea - eb) / cld(0.0L, 2 * oracle::kPi * k);
    const std::complex<double> got = box.coefficient({k});
    CHECK(std::abs(cld(got.real(), got.imag()) - expected) <= 1e-16L / std::abs(static_cast<long double>(k)));
  }
  const auto h = integrands::step(0.25);
  CHECK(h.integral() == 0.75);
  CHECK(h(Point<1>(0.0)) == 0.0);
  CHECK(h(Point<1>(detail::kBelowOne)) == 1.0);
  STATIC_REQUIRE(!has_tail_bound_v<integrands::Box>);
  CHECK_THROWS_AS(integrands::Box(0.5, 0.5), freqmc::invalid_argument);
  CHECK_THROWS_AS(integrands::Box(0.0, 1.0), freqmc::invalid_argument);
  CHECK_THROWS_AS(integrands::Box(1.0, 0.5), freqmc::invalid_argument);
}

TEST_CASE("the disk's coefficients match a quadrature of its definition", "[disk]") {
  // f̂(k) = ∫∫_disk e^{−2πik·x}: over chords, with y = r sin φ the chord half-length is
  // r cos φ and f̂(k) = e^{−2πik·c} ∫_{−π/2}^{π/2} e^{−2πi k_y r sin φ} · g(r cos φ) r cos φ dφ,
  // g(h) = sin(2π k_x h)/(π k_x) (2h when k_x = 0); a smooth integrand, Gauss–Legendre
  // of 200 nodes is exact to rounding for |k| r ≤ 10.
  const integrands::Disk disk(Point<2>(0.95, 0.3), 0.3);
  const auto rule = patterns::gauss_legendre(200);
  for (Frequency<2> k : std::vector<Frequency<2>>{{0, 0}, {1, 0}, {0, 1}, {2, -3}, {-7, 4}, {20, 20}}) {
    oracle::LongSum re, im;
    for (std::size_t i = 0; i < rule.size(); ++i) {
      const long double phi = oracle::kPi * (rule.coordinate(0, i) - 0.5L), r = 0.3L;
      const long double h = r * std::cos(phi), y = r * std::sin(phi);
      const long double chord = k[0] == 0 ? 2 * h : std::sin(2 * oracle::kPi * k[0] * h) / (oracle::kPi * k[0]);
      const long double a = -2 * oracle::kPi * k[1] * y;
      const long double scale = oracle::kPi * rule.weight(i) * chord * r * std::cos(phi);
      re.add(scale * std::cos(a));
      im.add(scale * std::sin(a));
    }
    const long double tc = oracle::turns(k[0], 0.95) + oracle::turns(k[1], 0.3);
    const cld expected = cld(re.value(), im.value()) * std::polar(1.0L, -2 * oracle::kPi * tc);
    const std::complex<double> got = disk.coefficient(k);
    INFO("k = (" << k[0] << ", " << k[1] << ")");
    CHECK(std::abs(cld(got.real(), got.imag()) - expected) <= 1e-15L);
  }
  CHECK(disk(Point<2>(0.05, 0.3)) == 1.0);  // across the seam
  CHECK(disk(Point<2>(0.3, 0.3)) == 0.0);
  CHECK_THROWS_AS(integrands::Disk(Point<2>(0.5, 0.5), 0.5), freqmc::invalid_argument);
}

TEST_CASE("separable products multiply values, integrals, coefficients, and the tail is rigorous",
          "[separable]") {
  const auto a = integrands::Gaussian<1>::isotropic(Point<1>(0.2), 0.05);
  const auto b = integrands::TrigonometricPolynomial<1>::random(3, 4, 1.0);
  const auto c = integrands::Gaussian<1>::isotropic(Point<1>(0.7), 0.1);
  const auto f = integrands::separable(a, b, c);
  const Point<3> x(0.21, 0.5, 0.66);
  CHECK(f(x) == Approx(a(Point<1>(0.21)) * b(Point<1>(0.5)) * c(Point<1>(0.66))).epsilon(1e-15));
  CHECK(f.integral() == Approx(a.integral() * b.integral() * c.integral()).epsilon(1e-15));
  CHECK(f.coefficient({2, -1, 3}) == a.coefficient({2}) * b.coefficient({-1}) * c.coefficient({3}));
  for (std::int64_t K : {0, 1, 2, 3, 5}) {
    const double brute = brute_tail<3>(f, K, 12);
    CHECK(f.tail_bound(K) >= brute);
    CHECK(f.tail_bound(K) <= 2 * brute + 1e-300);
  }
  // A step factor removes the bound but keeps the coefficients.
  const auto rough = integrands::separable(a, integrands::step(0.5));
  STATIC_REQUIRE(!has_tail_bound_v<decltype(rough)>);
  CHECK(rough.coefficient({1, 1}) == a.coefficient({1}) * integrands::step(0.5).coefficient({1}));
}

TEST_CASE("any callable with a dimension is an integrand", "[callable]") {
  const auto f = integrands::callable<2>([](const Point<2>& x) { return x[0] * x[1]; }, 0.25);
  STATIC_REQUIRE(is_integrand_v<decltype(f)>);
  STATIC_REQUIRE(has_integral_v<decltype(f)>);
  STATIC_REQUIRE(!has_fourier_coefficients_v<decltype(f)>);
  CHECK(f(Point<2>(0.5, 0.5)) == 0.25);
  // The midpoint rule is exact for the bilinear x·y (up to rounding).
  CHECK(std::abs(integration_error(patterns::regular_grid<2>(64, 0.5), f)) <= 1e-15);
}
