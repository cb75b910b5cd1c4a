// SPDX-License-Identifier: MIT
// freqmc/integrands/random_families.hpp — the random integrand families of sampling
// papers' integration tests (half-planes, anisotropic Gaussians, disks, bilinear
// ramps), each member with a closed-form integral, drawn by (seed, index) so that a
// sweep can average an error over many members.
//
// HalfPlane: f = 1 on {x ∈ [0,1)² : n·(x − p) ≥ 0}, a convex polygon P of at most 5
// vertices (the unit square clipped by the line). I = area(P) by the shoelace formula
// over a fan from one vertex (every triangle of a convex polygon has the same
// orientation, so no term cancels another): within a few units of 2^-53 absolutely.
// On the torus f is the indicator of P periodized, and f̂(k) = ∫_P e^{−2πik·x} dx by the
// edge formula (derived below; the same formula as S. W. Lee & R. Mittra, "Fourier
// transform of a polygonal shape function and its application in electromagnetics",
// IEEE Trans. Antennas Propag. 31(1), 99–103, 1983, and, with its small-argument
// treatment, J. Wuttke, "Numerically stable form factor of any polygon and
// polyhedron", J. Appl. Cryst. 54(2), 2021). For k ≠ 0 the field
// a(x) = (i k / (2π|k|²)) e^{−2πik·x} has div a = e^{−2πik·x}, so by the divergence theorem
//   ∫_P e^{−2πik·x} dx = ∮_∂P a·ν ds = (i / (2π|k|²)) Σ_e (k·ν_e) ∫_e e^{−2πik·x} ds,
// and on the edge e from v to w (Δ = w − v, midpoint m, outward normal ν_e, length L)
//   ∫_e e^{−2πik·x} ds = L ∫_0^1 e^{−2πik·(v + tΔ)} dt = L sinc(k·Δ) e^{−2πik·m},
// sinc(u) = sin(πu)/(πu); with (k·ν_e) L = k_x Δ_y − k_y Δ_x for a counter-clockwise P,
//   f̂(k) = (i / (2π|k|²)) Σ_e (k_x Δ_y − k_y Δ_x) sinc(k·Δ) e^{−2πik·m}.
// Written with the midpoint and sinc rather than (e^{−2πik·v} − e^{−2πik·w})/(2πik·Δ),
// the edge term stays exact as k·Δ → 0 (k perpendicular to the edge; sinc by its
// Taylor series there). The terms are O(L/|k|) each, so the absolute error is a few
// units of 2^-53 times the perimeter, independent of |k| (phases k·m are reduced
// without lost digits, core/phase.hpp). Σ|f̂(k)| diverges (|f̂| ~ |k|^{−1} across an
// edge): no tail bound; ∫f² = I gives the Parseval tail instead.
//
// BilinearRamp: f(x, y) = a + b x + c y + d x y on [0,1)², periodized (jumps at the
// seams). In the centered form f = A + B(x − ½) + C(y − ½) + D(x − ½)(y − ½),
// A = a + b/2 + c/2 + d/4 = I, B = b + d/2, C = c + d/2, D = d; with
// ∫_0^1 (t − ½) e^{−2πimt} dt = i/(2πm) (m ≠ 0; 0 for m = 0) the coefficients separate:
//   f̂(0,0) = A,  f̂(m,0) = B i/(2πm),  f̂(0,m) = C i/(2πm),  f̂(m,n) = −D/(4π² m n),
// and ∫f² = A² + (B² + C²)/12 + D²/144, a sum of non-negative terms (the centered
// factors are orthogonal).
//
// Families. RandomHalfPlane, RandomGaussian, RandomDisk and RandomBilinearRamp return
// their index-th member, a pure function of (seed, index): the values come from
// RandomStream(seed, index, tag, StreamDomain::integrand), one tag per family
// (0x53570001 … 0x53570004), so the families never share bits with each other nor with
// the random trigonometric polynomials (tag 0).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <string>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/core/random.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/integrands/detail.hpp"
#include "freqmc/integrands/disk.hpp"
#include "freqmc/integrands/gaussian.hpp"

