// SPDX-License-Identifier: MIT
// freqmc/transforms/periodizing.hpp — periodizing transforms: 1-D maps φ: [0, 1] → [0, 1]
// applied per axis, to an integrand or, equivalently, to a pattern.
//
// Why. An integrand f smooth on [0, 1]^Dim but not periodic jumps at the torus seam: its
// spectrum decays like |f̂(k)| ~ 1/|k| however smooth f is, and periodic patterns (lattice
// rules, whose error is Σ_{k ∈ L^⊥ \ 0} f̂(k) e^{2πik·Δ}) converge slowly. With a change of
// variables x = φ(t) per axis,
//   I = ∫ f(x) dx = ∫ f(φ(t)) Π_j φ′(t_j) dt = ∫ g(t) dt,
// and when φ′ vanishes at 0 and 1 the new integrand g is periodic up to some order: its
// spectrum decays faster and so does the lattice error (I. H. Sloan and S. Joe, "Lattice
// Methods for Multiple Integration", Oxford 1994, §2.12; A. Sidi, "A new variable
// transformation for numerical integration", ISNM 112, 1993; H. Takahasi and M. Mori,
// "Double exponential formulas for numerical integration", 1974).
//
// The maps (each symmetric, φ(1 − x) = 1 − φ(x), and computed from the nearer end so that
// 1 − φ(x) keeps its relative precision near x = 1):
// - Baker (the tent) φ(x) = 1 − |2x − 1|. Not a change of variables: g = f∘φ keeps the
//   integral with NO Jacobian, because φ is 2-to-1 and measure-preserving — each branch
//   (x ↦ 2x on [0, ½], x ↦ 2 − 2x on [½, 1]) maps half the interval onto [0, 1] with
//   |φ′| = 2, so ∫_0^1 h(φ(x)) dx = ½∫h + ½∫h = ∫h for every integrable h. f∘φ is
//   continuous on the torus (f∘φ(0) = f(0) = f∘φ(1)); its derivative jumps at 0 and at ½
//   (F. J. Hickernell, "Obtaining O(N^{−2+ε}) convergence for lattice quadrature rules",
//   Monte Carlo and Quasi-Monte Carlo Methods 2000, Springer 2002).
// - Polynomial of order r (Korobov's; Sloan & Joe §2.12): φ′(x) = x^r(1 − x)^r/B(r+1, r+1),
//   φ(x) = I_x(r+1, r+1), the regularized incomplete beta function, in closed form the
//   binomial tail Σ_{j=r+1}^{2r+1} C(2r+1, j) x^j (1 − x)^{2r+1−j} (every term ≥ 0). φ′
//   vanishes to order r at both ends. r = 0 is the identity, r = 1 is 3x² − 2x³.
// - Sidi's sin^r: φ′(x) = sin^r(πx)/c_r, c_r = ∫_0^1 sin^r(πt) dt (c_0 = 1, c_1 = 2/π,
//   c_r = (r − 1)/r·c_{r−2}), φ(x) = J_r(πx)/(π c_r) with J_r(θ) = ∫_0^θ sin^r u du by the
//   standard recursion J_r = −sin^{r−1}θ cos θ/r + (r − 1)/r·J_{r−2}, J_0 = θ,
//   J_1 = 1 − cos θ = 2 sin²(θ/2). φ′ vanishes to order r at both ends. For x ≤ ½ the two
//   terms of the recursion have opposite signs: the absolute error of φ(x) is a few
//   r·u·θ^{r−1} (u = 2^−53), not relative; that is what a point needs.
// - Double exponential (tanh-sinh): ψ(x) = (1 + tanh((π/2) sinh(c(2x − 1))))/2 and
//   ψ′(x) = (cπ/2) cosh(c(2x − 1)) sech²((π/2) sinh(c(2x − 1))). With a finite c,
//   ψ(0) = ε = 1/(1 + e^{π sinh c}) > 0, so the map is renormalized,
//   φ = (ψ − ε)/(1 − 2ε), φ′ = ψ′/(1 − 2ε): φ(0) = 0 and φ(1) = 1 exactly. φ′ never
//   vanishes at the ends: φ′(0) = (cπ/2) cosh c · sech²((π/2) sinh c)/(1 − 2ε) ≈
//   2πc cosh c e^{−π sinh c}, so g jumps at the seam by about φ′(0)·(f(0) + f(1)). The
//   default c = 3.4 makes that jump 1.2·10^−18 (against φ′'s peak cπ/2 = 5.3: 2.3·10^−19
//   relative, below half an ulp of g) and ε = 3.8·10^−21: in double precision g is
//   periodic to every order, and its spectrum decays super-algebraically down to the
//   rounding floor. A larger c sharpens φ′ (peak ∝ c, so more variance) for nothing; a
//   smaller one leaves a visible jump (c = 3: φ′(0) = 4·10^−12). In floating point:
//   sech² is computed as 4e^{−2|Y|}/(1 + e^{−2|Y|})², which never overflows and
//   underflows gracefully to 0 (for c ≳ 6.5 φ′ underflows near the ends: the exact value
//   is below every double, a weight 0 is right); 1 − φ(x) < 2^−54 rounds φ(x) to 1 (with
//   c = 3.4, for x ≳ 0.96): a pattern's point must lie in [0, 1), so transform_pattern
//   puts it at 1 − 2^−53, the largest double below 1 (f sees a point within 1.2·10^−16 of
//   the exact one, and its weight φ′ is ≲ 10^−15 there). Near 0, φ(x) is a tiny positive
//   number or 0, both in [0, 1).
//
// Per axis: g(t) = f(φ(t_1), …, φ(t_Dim))·Π_j φ′(t_j) (transformed()), and on the pattern
// side x'_i = φ(x_i), w'_i = w_i·Π_j φ′(x_ij) (transform_pattern()): Σ_i w_i g(x_i) and
// Σ_i w'_i f(x'_i) are the same sum, its products taken in another order (and a point that
// rounds to 1 moved by 2^−53). For the baker's transform the factor is 1 on both sides.
//
// Decay (for f smooth on [0, 1]^Dim, not periodic, generic end values): 1-D, the Fourier
// coefficient of a function whose derivatives below order m match at the seam and whose
// m-th jumps by J_m is ĝ(k) = J_m/(2πik)^{m+1} + O(|k|^{−m−2}) (integrate by parts m + 1
// times). With φ′(x) ~ x^r near 0, g(x) = f(φ(x))φ′(x) = x^r·(smooth): g^{(j)}(0) = 0 for
// j < r, g^{(r)}(0) = r!·f(0)/B(r+1, r+1), likewise at 1 with (−1)^r f(1); so m = r and
// |ĝ(k)| ~ |k|^{−(r+1)} (r = 0: the raw 1/|k|). Sidi's sin^r has the same orders (φ′ ~
// (πx)^r/c_r). The baker's f∘φ is continuous and its derivative jumps: m = 1, |k|^{−2}.
// tanh-sinh: every derivative matches (to rounding): faster than any power. In Dim
// dimensions for a product f, ĝ(k) = Π_j ĝ_j(k_j), so |ĝ(k)| ~ Π_j max(1, |k_j|)^{−α} with
// the 1-D exponent α, and the largest |ĝ| on the shell ‖k‖∞ = K (at k = K e_j) decays as
// K^{−α}. predicted_exponent() gives α.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "freqmc/core/concepts.hpp"
#include "freqmc/core/constants.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"

