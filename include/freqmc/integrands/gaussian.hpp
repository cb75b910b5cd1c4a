// SPDX-License-Identifier: MIT
// freqmc/integrands/gaussian.hpp — the periodized Gaussian, a smooth integrand with
// a closed-form spectrum and a rigorous closed-form tail:
//   f(x) = Σ_{n ∈ Z^Dim} exp(−½ (x − c − n)ᵀ Σ⁻¹ (x − c − n)),
//   I = f̂(0) = (2π)^{Dim/2} √det Σ,   f̂(k) = I · exp(−2π² kᵀΣk) · e^{−2πi k·c}.
// Tail: kᵀΣk ≥ Σ_j a_j k_j² (a_j = Σ_jj when Σ is diagonal, else λ_min(Σ)), so the
// tail is a product-form sum bounded through Σ_{n>K} e^{−b n²} ≤ e^{−b(K+1)²} +
// ∫_{K+1}^∞ e^{−b t²} dt, the integral being √π erfc(√b (K+1))/(2√b), b = 2π² a_j.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/integrands/detail.hpp"

namespace freqmc {
namespace detail {

/// The least and the largest eigenvalue of a symmetric matrix (its lower triangle). In
/// one and two dimensions in closed form, each to a few ulps of itself:
/// λ_max = m + √(h² + b²) (m, h the half sum and half difference of the diagonal) has
/// no cancellation, and λ_min = det/λ_max with det = ad − b² from an fma and the exact
/// rounding error of b² (no cancellation either). In three dimensions and more, by the
/// cyclic Jacobi method (C. G. J. Jacobi 1846; G. H. Golub & C. F. Van Loan, Matrix
/// Computations, 4th ed., §8.5): rotations that zero one off-diagonal entry each, swept
/// until every off-diagonal entry is negligible beside its two diagonal entries, to a
/// few ulps of the matrix norm like any backward-stable solver. Written out rather
/// than taken from Eigen's solvers, whose modules (Eigen/Eigenvalues, Eigen/Cholesky)
/// would cost every program including this header a quarter of a second to compile.
template <int Dim>
std::array<double, 2> symmetric_eigenvalue_range(const Eigen::Matrix<double, Dim, Dim>& m) {
  if constexpr (Dim == 1) {
    return {m(0, 0), m(0, 0)};
  } else if constexpr (Dim == 2) {
    const double a = m(0, 0), d = m(1, 1), b = m(1, 0);
    const double largest = 0.5 * (a + d) + std::hypot(0.5 * (a - d), b);
    const double square = b * b, square_error = std::fma(b, b, -square);
    const double det = std::fma(a, d, -square) - square_error;
    return {largest > 0.0 ? det / largest : std::min(a, d), largest};
  } else {
    double a[std::size_t{Dim}][std::size_t{Dim}];
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j <= i; ++j) a[i][j] = a[j][i] = m(i, j);
    for (int sweep = 0; sweep < 64; ++sweep) {
      bool rotated = false;
      for (int p = 0; p < Dim - 1; ++p)
        for (int q = p + 1; q < Dim; ++q) {
          const double apq = a[p][q];
          // Zero already, or negligible: below 2^-60 of both diagonal entries.
          if (std::abs(apq) <= 0x1.0p-60 * std::min(std::abs(a[p][p]), std::abs(a[q][q]))) {
            a[p][q] = a[q][p] = 0.0;
            continue;
          }
          rotated = true;
          // The rotation (c, s) with t = s/c the smaller root of t² + 2θt − 1 = 0,
          // θ = (a_qq − a_pp)/(2 a_pq) (Golub & Van Loan, Algorithm 8.5.1).
          const double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
          const double t = std::abs(theta) > 0x1.0p+500
                               ? 0.5 / theta  // θ² would overflow; t = 1/(2θ) to within 1/θ²
                               : (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(std::fma(theta, theta, 1.0)));
          const double c = 1.0 / std::sqrt(std::fma(t, t, 1.0)), s = t * c;
          a[p][p] -= t * apq;
          a[q][q] += t * apq;
          a[p][q] = a[q][p] = 0.0;
          for (int r = 0; r < Dim; ++r) {
            if (r == p || r == q) continue;
            const double arp = a[r][p], arq = a[r][q];
            a[r][p] = a[p][r] = c * arp - s * arq;
            a[r][q] = a[q][r] = s * arp + c * arq;
          }
        }
      if (!rotated) break;
    }
    double least = a[0][0], largest = a[0][0];
    for (int j = 1; j < Dim; ++j) {
      least = std::min(least, a[j][j]);
      largest = std::max(largest, a[j][j]);
    }
    return {least, largest};
  }
}

/// Cholesky factor Σ = LLᵀ of a symmetric matrix: whether it exists (Σ positive
/// definite), the diagonal of L and Σ⁻¹. In one and two dimensions in closed form
/// (L_00 = √a, L_11 = √(det/a), Σ⁻¹ = [d, −b; −b, a]/det, det as above), beyond by the
/// Cholesky–Banachiewicz recurrence (what Eigen's LLT computes for small matrices,
/// written out for the same reason) and Σ⁻¹ = L⁻ᵀL⁻¹ by two triangular solves a column.
template <int Dim>
struct CholeskyFactor {
  bool positive_definite = false;
  std::array<double, std::size_t{Dim}> diagonal{};
  Eigen::Matrix<double, Dim, Dim> inverse;