namespace freqmc {
namespace detail {

/// A convex polygon of at most 5 vertices, counter-clockwise; count == 0 when empty.
struct ConvexPolygon {
  static constexpr int max_vertices = 5;
  double x[max_vertices] = {}, y[max_vertices] = {};
  int count = 0;
};

/// The unit square [0,1]² clipped by n·(x − p) ≥ 0: one Sutherland–Hodgman pass over its
/// corners (I. E. Sutherland & G. W. Hodgman, "Reentrant polygon clipping", CACM 17(1),
/// 1974). A corner on the line counts as inside; an edge whose ends lie strictly on
/// opposite sides gets the crossing point, its free coordinate computed from the signed
/// distances as |d at the 0-end| / (|d_v| + |d_w|), which lies in [0, 1] without
/// cancellation. Fewer than 3 vertices (a line touching the square) is empty.
inline ConvexPolygon clip_unit_square(double nx, double ny, double px, double py) noexcept {
  static constexpr double cx[4] = {0.0, 1.0, 1.0, 0.0}, cy[4] = {0.0, 0.0, 1.0, 1.0};
  double d[4];
  for (int i = 0; i < 4; ++i) d[i] = std::fma(nx, cx[i] - px, ny * (cy[i] - py));
  ConvexPolygon out;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    if (d[i] >= 0.0) {
      out.x[out.count] = cx[i];
      out.y[out.count] = cy[i];
      ++out.count;
    }
    if ((d[i] > 0.0 && d[j] < 0.0) || (d[i] < 0.0 && d[j] > 0.0)) {
      const double total = std::abs(d[i]) + std::abs(d[j]);
      if (cx[i] == cx[j]) {  // a vertical edge: x fixed, y from 0 to 1 or back
        out.x[out.count] = cx[i];
        out.y[out.count] = std::abs(cy[i] == 0.0 ? d[i] : d[j]) / total;
      } else {
        out.x[out.count] = std::abs(cx[i] == 0.0 ? d[i] : d[j]) / total;
        out.y[out.count] = cy[i];
      }
      ++out.count;
    }
  }
  if (out.count < 3) out.count = 0;
  return out;
}

/// The area of a convex counter-clockwise polygon: a fan of triangles from vertex 0,
/// all of non-negative area, summed with compensation.
inline double polygon_area(const ConvexPolygon& p) noexcept {
  CompensatedSum s;
  for (int i = 1; i + 1 < p.count; ++i) {
    const double ax = p.x[i] - p.x[0], ay = p.y[i] - p.y[0];
    const double bx = p.x[i + 1] - p.x[0], by = p.y[i + 1] - p.y[0];
    s.add(0.5 * std::fma(ax, by, -(ay * bx)));
  }
  return std::max(0.0, s.value());
}

/// sinc(u) = sin(πu)/(πu), 1 at u = 0; by its Taylor series for |u| < 2^-10, where the
/// first omitted term (πu)^8/9! is below 10^-22.
inline double sinc_turn(double u) noexcept {
  if (std::abs(u) < 0x1.0p-10) {
    const double z = pi * u, z2 = z * z;
    return 1.0 - z2 / 6.0 * (1.0 - z2 / 20.0 * (1.0 - z2 / 42.0));
  }
  double s, c;
  sincos_turn(0.5 * u, s, c);  // sin(2π·u/2)
  return s / (pi * u);
}

/// ∫_P e^{−2πik·x} dx for a convex counter-clockwise polygon P, by the edge formula of
/// the header comment (f̂(0) = area).
inline std::complex<double> polygon_coefficient(const ConvexPolygon& p, const Frequency<2>& k) {
  if (p.count == 0) return 0.0;
  if (k[0] == 0 && k[1] == 0) return polygon_area(p);
  const double kx = static_cast<double>(k[0]), ky = static_cast<double>(k[1]);
  CompensatedComplexSum sum;
  for (int i = 0; i < p.count; ++i) {
    const int j = (i + 1) % p.count;
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    const double cross = std::fma(kx, dy, -(ky * dx));
    if (cross == 0.0) continue;
    const double u = std::fma(kx, dx, ky * dy);
    const double kd[2] = {kx, ky}, m[2] = {0.5 * (p.x[i] + p.x[j]), 0.5 * (p.y[i] + p.y[j])};
    sum.add(cross * sinc_turn(u) * unit_phasor(phase<2>(kd, m)));
  }
  const std::complex<double> s = sum.value();
  const double scale = 1.0 / (2.0 * pi * std::fma(kx, kx, ky * ky));
  return {-s.imag() * scale, s.real() * scale};  // i·s·scale
}

/// The stream tags of the four families (the `dimension` field of their streams).
inline constexpr std::uint32_t kHalfPlaneTag = 0x53570001u;
inline constexpr std::uint32_t kGaussianTag = 0x53570002u;
inline constexpr std::uint32_t kDiskTag = 0x53570003u;
inline constexpr std::uint32_t kBilinearRampTag = 0x53570004u;

/// The stream of member `index` of a family; refuses indices no stream can name.
inline RandomStream family_stream(const char* family, std::uint64_t seed, std::uint64_t index, std::uint32_t tag) {
  if (index > RandomStream::max_realization)
    fail(family, " member index ", index, " exceeds 2^48 − 1, the largest a random stream can name");
  return RandomStream(seed, index, tag, StreamDomain::integrand);
}

}  // namespace detail