namespace freqmc {
namespace detail {

/// φ(x) of a map symmetric about ½, from its lower half: lower(x) for x ≤ ½, 1 − lower(1 − x)
/// above. One evaluation of lower() for both halves, so that φ(1 − x) = 1 − φ(x) holds as
/// computed whatever a compiler contracts in one inlined copy and not another.
template <class Lower>
double from_lower_half(double x, const Lower& lower) noexcept {
  const bool upper = x > 0.5;
  const double half = lower(upper ? 1.0 - x : x);
  return upper ? 1.0 - half : half;
}

}  // namespace detail

/// Periodizing transforms: 1-D maps φ per axis, on integrands (transformed()) and on
/// patterns (transform_pattern()).
namespace transforms {

/// The largest order a polynomial or Sidi map takes: (2r + 1)·C(2r, r) stays exact in a
/// double and φ′'s peak (4^{−r}(2r+1)C(2r,r) ≈ 2√(r/π)) stays modest.
inline constexpr int max_order = 24;

/// The identity φ(x) = x: the raw integrand, for comparisons.
struct Identity {
  /// The map's factor enters the weights and the integrand.
  static constexpr bool has_jacobian = true;
  /// @param x a point of [0, 1].
  /// @return x.
  double value(double x) const noexcept { return x; }
  /// @param x a point of [0, 1].
  /// @return φ′(x) = 1.
  double derivative(double x) const noexcept { return static_cast<void>(x), 1.0; }
  /// The factor of the integrand and of the weights.
  /// @param x a point of [0, 1].
  /// @return 1.
  double jacobian(double x) const noexcept { return derivative(x); }
  /// The decay exponent α of |ĝ| for a smooth non-periodic f: the seam jump, 1.
  /// @return 1.
  double predicted_exponent() const noexcept { return 1.0; }
};

/// The baker's (tent) transform φ(x) = 1 − |2x − 1|: measure-preserving and 2-to-1, so
/// f∘φ has the integral of f without a Jacobian (file comment).
struct Baker {
  /// No Jacobian: the integrand is f∘φ and the pattern keeps its weights.
  static constexpr bool has_jacobian = false;
  /// @param x a point of [0, 1].
  /// @return 1 − |2x − 1| (2x and 1 − 2x are exact for x ∈ [¼, 1]; within u below).
  double value(double x) const noexcept { return x <= 0.5 ? 2.0 * x : 2.0 - 2.0 * x; }
  /// φ′(x) = 2 on [0, ½), −2 on [½, 1] (the kink at ½ taken from the right).
  /// @param x a point of [0, 1].
  /// @return ±2.
  double derivative(double x) const noexcept { return x < 0.5 ? 2.0 : -2.0; }
  /// The factor of the integrand and of the weights: none.
  /// @param x a point of [0, 1].
  /// @return 1.
  double jacobian(double x) const noexcept { return static_cast<void>(x), 1.0; }
  /// f∘φ continuous on the torus, its first derivative jumping: α = 2.
  /// @return 2.
  double predicted_exponent() const noexcept { return 2.0; }
};

/// The polynomial (Korobov, Sloan–Joe) transform of order r:
/// φ′(x) = x^r(1 − x)^r/B(r+1, r+1), φ(x) = Σ_{j=r+1}^{2r+1} C(2r+1, j) x^j (1 − x)^{2r+1−j}.
class Polynomial {
 public:
  /// The factor φ′ enters the weights and the integrand.
  static constexpr bool has_jacobian = true;
  /// @param r the order: φ′ vanishes to order r at 0 and at 1.
  /// @pre 0 ≤ r ≤ max_order (throws freqmc::invalid_argument).
  explicit Polynomial(int r) : r_(r) {
    if (r < 0 || r > max_order) detail::fail("polynomial transform: order r = ", r, " must lie in [0, ", max_order, "]");
    // 1/B(r+1, r+1) = (2r + 1)!/(r!)² = (2r + 1)·C(2r, r), exact for r ≤ 24 (< 2^53).
    double central = 1.0;  // C(2r, r) = Π_{i=1}^{r} (r + i)/i, each partial product an integer
    for (int i = 1; i <= r; ++i) central = central * static_cast<double>(r + i) / static_cast<double>(i);
    scale_ = static_cast<double>(2 * r + 1) * central;
  }
  /// @return r.
  int order() const noexcept { return r_; }
  /// φ(x), computed from the nearer end: φ(x) = 1 − φ(1 − x) for x > ½.
  /// @param x a point of [0, 1].
  /// @return I_x(r+1, r+1), relative error ≤ (2r + 4)u at the nearer end.
  double value(double x) const noexcept {
    return detail::from_lower_half(x, [this](double t) { return lower(t); });
  }
  /// @param x a point of [0, 1].
  /// @return φ′(x) = (2r + 1)·C(2r, r)·x^r(1 − x)^r.
  double derivative(double x) const noexcept { return scale_ * power(x * (1.0 - x), r_); }
  /// The factor of the integrand and of the weights.
  /// @param x a point of [0, 1].
  /// @return φ′(x).
  double jacobian(double x) const noexcept { return derivative(x); }
  /// g's derivatives below order r match at the seam, the r-th jumps: α = r + 1.
  /// @return r + 1.
  double predicted_exponent() const noexcept { return static_cast<double>(r_ + 1); }