  explicit CholeskyFactor(const Eigen::Matrix<double, Dim, Dim>& m) {
    if constexpr (Dim == 1) {
      positive_definite = m(0, 0) > 0.0;
      diagonal[0] = std::sqrt(m(0, 0));
      inverse(0, 0) = 1.0 / m(0, 0);
    } else if constexpr (Dim == 2) {
      const double a = m(0, 0), d = m(1, 1), b = m(1, 0);
      const double square = b * b, square_error = std::fma(b, b, -square);
      const double det = std::fma(a, d, -square) - square_error;
      positive_definite = a > 0.0 && det > 0.0;
      diagonal = {std::sqrt(a), std::sqrt(det / a)};
      inverse(0, 0) = d / det;
      inverse(0, 1) = inverse(1, 0) = -b / det;
      inverse(1, 1) = a / det;
    } else {
      double l[std::size_t{Dim}][std::size_t{Dim}] = {};  // L, lower triangle
      positive_definite = true;
      for (int k = 0; k < Dim && positive_definite; ++k)
        for (int i = k; i < Dim; ++i) {
          double v = m(i, k);
          for (int j = 0; j < k; ++j) v -= l[i][j] * l[k][j];
          if (i > k) {
            l[i][k] = v / l[k][k];
          } else if (v > 0.0) {
            l[k][k] = std::sqrt(v);
          } else {
            positive_definite = false;
            break;
          }
        }
      for (int j = 0; j < Dim; ++j) diagonal[static_cast<std::size_t>(j)] = l[j][j];
      inverse.setZero();
      if (!positive_definite) return;
      for (int c = 0; c < Dim; ++c) {
        double y[std::size_t{Dim}];  // L y = e_c
        for (int i = 0; i < Dim; ++i) {
          double v = i == c ? 1.0 : 0.0;
          for (int j = 0; j < i; ++j) v -= l[i][j] * y[j];
          y[i] = v / l[i][i];
        }
        for (int i = Dim - 1; i >= 0; --i) {  // Lᵀ x = y, x the column c of Σ⁻¹
          double v = y[i];
          for (int j = i + 1; j < Dim; ++j) v -= l[j][i] * inverse(j, c);
          inverse(i, c) = v / l[i][i];
        }
      }
    }
  }
};

}  // namespace detail

namespace integrands {

/// The periodized Gaussian f(x) = Σ_{n ∈ Z^Dim} exp(−½ (x − c − n)ᵀ Σ⁻¹ (x − c − n)):
/// I = (2π)^{Dim/2} √det Σ, f̂(k) = I · exp(−2π² kᵀΣk) · e^{−2πi k·c}, with a rigorous
/// closed-form tail bound.
/// @tparam Dim the dimension.
template <int Dim>
class Gaussian {
 public:
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// A covariance Σ.
  using Matrix = Eigen::Matrix<double, Dim, Dim>;
  /// The most terms one evaluation f(x) may sum (images or Fourier modes, whichever
  /// are fewer): covariances whose evaluation needs more are refused. An isotropic
  /// Gaussian needs at most 9^Dim for any σ; only condition numbers λ_max/λ_min
  /// beyond about 10^8 (Dim = 2) reach the limit.
  static constexpr double max_evaluation_terms = 0x1.0p20;