namespace integrands {

/// The indicator of the half-plane {x : n·(x − p) ≥ 0} on [0,1)², periodized on the
/// torus: a convex polygon (possibly empty or the whole square) with an exact area and
/// closed-form Fourier coefficients. No tail_bound: Σ|f̂(k)| diverges.
class HalfPlane {
 public:
  /// The dimension, 2.
  static constexpr int dimension = 2;

  /// The half-plane on the side of `normal` (any finite non-zero vector, subnormal to
  /// DBL_MAX; it is normalized after an exact scaling by a power of two, so that its
  /// length neither overflows nor underflows) of the line through `point` (any finite
  /// point, inside the square or not: a line that misses the square gives I = 0 or
  /// I = 1; a point far from the square, |p| ≫ 1, places the line within a few units
  /// of 2^-53·|p|₁).
  /// @param normal the normal n: the half-plane is the side it points to.
  /// @param point a point p of the boundary line.
  /// @pre normal and point finite, and normal ≠ 0 (throws freqmc::invalid_argument).
  HalfPlane(const Point<2>& normal, const Point<2>& point) : point_(point) {
    if (!std::isfinite(normal[0]) || !std::isfinite(normal[1])) detail::fail("half-plane normal (", normal[0], ", ", normal[1], ") is not finite");
    if (!std::isfinite(point[0]) || !std::isfinite(point[1])) detail::fail("half-plane point (", point[0], ", ", point[1], ") is not finite");
    const double largest = std::max(std::abs(normal[0]), std::abs(normal[1]));
    if (!(largest > 0.0)) detail::fail("half-plane normal (", normal[0], ", ", normal[1], ") must be non-zero");
    int e = 0;
    std::frexp(largest, &e);
    const Point<2> scaled(std::ldexp(normal[0], -e), std::ldexp(normal[1], -e));  // largest in [1/2, 1)
    const double length = std::hypot(scaled[0], scaled[1]);
    normal_ = Point<2>(scaled[0] / length, scaled[1] / length);
    polygon_ = detail::clip_unit_square(normal_[0], normal_[1], point_[0], point_[1]);
    area_ = detail::polygon_area(polygon_);
  }

  /// The half-plane with unit normal (cos θ, sin θ), θ in radians, through `point`.
  /// @param theta the angle θ of the normal, in radians.
  /// @param point a point p of the boundary line.
  /// @pre θ finite, and point finite (throws freqmc::invalid_argument).
  /// @return HalfPlane((cos θ, sin θ), point).
  static HalfPlane with_angle(double theta, const Point<2>& point) {
    if (!std::isfinite(theta)) detail::fail("half-plane angle ", theta, " is not finite");
    return HalfPlane(Point<2>(std::cos(theta), std::sin(theta)), point);
  }