 private:
  static double power(double base, int n) noexcept {
    double p = 1.0;
    for (int i = 0; i < n; ++i) p *= base;
    return p;
  }
  // I_x(r+1, r+1) = P(Binomial(2r+1, x) ≥ r + 1) = Σ_{j=r+1}^{2r+1} C(2r+1, j) x^j (1−x)^{2r+1−j}
  // (the binomial-tail form of the incomplete beta function, Abramowitz & Stegun 26.5.24),
  // x ≤ ½: every term positive, no cancellation, and each from the last by a factor ≤ 1.
  double lower(double x) const noexcept {
    const int n = 2 * r_ + 1;
    // The first term, j = r + 1: C(2r+1, r+1) = (2r + 1)!/((r + 1)!·r!) = scale_/(r + 1).
    double term = scale_ / static_cast<double>(r_ + 1) * power(x, r_ + 1) * power(1.0 - x, r_);
    const double ratio = x / (1.0 - x);  // ≤ 1 for x ≤ ½
    double sum = 0.0;
    for (int j = r_ + 1; j <= n; ++j) {
      sum += term;
      // term_{j+1} = term_j·(n − j)/(j + 1)·x/(1 − x).
      term = term * static_cast<double>(n - j) / static_cast<double>(j + 1) * ratio;
    }
    return sum;
  }