  /// Center c ∈ [0,1)^Dim and a symmetric positive-definite covariance Σ whose
  /// integral (2π)^{Dim/2} √det Σ is a normal double, whose inverse is finite and
  /// whose evaluation needs at most max_evaluation_terms terms. Σ is scaled by a power
  /// of two 2^e near its largest entry for its eigenvalues, Cholesky factor and inverse
  /// (exact: the results are those of Σ, without intermediate underflow or overflow),
  /// and √det Σ = Π_j L_jj is multiplied with separate exponents.
  /// @param center the center c.
  /// @param covariance Σ.
  /// @pre c ∈ [0,1)^Dim; Σ finite, symmetric within 1e-15 of its largest entry, not zero
  ///      and positive definite (throws freqmc::invalid_argument).
  /// @pre an evaluation needs at most max_evaluation_terms terms, Σ⁻¹ is finite, I is a
  ///      normal double, and (Σ not diagonal) the tail's decay 2π² λ_min is positive
  ///      (throws freqmc::invalid_argument).
  Gaussian(const Point<Dim>& center, const Matrix& covariance) : center_(center), covariance_(covariance) {
    for (int j = 0; j < Dim; ++j)
      if (!(center[j] >= 0.0 && center[j] < 1.0))
        detail::fail("Gaussian center component ", j, " is ", center[j], ": it must lie in [0, 1)");
    int worst_i = 0, worst_j = 0;  // the most asymmetric pair
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) {
        if (!std::isfinite(covariance(i, j)))
          detail::fail("a Gaussian's covariance must be finite; entry (", i, ", ", j, ") is ", covariance(i, j));
        if (std::abs(covariance(i, j) - covariance(j, i)) > std::abs(covariance(worst_i, worst_j) - covariance(worst_j, worst_i))) {
          worst_i = i;
          worst_j = j;
        }
      }
    double largest = 0.0;
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) largest = std::max(largest, std::abs(covariance(i, j)));
    if (std::abs(covariance(worst_i, worst_j) - covariance(worst_j, worst_i)) > 1e-15 * largest)
      detail::fail("a Gaussian's covariance must be symmetric; entries (", worst_i, ", ", worst_j, ") and (", worst_j,
                   ", ", worst_i, ") are ", covariance(worst_i, worst_j), " and ", covariance(worst_j, worst_i));
    if (!(largest > 0.0)) detail::fail("a Gaussian's covariance is zero: it must be positive definite");
    int e = 0;
    std::frexp(largest, &e);
    e -= e & 1;  // even, so that √(2^{e·Dim}) = 2^{e·Dim/2} is exact
    scale_exponent_ = e;
    // Entry by entry here and below, not by Eigen's expressions: the 2-D Gaussian of
    // the sweep families is built by non-template code, which would instantiate them in
    // every program that includes freqmc.hpp.
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) scaled_(i, j) = covariance(i, j) * std::ldexp(1.0, -e);  // magnitude below 2
    const std::array<double, 2> range = detail::symmetric_eigenvalue_range<Dim>(scaled_);
    const double lmin = std::ldexp(range[0], e), lmax = std::ldexp(range[1], e);
    const detail::CholeskyFactor<Dim> cholesky(scaled_);
    if (!(lmin > 0.0) || !cholesky.positive_definite)
      detail::fail("a Gaussian's covariance must be positive definite; its least eigenvalue is ", lmin);
    // Evaluate by images or by the Fourier series, whichever needs fewer terms
    // for 10^-17 of the peak: images |n_j| ≤ 1 + √(80 λ_max), modes |k_j| ≤ √(41/(2π² λ_min)).
    // Counted in double: either count can exceed any integer type.
    const double images = 1.0 + std::ceil(std::sqrt(80.0 * lmax));
    const double modes = std::ceil(std::sqrt(41.0 / (2.0 * detail::pi * detail::pi * lmin)));
    const double image_terms = std::pow(2.0 * images + 1.0, Dim), mode_terms = std::pow(2.0 * modes + 1.0, Dim);
    if (std::min(image_terms, mode_terms) > max_evaluation_terms)
      detail::fail("a Gaussian with covariance eigenvalues ", lmin, " to ", lmax, " needs ",
                   std::min(image_terms, mode_terms), " terms (", image_terms, " images or ", mode_terms,
                   " Fourier modes) per value, more than 2^20: it is too anisotropic to evaluate");
    by_images_ = image_terms <= mode_terms;
    reach_ = static_cast<int>(by_images_ ? images : modes);
    bool finite = true;
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) {
        precision_(i, j) = cholesky.inverse(i, j) * std::ldexp(1.0, -e);
        finite = finite && std::isfinite(precision_(i, j));
      }
    if (!finite)
      detail::fail("a Gaussian's covariance has least eigenvalue ", lmin, ": its inverse overflows a double");
    double mantissa = std::pow(2.0 * detail::pi, 0.5 * Dim);
    long exponent = static_cast<long>(e / 2) * Dim;
    for (int j = 0; j < Dim; ++j) {
      int ej = 0, em = 0;
      mantissa *= std::frexp(cholesky.diagonal[static_cast<std::size_t>(j)], &ej);
      mantissa = std::frexp(mantissa, &em);
      exponent += ej + em;
    }
    integral_ = std::ldexp(mantissa, static_cast<int>(std::max(-2000L, std::min(2000L, exponent))));
    if (!std::isnormal(integral_))
      detail::fail("a Gaussian's integral (2π)^{Dim/2} √det Σ = ", mantissa, "·2^", exponent, " (eigenvalues ", lmin,
                   " to ", lmax, ") is outside the normal double range");
    bool diagonal = true;
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) diagonal = diagonal && (i == j || covariance(i, j) == 0.0);
    for (int j = 0; j < Dim; ++j)
      // λ_min from the solver is within a few ulps of ‖Σ‖: shrink it by far more.
      decay_[j] = 2.0 * detail::pi * detail::pi * (diagonal ? covariance(j, j) : lmin * (1.0 - 1e-12) - 1e-15 * lmax);
    if (!diagonal && !(decay_[0] > 0.0))
      detail::fail("a Gaussian's covariance is too ill-conditioned for a tail bound (eigenvalues ", lmin, " to ",
                   lmax, ")");
  }

  /// The isotropic Gaussian of standard deviation sigma on every axis.
  /// @param center the center c.
  /// @param sigma σ.
  /// @pre σ positive and finite, σ² finite and normal (throws freqmc::invalid_argument).
  /// @pre the constructor's preconditions for Σ = σ² I (throws freqmc::invalid_argument).
  /// @return Gaussian(center, σ² I).
  static Gaussian isotropic(const Point<Dim>& center, double sigma) {
    if (!(sigma > 0.0 && std::isfinite(sigma))) detail::fail("Gaussian sigma ", sigma, " must be positive and finite");
    if (!std::isfinite(sigma * sigma)) detail::fail("Gaussian sigma ", sigma, ": its variance σ² overflows a double");
    if (!std::isnormal(sigma * sigma))
      detail::fail("Gaussian sigma ", sigma, ": its variance σ² underflows (below 2^-1022)");
    Matrix covariance;
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) covariance(i, j) = i == j ? sigma * sigma : 0.0;
    return Gaussian(center, covariance);
  }

  /// f(x), periodic: any finite x, reduced to [0, 1)^Dim first (x itself there);
  /// within 10^-17 of the peak 1.
  /// @param x the point.
  /// @return f(x), by images or by the Fourier series, whichever needs fewer terms.
  double operator()(const Point<Dim>& x) const {
    const Point<Dim> y = detail::wrap_point<Dim>(x);
    return by_images_ ? by_images(y) : by_series(y);
  }

  /// @return I = (2π)^{Dim/2} √det Σ.
  double integral() const noexcept { return integral_; }

  /// f̂(k) for ‖k‖∞ ≤ 2^48.
  /// @param k the frequency.
  /// @pre ‖k‖∞ ≤ 2^48 (throws freqmc::invalid_argument).
  /// @return I · exp(−2π² kᵀΣk) · e^{−2πi k·c}.
  std::complex<double> coefficient(const Frequency<Dim>& k) const {
    detail::check_coefficient_frequency<Dim>(k, "Gaussian");
    return integral_ * std::exp(-2.0 * detail::pi * detail::pi * quadratic(k)) * detail::fourier_phasor<Dim>(k, center_);
  }

  /// ≥ Σ_{‖k‖∞>K} |f̂(k)| for K ≥ 0, rigorous. Per axis, the inner sum Σ_{|n|≤K} e^{−bn²}
  /// is summed to |n| ≤ min(K, 2^16) and, beyond, bounded by the same integral as the
  /// outer tail; the factors are scaled by I^{1/Dim} so that their products stay
  /// within the double range whatever σ.
  /// @param K the band.
  /// @pre K ≥ 0 (throws freqmc::invalid_argument).
  /// @return an upper bound on Σ_{‖k‖∞>K} |f̂(k)|, from kᵀΣk ≥ Σ_j a_j k_j² (a_j = Σ_jj for a
  ///         diagonal Σ, else λ_min) and Σ_{n>K} e^{−b n²} ≤ e^{−b(K+1)²} +
  ///         √π erfc(√b (K+1))/(2√b), b = 2π² a_j.
  double tail_bound(std::int64_t K) const {
    detail::check_tail_band(K, "Gaussian");
    constexpr std::int64_t kSummed = std::int64_t{1} << 16;
    const double root = std::pow(integral_, 1.0 / Dim);  // I^{1/Dim}, within 2u
    double inner[std::size_t{Dim}], outer[std::size_t{Dim}];
    double operations = 0.0;  // the longest chain of roundings, for rounded_up
    for (int j = 0; j < Dim; ++j) {
      const double b = decay_[j];
      // 2(e^{−b t²} + ∫_t^∞ e^{−b u²} du) ≥ Σ_{|n|≥t} e^{−bn²}: the first term
      // exactly, the rest under the decreasing integrand.
      auto beyond = [b](double t) { return 2.0 * std::exp(-b * t * t) + std::sqrt(detail::pi / b) * std::erfc(std::sqrt(b) * t); };
      double s = 1.0;
      std::int64_t n = 1;
      const std::int64_t last = std::min(K, kSummed);
      bool vanished = false;
      for (; n <= last; ++n) {
        const double term = std::exp(-b * static_cast<double>(n) * static_cast<double>(n));
        if (term < 1e-300) {
          vanished = true;
          break;
        }
        s += 2.0 * term;
      }
      if (!vanished && K > last) s += beyond(static_cast<double>(last) + 1.0);
      operations = std::max(operations, static_cast<double>(n) + 12.0);
      inner[j] = s * root;
      outer[j] = beyond(static_cast<double>(K) + 1.0) * root;
    }
    return detail::rounded_up(detail::box_complement_bound<Dim>(inner, outer), operations + 2.0 * Dim + 10.0);
  }

  /// @return c.
  const Point<Dim>& center() const noexcept { return center_; }
  /// @return Σ.
  const Matrix& covariance() const noexcept { return covariance_; }

 private:
  /// kᵀΣk, from the scaled Σ (no overflow to ∞ − ∞ for large entries and k).
  double quadratic(const Frequency<Dim>& k) const {
    Eigen::Matrix<double, Dim, 1> kv;
    for (int j = 0; j < Dim; ++j) kv[j] = static_cast<double>(k[static_cast<std::size_t>(j)]);
    return std::ldexp(std::max(0.0, kv.dot(scaled_ * kv)), scale_exponent_);
  }
  double by_images(const Point<Dim>& x) const {
    Point<Dim> d;
    for (int j = 0; j < Dim; ++j) d[j] = detail::torus_offset(x[j], center_[j]);
    Eigen::Matrix<int, Dim, 1> n = Eigen::Matrix<int, Dim, 1>::Constant(-reach_);
    double sum = 0.0;
    for (;;) {
      const Point<Dim> y = d - n.template cast<double>();
      sum += std::exp(-0.5 * y.dot(precision_ * y));
      int j = 0;
      while (j < Dim && n[j] == reach_) n[j++] = -reach_;
      if (j == Dim) return sum;
      ++n[j];
    }
  }
  double by_series(const Point<Dim>& x) const {
    Frequency<Dim> k;
    k.fill(-reach_);
    double sum = 0.0;
    for (;;) {
      const std::complex<double> c = coefficient(k), e = std::conj(detail::fourier_phasor<Dim>(k, x));
      sum += c.real() * e.real() - c.imag() * e.imag();
      std::size_t j = 0;
      while (j < Dim && k[j] == reach_) k[j++] = -reach_;
      if (j == Dim) return sum;
      ++k[j];
    }
  }

  Point<Dim> center_;
  Matrix covariance_, precision_, scaled_;  // scaled_ = Σ·2^{−scale_exponent_}
  int scale_exponent_ = 0;
  double integral_ = 0.0;
  double decay_[std::size_t{Dim}] = {};
  bool by_images_ = true;
  int reach_ = 1;  // |n_j| or |k_j| ≤ reach_
};

}  // namespace integrands
}  // namespace freqmc