  /// f(x), periodic: x is reduced to [0, 1)² first (x itself there).
  /// @param x the point.
  /// @return 1 where n·(x − p) ≥ 0 for x reduced to [0, 1)², else 0.
  double operator()(const Point<2>& x) const noexcept {
    const double x0 = detail::wrap_unit(x[0]), x1 = detail::wrap_unit(x[1]);
    return std::fma(normal_[0], x0 - point_[0], normal_[1] * (x1 - point_[1])) >= 0.0 ? 1.0 : 0.0;
  }
  /// The area of the polygon the half-plane cuts from the unit square.
  /// @return I = area(P), by the shoelace formula over a fan from vertex 0 (compensated).
  double integral() const noexcept { return area_; }
  /// @return ∫ f² = I.
  double squared_norm() const noexcept { return area_; }  // an indicator
  /// ∫_P e^{−2πik·x} dx, P the polygon: the coefficient of the periodized indicator.
  /// For ‖k‖∞ ≤ 2^48.
  /// @param k the frequency.
  /// @pre ‖k‖∞ ≤ 2^48 (throws freqmc::invalid_argument).
  /// @return (i / (2π|k|²)) Σ_e (k_x Δ_y − k_y Δ_x) sinc(k·Δ) e^{−2πik·m} over the edges e
  ///         of P (the header comment); I at k = 0, and 0 when P is empty.
  std::complex<double> coefficient(const Frequency<2>& k) const {
    detail::check_coefficient_frequency<2>(k, "half-plane");
    return detail::polygon_coefficient(polygon_, k);
  }

  /// The unit normal n.
  /// @return n.
  const Point<2>& normal() const noexcept { return normal_; }
  /// The point p on the boundary line.
  /// @return p.
  const Point<2>& point() const noexcept { return point_; }
  /// The vertices of the polygon, counter-clockwise (0 when it is empty, 3 to 5 otherwise).
  /// @return the number of vertices of P.
  int vertex_count() const noexcept { return polygon_.count; }
  /// A vertex of the polygon P.
  /// @param i the vertex's index, counter-clockwise.
  /// @pre 0 ≤ i < vertex_count() (throws freqmc::invalid_argument).
  /// @return vertex i.
  Point<2> vertex(int i) const {
    if (i < 0 || i >= polygon_.count)
      detail::fail("half-plane vertex ", i, " does not exist: the polygon has ", polygon_.count);
    return Point<2>(polygon_.x[i], polygon_.y[i]);
  }

 private:
  Point<2> normal_, point_;
  detail::ConvexPolygon polygon_;
  double area_ = 0.0;
};

/// f(x, y) = a + b x + c y + d x y on [0,1)², periodized on the torus. No tail_bound:
/// the seams make |f̂(m, 0)| ~ 1/m.
class BilinearRamp {
 public:
  /// The dimension, 2.
  static constexpr int dimension = 2;