  int r_;
  double scale_ = 1.0;
};

/// Sidi's sin^r transform: φ′(x) = sin^r(πx)/c_r, c_r = ∫_0^1 sin^r(πt) dt.
class Sidi {
 public:
  /// The factor φ′ enters the weights and the integrand.
  static constexpr bool has_jacobian = true;
  /// @param r the order: φ′ vanishes to order r at 0 and at 1.
  /// @pre 0 ≤ r ≤ max_order (throws freqmc::invalid_argument).
  explicit Sidi(int r) : r_(r) {
    if (r < 0 || r > max_order) detail::fail("Sidi transform: order r = ", r, " must lie in [0, ", max_order, "]");
    // c_r = ∫_0^1 sin^r(πt) dt: c_0 = 1, c_1 = 2/π, c_r = (r − 1)/r·c_{r−2} (Wallis).
    double c = r % 2 == 0 ? 1.0 : 2.0 / detail::pi;
    for (int m = r % 2 + 2; m <= r; m += 2) c = c * static_cast<double>(m - 1) / static_cast<double>(m);
    c_ = c;
  }
  /// @return r.
  int order() const noexcept { return r_; }
  /// φ(x), computed from the nearer end: φ(x) = 1 − φ(1 − x) for x > ½.
  /// @param x a point of [0, 1].
  /// @return J_r(πx)/(π c_r), absolute error a few r·u.
  double value(double x) const noexcept {
    return detail::from_lower_half(x, [this](double t) { return lower(t); });
  }
  /// @param x a point of [0, 1].
  /// @return φ′(x) = sin^r(πx)/c_r, sin(πx) taken as sin(π min(x, 1 − x)) (exact symmetry).
  double derivative(double x) const noexcept {
    const double s = std::sin(detail::pi * (x <= 0.5 ? x : 1.0 - x));
    double p = 1.0;
    for (int i = 0; i < r_; ++i) p *= s;
    return p / c_;
  }
  /// The factor of the integrand and of the weights.
  /// @param x a point of [0, 1].
  /// @return φ′(x).
  double jacobian(double x) const noexcept { return derivative(x); }
  /// φ′ ~ (πx)^r/c_r at the ends as the polynomial map: α = r + 1.
  /// @return r + 1.
  double predicted_exponent() const noexcept { return static_cast<double>(r_ + 1); }

 private:
  // J_r(θ)/(π c_r) for θ = πx ≤ π/2 by J_m = −sin^{m−1}θ cos θ/m + (m − 1)/m·J_{m−2}
  // (integration by parts of sin^m = sin^{m−1}·sin; Gradshteyn & Ryzhik 2.513).
  double lower(double x) const noexcept {
    const double theta = detail::pi * x;
    const double s = std::sin(theta), c = std::cos(theta);
    const double half = std::sin(0.5 * theta);
    double J = r_ % 2 == 0 ? theta : 2.0 * half * half;  // J_0 = θ, J_1 = 2 sin²(θ/2)
    double s_power = r_ % 2 == 0 ? s : s * s;            // sin^{m−1}θ for the first m
    for (int m = r_ % 2 + 2; m <= r_; m += 2) {
      J = -s_power * c / static_cast<double>(m) + static_cast<double>(m - 1) / static_cast<double>(m) * J;
      s_power *= s * s;
    }
    return J / (detail::pi * c_);
  }