  /// Refuses coefficients that are not finite, or whose values, integral or ∫f²
  /// overflow a double (|a| + |b| + |c| + |d| bounds |f| on the square).
  /// @param a the constant term.
  /// @param b the coefficient of x.
  /// @param c the coefficient of y.
  /// @param d the coefficient of x y.
  /// @pre a, b, c, d finite, and |a| + |b| + |c| + |d| and ∫f² finite (throws
  ///      freqmc::invalid_argument).
  BilinearRamp(double a, double b, double c, double d) : a_(a), b_(b), c_(c), d_(d) {
    if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c) || !std::isfinite(d))
      detail::fail("bilinear ramp coefficients (", a, ", ", b, ", ", c, ", ", d, ") must be finite");
    CompensatedSum mean(a);
    mean.add(0.5 * b);
    mean.add(0.5 * c);
    mean.add(0.25 * d);
    mean_ = mean.value();
    slope_x_ = b + 0.5 * d;
    slope_y_ = c + 0.5 * d;
    if (!std::isfinite(std::abs(a) + std::abs(b) + std::abs(c) + std::abs(d)) || !std::isfinite(squared_norm()))
      detail::fail("bilinear ramp coefficients (", a, ", ", b, ", ", c, ", ", d,
                   "): its values or its ∫f² overflow a double");
  }

  /// f(x), periodic: x is reduced to [0, 1)² first (x itself there).
  /// @param x the point.
  /// @return a + b x + c y + d x y at (x, y), reduced to [0, 1)² first.
  double operator()(const Point<2>& x) const noexcept {
    const double x0 = detail::wrap_unit(x[0]), x1 = detail::wrap_unit(x[1]);
    return std::fma(std::fma(d_, x0, c_), x1, std::fma(b_, x0, a_));
  }
  /// a + b/2 + c/2 + d/4.
  /// @return I = A = a + b/2 + c/2 + d/4 (compensated sum).
  double integral() const noexcept { return mean_; }
  /// ∫f² = A² + (B² + C²)/12 + D²/144 in the centered form.
  /// @return ∫f², with A = a + b/2 + c/2 + d/4, B = b + d/2, C = c + d/2, D = d.
  double squared_norm() const noexcept {
    return mean_ * mean_ + (slope_x_ * slope_x_ + slope_y_ * slope_y_) / 12.0 + d_ * d_ / 144.0;
  }
  /// f̂(k) for every k (no phase: exact at INT64_MIN too).
  /// @param k the frequency (any).
  /// @return A at k = 0, B i/(2πk_x) for k_y = 0, C i/(2πk_y) for k_x = 0, and
  ///         −D/(4π² k_x k_y) otherwise.
  std::complex<double> coefficient(const Frequency<2>& k) const noexcept {
    const double kx = static_cast<double>(k[0]), ky = static_cast<double>(k[1]);
    if (k[0] == 0 && k[1] == 0) return mean_;
    if (k[1] == 0) return {0.0, slope_x_ / (2.0 * detail::pi * kx)};
    if (k[0] == 0) return {0.0, slope_y_ / (2.0 * detail::pi * ky)};
    return -d_ / (4.0 * detail::pi * detail::pi * kx * ky);
  }

  /// @return a.
  double a() const noexcept { return a_; }
  /// @return b.
  double b() const noexcept { return b_; }
  /// @return c.
  double c() const noexcept { return c_; }
  /// @return d.
  double d() const noexcept { return d_; }

 private:
  double a_, b_, c_, d_;
  double mean_ = 0.0, slope_x_ = 0.0, slope_y_ = 0.0;
};

/// Random half-planes: the normal's angle θ uniform on [0, 2π) and the point p uniform
/// in [0,1)², so the line always crosses the square. (A line through a uniform point
/// at a uniform angle is not the motion-invariant random line: lines are weighted by
/// the length of their chord.) Stream values 0 (θ in turns), 1 and 2 (p).
struct RandomHalfPlane {
  /// The dimension, 2.
  static constexpr int dimension = 2;
  /// The members' type.
  using Member = HalfPlane;
  /// The family's seed: member i draws from RandomStream(seed, i, 0x53570001,
  /// StreamDomain::integrand).
  std::uint64_t seed = 0;

  /// Member `index` (≤ 2^48 − 1) of the family.
  /// @param index the member's index i.
  /// @pre index ≤ 2^48 − 1 (throws freqmc::invalid_argument).
  /// @return HalfPlane((cos 2πu₀, sin 2πu₀), (u₁, u₂)), u_j the stream's uniform(j).
  HalfPlane operator()(std::uint64_t index) const {
    const RandomStream s = detail::family_stream("random half-plane", seed, index, detail::kHalfPlaneTag);
    double sine, cosine;
    detail::sincos_turn(s.uniform(0), sine, cosine);
    return HalfPlane(Point<2>(cosine, sine), Point<2>(s.uniform(1), s.uniform(2)));
  }
};

/// Random anisotropic periodized Gaussians: Σ = R(φ) diag(σ₁², σ₂²) R(φ)ᵀ with φ uniform
/// on [0, π), σ₁ and σ₂ independent and uniform on [sigma_min, sigma_max], and the
/// center uniform in [0,1)²; the principal axis is then uniform in direction. I = 2πσ₁σ₂
/// over the torus (integrands::Gaussian, which periodizes). Stream values 0 (φ), 1, 2
/// (σ₁, σ₂), 3, 4 (center).
struct RandomGaussian {
  /// The dimension, 2.
  static constexpr int dimension = 2;
  /// The members' type.
  using Member = Gaussian<2>;
  /// The family's seed: member i draws from RandomStream(seed, i, 0x53570002,
  /// StreamDomain::integrand).
  std::uint64_t seed = 0;
  /// The least standard deviation σ₁ or σ₂.
  double sigma_min = 0.05;
  /// The largest standard deviation σ₁ or σ₂.
  double sigma_max = 0.3;

  /// The largest sigma_max / sigma_min: a rotated covariance of condition number
  /// (σ₂/σ₁)² ≤ 10^12 keeps its least eigenvalue within 10^-4 relatively after the
  /// rounding of its entries (u·σ₂² against σ₁²), so that every member is positive
  /// definite with a tail bound.
  static constexpr double max_scale_ratio = 1e6;

  /// Member `index` (≤ 2^48 − 1) of the family. Refuses scales that are not ordered
  /// and positive, whose ratio exceeds max_scale_ratio, or for which the extreme
  /// members (isotropic at either end, diag(sigma_min², sigma_max²)) would be refused
  /// by Gaussian: every member then lies between them (its integral, inverse and
  /// evaluation cost are monotone in σ₁ and σ₂).
  /// @param index the member's index i.
  /// @pre 0 < sigma_min ≤ sigma_max < ∞ and sigma_max ≤ max_scale_ratio · sigma_min
  ///      (throws freqmc::invalid_argument).
  /// @pre Gaussian accepts the isotropic Gaussians of σ = sigma_min and σ = sigma_max and
  ///      the covariance diag(sigma_min², sigma_max²) (throws freqmc::invalid_argument).
  /// @pre index ≤ 2^48 − 1 (throws freqmc::invalid_argument).
  /// @return Gaussian<2>((u₃, u₄), R(φ) diag(σ₁², σ₂²) R(φ)ᵀ), φ = π u₀,
  ///         σ_j = min(sigma_max, sigma_min + (sigma_max − sigma_min) u_j) for j = 1, 2,
  ///         u_j the stream's uniform(j).
  Gaussian<2> operator()(std::uint64_t index) const {
    if (!(sigma_min > 0.0 && sigma_min <= sigma_max && std::isfinite(sigma_max)))
      detail::fail("random Gaussian scales need 0 < sigma_min ≤ sigma_max < ∞; they are [", sigma_min, ", ",
                   sigma_max, "]");
    if (sigma_max > max_scale_ratio * sigma_min)
      detail::fail("random Gaussian scales [", sigma_min, ", ", sigma_max, "] have a ratio sigma_max/sigma_min = ",
                   sigma_max / sigma_min, " beyond 10^6");
    try {
      (void)Gaussian<2>::isotropic(Point<2>(0.0, 0.0), sigma_min);
      (void)Gaussian<2>::isotropic(Point<2>(0.0, 0.0), sigma_max);
      Eigen::Matrix2d extreme;
      extreme(0, 0) = sigma_min * sigma_min;
      extreme(1, 1) = sigma_max * sigma_max;
      extreme(0, 1) = extreme(1, 0) = 0.0;
      (void)Gaussian<2>(Point<2>(0.0, 0.0), extreme);
    } catch (const invalid_argument& e) {
      detail::rethrow_with(e, "random Gaussian scales [", sigma_min, ", ", sigma_max, "]");
    }
    const RandomStream s = detail::family_stream("random Gaussian", seed, index, detail::kGaussianTag);
    double sine, cosine;
    detail::sincos_turn(0.5 * s.uniform(0), sine, cosine);
    const double width = sigma_max - sigma_min;
    const double s1 = std::min(sigma_max, sigma_min + width * s.uniform(1));
    const double s2 = std::min(sigma_max, sigma_min + width * s.uniform(2));
    const double v1 = s1 * s1, v2 = s2 * s2;
    Eigen::Matrix2d covariance;  // symmetric by construction
    covariance(0, 0) = cosine * cosine * v1 + sine * sine * v2;
    covariance(1, 1) = sine * sine * v1 + cosine * cosine * v2;
    covariance(0, 1) = covariance(1, 0) = cosine * sine * (v1 - v2);
    return Gaussian<2>(Point<2>(s.uniform(3), s.uniform(4)), covariance);
  }
};