  int r_;
  double c_ = 1.0;
};

/// The double-exponential (tanh-sinh) map, renormalized onto [0, 1]:
/// ψ(x) = (1 + tanh((π/2) sinh(c(2x − 1))))/2, φ = (ψ − ψ(0))/(1 − 2ψ(0)).
class TanhSinh {
 public:
  /// The factor φ′ enters the weights and the integrand.
  static constexpr bool has_jacobian = true;
  /// The default c (file comment): φ′(0) = 1.2·10^−18, ψ(0) = 3.8·10^−21.
  static constexpr double default_scale = 3.4;
  /// @param c the scale c of sinh(c(2x − 1)).
  /// @pre 0.5 ≤ c ≤ 20 (throws freqmc::invalid_argument): below, φ′(0) is far from 0;
  ///      above, sinh overflows the double range of the exponent.
  explicit TanhSinh(double c = default_scale) : c_(c) {
    if (!(c >= 0.5 && c <= 20.0)) detail::fail("tanh-sinh transform: scale c = ", c, " must lie in [0.5, 20]");
    epsilon_ = lower_raw(0.0);
    norm_ = 1.0 - 2.0 * epsilon_;
  }
  /// @return c.
  double scale() const noexcept { return c_; }
  /// ψ(0) = 1/(1 + e^{π sinh c}): the mass the unnormalized map leaves out at each end.
  /// @return ψ(0).
  double truncated_mass() const noexcept { return epsilon_; }
  /// φ(x), computed from the nearer end: φ(x) = 1 − φ(1 − x) for x > ½.
  /// @param x a point of [0, 1].
  /// @return (ψ(x) − ψ(0))/(1 − 2ψ(0)).
  double value(double x) const noexcept {
    return detail::from_lower_half(x, [this](double t) { return (lower_raw(t) - epsilon_) / norm_; });
  }
  /// φ′(x) = (cπ/2) cosh(s) sech²((π/2) sinh s)/(1 − 2ψ(0)), s = c(2x − 1); sech²Y as
  /// 4e^{−2|Y|}/(1 + e^{−2|Y|})² (no overflow; underflows to 0).
  /// @param x a point of [0, 1].
  /// @return φ′(x).
  double derivative(double x) const noexcept {
    const double s = c_ * (2.0 * (x <= 0.5 ? x : 1.0 - x) - 1.0);  // symmetric: φ′(1 − x) = φ′(x)
    const double Y = 0.5 * detail::pi * std::sinh(s);
    const double e = std::exp(-2.0 * std::abs(Y));
    const double sech2 = 4.0 * e / ((1.0 + e) * (1.0 + e));
    return 0.5 * c_ * detail::pi * std::cosh(s) * sech2 / norm_;
  }
  /// The factor of the integrand and of the weights.
  /// @param x a point of [0, 1].
  /// @return φ′(x).
  double jacobian(double x) const noexcept { return derivative(x); }
  /// Every derivative of g matches at the seam up to φ′(0): super-algebraic decay.
  /// @return +∞.
  double predicted_exponent() const noexcept { return std::numeric_limits<double>::infinity(); }

 private:
  // ψ(x) for x ≤ ½: (1 + tanh(−Y))/2 = 1/(1 + e^{2Y}), Y = (π/2) sinh(c(1 − 2x)) ≥ 0,
  // without the cancellation of 1 + tanh(−Y).
  double lower_raw(double x) const noexcept {
    const double Y = 0.5 * detail::pi * std::sinh(c_ * (1.0 - 2.0 * x));
    return 1.0 / (1.0 + std::exp(2.0 * Y));
  }

  double c_, epsilon_ = 0.0, norm_ = 1.0;
};

/// The integrand g(t) = f(φ(t_1), …, φ(t_Dim))·Π_j J(t_j), J = φ′ (J = 1 for the baker's
/// transform): ∫g = ∫f. It evaluates f at φ(t) as computed (possibly exactly 1).
/// @tparam F an integrand (core/concepts.hpp).
/// @tparam Map a map: Identity, Baker, Polynomial, Sidi, TanhSinh, or any type with their
///         value(), jacobian() and predicted_exponent().
template <class F, class Map>
class Transformed {
  static_assert(is_integrand_v<F>, "freqmc: transformed() needs an integrand (core/concepts.hpp)");

 public:
  /// The dimension, f's.
  static constexpr int dimension = F::dimension;
  /// @param f the integrand.
  /// @param map the per-axis map.
  Transformed(F f, Map map) : f_(std::move(f)), map_(std::move(map)) {}
  /// @param t the point.
  /// @return f(φ(t))·Π_j J(t_j).
  double operator()(const Point<dimension>& t) const {
    Point<dimension> x;
    double factor = 1.0;
    for (int j = 0; j < dimension; ++j) {
      x[j] = map_.value(t[j]);
      factor *= map_.jacobian(t[j]);
    }
    return f_(x) * factor;
  }
  /// ∫g = ∫f: the change of variables keeps it (the baker's map by measure preservation).
  /// @return f.integral().
  template <class G = F, std::enable_if_t<has_integral_v<G>, int> = 0>
  double integral() const {
    return f_.integral();
  }
  /// @return f.
  const F& base() const noexcept { return f_; }
  /// @return the map.
  const Map& map() const noexcept { return map_; }
  /// The predicted decay exponent α of max_{‖k‖∞=K} |ĝ(k)| ~ K^{−α} for a smooth f that is
  /// not periodic (file comment).
  /// @return map.predicted_exponent().
  double predicted_exponent() const { return map_.predicted_exponent(); }

 private:
  F f_;
  Map map_;
};

/// f with the map φ applied on every axis.
/// @param f the integrand.
/// @param map the map.
/// @return Transformed<F, Map>(f, map).
template <class F, class Map>
Transformed<F, Map> transformed(F f, Map map) {
  return Transformed<F, Map>(std::move(f), std::move(map));
}

/// The largest double below 1, 1 − 2^−53: where a point that rounds to 1 is put.
inline constexpr double below_one = 1.0 - 0x1p-53;

/// The pattern seen through φ: x'_ij = φ(x_ij) (a value that rounds to 1 put at
/// 1 − 2^−53), w'_i = w_i·Π_j J(x_ij) (J = φ′; 1 for the baker's map, whose pattern keeps
/// its weights, uniform if they were). Σ_i w'_i f(x'_i) = Σ_i w_i g(x_i) for g =
/// transformed(f, map), to rounding: each term's product is taken in another order
/// (≤ (Dim + 2)u relative per term) and a moved point changes f by ≤ 2^−53·|∂f|.
/// @param pattern a SamplingPattern or a SamplingPatternView.
/// @param map the map.
/// @pre the weights w'_i are finite, and so is Σ|w'_i| (throws freqmc::invalid_argument;
///      for the maps here |J| ≤ 2√(r/π)+1 and they are).
/// @return the transformed pattern.
template <class P, class Map>
SamplingPattern<std::decay_t<P>::dimension> transform_pattern(const P& pattern, const Map& map) {
  detail::require_pattern<P>();
  constexpr int Dim = std::decay_t<P>::dimension;
  const std::size_t N = pattern.size();
  PointMatrix<Dim> points(Dim, static_cast<Eigen::Index>(N));
  Eigen::VectorXd weights(static_cast<Eigen::Index>(N));
  for (std::size_t i = 0; i < N; ++i) {
    double w = pattern.weight(i);
    for (int j = 0; j < Dim; ++j) {
      const double x = pattern.coordinate(j, i);
      const double y = map.value(x);
      points(j, static_cast<Eigen::Index>(i)) = y < 1.0 ? y : below_one;
      if (Map::has_jacobian) w *= map.jacobian(x);
    }
    weights[static_cast<Eigen::Index>(i)] = w;
  }
  if (!Map::has_jacobian && pattern.uniform_weights()) return SamplingPattern<Dim>(std::move(points));
  return SamplingPattern<Dim>(std::move(points), std::move(weights));
}

/// A pattern generator seen through φ: draw(N, r) = transform_pattern(generator(N, r), map).
/// @tparam Generator a pattern generator G(N, realization) with a `dimension`.
/// @tparam Map the map.
template <class Generator, class Map>
struct TransformedGenerator {
  /// The dimension, the generator's.
  static constexpr int dimension = Generator::dimension;
  /// The generator.
  Generator generator;
  /// The map.
  Map map;
  /// @param N the number of points.
  /// @param realization the realization.
  /// @pre the generator's preconditions (its exceptions pass through).
  /// @return transform_pattern(generator(N, realization), map).
  SamplingPattern<dimension> operator()(std::size_t N, std::uint64_t realization = 0) const {
    return transform_pattern(generator(N, realization), map);
  }
};

/// @param generator a pattern generator.
/// @param map the map.
/// @return TransformedGenerator{generator, map}.
template <class Generator, class Map>
TransformedGenerator<Generator, Map> transformed_generator(Generator generator, Map map) {
  return TransformedGenerator<Generator, Map>{std::move(generator), std::move(map)};
}

}  // namespace transforms
}  // namespace freqmc