/// Random disks on the torus (integrands::Disk, which wraps across the seams): the
/// radius uniform on [radius_min, radius_max] ⊂ (0, 1/2), the center uniform in [0,1)²,
/// or, when `contained`, uniform in [r, 1 − r]² so that the disk lies inside the square
/// (then it is the same integrand on the square and on the torus). Stream values 0 (r),
/// 1 and 2 (center).
struct RandomDisk {
  /// The dimension, 2.
  static constexpr int dimension = 2;
  /// The members' type.
  using Member = Disk;
  /// The family's seed: member i draws from RandomStream(seed, i, 0x53570003,
  /// StreamDomain::integrand).
  std::uint64_t seed = 0;
  /// The least radius.
  double radius_min = 0.05;
  /// The largest radius.
  double radius_max = 0.45;
  /// Whether the centers are drawn in [r, 1 − r]², so that the disks lie inside the square.
  bool contained = false;

  /// Member `index` (≤ 2^48 − 1) of the family.
  /// @param index the member's index i.
  /// @pre 0 < radius_min ≤ radius_max < 1/2 (throws freqmc::invalid_argument).
  /// @pre index ≤ 2^48 − 1 (throws freqmc::invalid_argument).
  /// @return Disk(c, r), r = min(radius_max, radius_min + (radius_max − radius_min) u₀),
  ///         c = (u₁, u₂), or when contained c_j = min(1 − r, r + (1 − 2r) u_j); u_j the
  ///         stream's uniform(j).
  Disk operator()(std::uint64_t index) const {
    if (!(radius_min > 0.0 && radius_min <= radius_max && radius_max < 0.5))
      detail::fail("random disk radii need 0 < radius_min ≤ radius_max < 1/2; they are [", radius_min, ", ",
                   radius_max, "]");
    const RandomStream s = detail::family_stream("random disk", seed, index, detail::kDiskTag);
    const double r = std::min(radius_max, radius_min + (radius_max - radius_min) * s.uniform(0));
    Point<2> center(s.uniform(1), s.uniform(2));
    if (contained)
      for (int j = 0; j < 2; ++j) center[j] = std::min(1.0 - r, r + (1.0 - 2.0 * r) * center[j]);
    return Disk(center, r);
  }
};

/// Random bilinear ramps: a, b, c, d independent and uniform on [−1, 1). Stream values
/// 0 to 3.
struct RandomBilinearRamp {
  /// The dimension, 2.
  static constexpr int dimension = 2;
  /// The members' type.
  using Member = BilinearRamp;
  /// The family's seed: member i draws from RandomStream(seed, i, 0x53570004,
  /// StreamDomain::integrand).
  std::uint64_t seed = 0;

  /// Member `index` (≤ 2^48 − 1) of the family.
  /// @param index the member's index i.
  /// @pre index ≤ 2^48 − 1 (throws freqmc::invalid_argument).
  /// @return BilinearRamp(2u₀ − 1, 2u₁ − 1, 2u₂ − 1, 2u₃ − 1), u_j the stream's uniform(j).
  BilinearRamp operator()(std::uint64_t index) const {
    const RandomStream s = detail::family_stream("random bilinear ramp", seed, index, detail::kBilinearRampTag);
    auto draw = [&](std::uint64_t i) { return 2.0 * s.uniform(i) - 1.0; };
    return BilinearRamp(draw(0), draw(1), draw(2), draw(3));
  }
};

}  // namespace integrands
}  // namespace freqmc
