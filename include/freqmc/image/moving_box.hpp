// SPDX-License-Identifier: MIT
// freqmc/image/moving_box.hpp — the scenes of Durand (2011) §3 with edges: a box profile
// sheared along the integration axes. Motion blur, a soft shadow and defocus are one
// scene to the analysis, an edge whose position moves linearly with the integration
// coordinate (time, the point on a linear light, the point on the lens):
//
//   f(x, t) = outside + (inside − outside)·[frac(n·x − v·t − c) < a],
//
// the stripes n·x ∈ [c + v·t, c + v·t + a) mod 1 of an integer direction n ≠ 0 (periodic
// in x; on the torus an edge comes with its return edge), moving at the velocities v_b
// along n per unit of integration axis b. v need not be an integer: f is then not
// periodic in t, and its spectrum is the exact Fourier coefficient on [0, 1)^q.
//
// Spectrum. With g(s) = [frac(s) < a], ĝ_k = a e^{−iπka} sinc(πka), and Ŵ_b the weight's
// transform at a real frequency (image/weight.hpp), the scene times the weights is
//   ĝ(kn, β) = (inside − outside)·ĝ_k e^{−2πikc} Π_b Ŵ_b(k v_b + β_b)   (+ outside·Ŵ(β) at k = 0)
// and zero off the multiples of n: the energy lies on the sheared line β = −k·v, windowed
// by the weight. |ĝ_k| ~ 1/(π|k|), so Σ|ĝ| diverges: no truncation bound exists (as for
// the 1-D discontinuous families), only convergence. The support kept is |k| ≤ H and
// |β_b + k v_b| ≤ R (SceneTruncation): (2H + 1)(2R + 1)^q terms, not a cube.
//
// True image. Under the pixel filter and the weights, x − x_j and t − ½ are sums of
// independent uniform variables (the box filter: one of width 1/P per axis; the tent: two;
// the uniform weight: one of width 1; the hat: two of width ½), so s = n·x − v·t − c is
//   S = s_j + Σ_k α_k U_k,  U_k uniform on [−½, ½],  s_j = n·x_j − v·½ − c,
// and I(x_j) = outside + (inside − outside)·Σ_m P(m ≤ S < m + a). The distribution of a
// sum of uniforms is a box spline with the closed-form distribution function
//   F(s) = (m!·Π α_k)^{-1} Σ_{ε ∈ {0,1}^m} (−1)^{|ε|} (s − s_j + A/2 − ε·α)_+^m,  A = Σ α_k,
// evaluated for s ≤ s_j (F(s) = 1 − F(2s_j − s) above, by symmetry) in double-double
// arithmetic: the terms are at most (A/2)^m and the result is divided by m!Πα, so the
// rounding is at most κ·(m + 2)·2^-100 with κ = A^m/(m!Πα), kept below 2^-53 (an image
// whose shears differ by more than that is refused rather than given a wrong reference).
// Under the Gaussian filter, and times a texture (image/textured_box.hpp), the image is the
// box's Fourier series folded on the pixel grid instead (modulated_image()); one pixel's
// own spectrum, for its variance (image/pixel_variance.hpp), is pixel_spectrum().
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

#include "freqmc/core/constants.hpp"
#include "freqmc/core/double_double.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/image/pixel_variance.hpp"
#include "freqmc/image/scene.hpp"

namespace freqmc {

namespace detail {

/// At most this many uniform components: two per image axis and per integration axis.
inline constexpr int kMaxUniforms = 10;

/// The box spline's distribution function F(s) for s ≤ s_j (see the file comment): the
/// offsets z = s − s_j + A/2 ≥ 0 less every corner ε·α, raised to the m-th power.
inline DoubleDouble box_spline_lower(DoubleDouble z, const DoubleDouble* corners, const int* parity, int count,
                                     int m) noexcept {
  DoubleDouble sum{};
  for (int e = 0; e < count; ++e) {
    const DoubleDouble u = dd_sum(z, {-corners[e].hi, -corners[e].lo});
    if (u.hi <= 0.0) continue;
    DoubleDouble power = u;
    for (int i = 1; i < m; ++i) power = dd_product(power, u);
    sum = dd_sum(sum, parity[e] != 0 ? DoubleDouble{-power.hi, -power.lo} : power);
  }
  return sum;
}

/// P(frac(S) < a) for S = s_j + Σ α_k U_k (see the file comment).
class UniformSumBox {
 public:
  /// @param alpha the widths α_k > 0, at most kMaxUniforms.
  /// @param m their count.
  /// @param width a.
  UniformSumBox(const double* alpha, int m, double width) : m_(m), width_(width) {
    DoubleDouble total{}, norm{1.0, 0.0};
    for (int k = 0; k < m; ++k) {
      total = dd_sum(total, {alpha[k], 0.0});
      norm = dd_product(norm, alpha[k] * static_cast<double>(k + 1));  // m!·Πα, k + 1 exact
    }
    half_ = dd_product(total, 0.5);
    inverse_norm_ = 1.0 / norm.hi;
    count_ = 1 << m;
    for (int e = 0; e < count_; ++e) {
      DoubleDouble c{};
      int bits = 0;
      for (int k = 0; k < m; ++k)
        if ((e >> k) & 1) {
          c = dd_sum(c, {alpha[k], 0.0});
          ++bits;
        }
      corners_[static_cast<std::size_t>(e)] = c;
      parity_[static_cast<std::size_t>(e)] = bits & 1;
    }
    // κ = A^m/(m!Πα) (file comment), the ill-conditioning of the corner sum.
    kappa_ = std::pow(total.hi, m) / norm.hi;
  }
  /// @return κ, whose product with (m + 2)·2^-100 bounds the rounding of F.
  double condition() const noexcept { return kappa_; }

  /// @param centre s_j.
  /// @return P(frac(S) < a).
  double operator()(DoubleDouble centre) const noexcept {
    if (m_ == 0) {
      const double f = centre.hi - std::floor(centre.hi);
      const double fraction = f + centre.lo;  // the tiny part only matters at an edge
      return (fraction - std::floor(fraction)) < width_ ? 1.0 : 0.0;
    }
    const DoubleDouble lo = dd_sum(centre, {-half_.hi, -half_.lo});
    const DoubleDouble hi = dd_sum(centre, half_);
    DoubleDouble total{};
    const auto first = static_cast<std::int64_t>(std::floor(lo.hi)) - 1;
    const auto last = static_cast<std::int64_t>(std::floor(hi.hi)) + 1;
    for (std::int64_t j = first; j <= last; ++j) {
      const auto jd = static_cast<double>(j);
      const DoubleDouble end = dd_sum({jd, 0.0}, {width_, 0.0});
      total = dd_sum(total, dd_sum(cdf(end, centre, lo, hi), negate(cdf({jd, 0.0}, centre, lo, hi))));
    }
    return total.hi + total.lo;
  }

 private:
  static DoubleDouble negate(DoubleDouble a) noexcept { return {-a.hi, -a.lo}; }
  static bool less_equal(DoubleDouble a, DoubleDouble b) noexcept {
    const DoubleDouble d = dd_sum(a, negate(b));
    return d.hi <= 0.0;
  }
  DoubleDouble cdf(DoubleDouble s, DoubleDouble centre, DoubleDouble lo, DoubleDouble hi) const noexcept {
    if (less_equal(s, lo)) return {};
    if (less_equal(hi, s)) return {1.0, 0.0};
    const DoubleDouble offset = dd_sum(s, negate(centre));
    const bool upper = offset.hi > 0.0;  // F(s) = 1 − F(2 s_j − s)
    const DoubleDouble z = dd_sum(upper ? negate(offset) : offset, half_);
    const DoubleDouble lower =
        dd_product(box_spline_lower(z, corners_.data(), parity_.data(), count_, m_), inverse_norm_);
    return upper ? dd_sum({1.0, 0.0}, negate(lower)) : lower;
  }

  int m_;
  double width_;
  int count_ = 1;
  DoubleDouble half_{};
  double inverse_norm_ = 1.0;
  double kappa_ = 1.0;
  std::array<DoubleDouble, std::size_t{1} << kMaxUniforms> corners_{};
  std::array<int, std::size_t{1} << kMaxUniforms> parity_{};
};

}  // namespace detail

/// A box profile sheared along the integration axes (see the file comment): motion blur,
/// a soft shadow or defocus.
/// @tparam ImageDim p.
/// @tparam IntegrationDim q ≥ 1.
template <int ImageDim, int IntegrationDim>
class MovingBox {
  static_assert(IntegrationDim >= 1 && IntegrationDim <= 3, "freqmc: a moving box moves along 1 to 3 integration axes");

 public:
  /// p.
  static constexpr int image_dimensions = ImageDim;
  /// q.
  static constexpr int integration_dimensions = IntegrationDim;
  /// p + q.
  static constexpr int dimension = ImageDim + IntegrationDim;

  /// @param direction n, the stripes' integer normal (the box repeats |n| times across
  ///        the image along it).
  /// @param offset c, where the box starts along n at t = 0.
  /// @param width a, the box's width along n, in (0, 1).
  /// @param velocity v_b, how far the box moves along n per unit of integration axis b.
  /// @param inside the value in the box.
  /// @param outside the value outside it.
  /// @pre n ≠ 0 with |n_a| < 2^20; c, v and the values finite, |v_b| ≤ 2^20; 0 < a < 1
  ///      (throws freqmc::invalid_argument).
  MovingBox(std::array<std::int64_t, std::size_t{ImageDim}> direction, double offset, double width,
            std::array<double, std::size_t{IntegrationDim}> velocity, double inside = 1.0, double outside = 0.0)
      : n_(direction), c_(offset), a_(width), v_(velocity), inside_(inside), outside_(outside) {
    bool zero = true;
    for (std::int64_t k : n_) {
      if (k <= -(std::int64_t{1} << 20) || k >= (std::int64_t{1} << 20))
        detail::fail("a moving box's direction component ", k, " is past ±2^20");
      zero = zero && k == 0;
    }
    if (zero) detail::fail("a moving box needs a direction n ≠ 0");
    if (!std::isfinite(offset)) detail::fail("a moving box's offset ", offset, " is not finite");
    if (!(width > 0.0 && width < 1.0)) detail::fail("a moving box's width ", width, " must lie in (0, 1)");
    for (double v : v_)
      if (!(std::fabs(v) <= 1048576.0)) detail::fail("a moving box's velocity ", v, " must be finite, at most 2^20");
    if (!std::isfinite(inside) || !std::isfinite(outside))
      detail::fail("a moving box's values ", inside, " and ", outside, " must be finite");
  }

  /// @return n.
  const std::array<std::int64_t, std::size_t{ImageDim}>& direction() const noexcept { return n_; }
  /// @return v.
  const std::array<double, std::size_t{IntegrationDim}>& velocity() const noexcept { return v_; }

  /// f(x, t).
  /// @param y the joint point, image coordinates first.
  /// @return inside or outside.
  double operator()(const Point<ImageDim + IntegrationDim>& y) const noexcept {
    double s = -c_;
    for (int a = 0; a < ImageDim; ++a) s += static_cast<double>(n_[static_cast<std::size_t>(a)]) * y[a];
    for (int b = 0; b < IntegrationDim; ++b) s -= v_[static_cast<std::size_t>(b)] * y[ImageDim + b];
    return s - std::floor(s) < a_ ? inside_ : outside_;
  }

  /// ĝ at (kn, β) for a setup's weights (see the file comment); the uniform weights give
  /// the scene's own spectrum f̂.
  /// @param weights the weight of each integration axis.
  /// @param k the harmonic along n.
  /// @param beta the integration frequency β.
  /// @return the coefficient.
  std::complex<double> coefficient(const std::array<IntegrationWeight, std::size_t{IntegrationDim}>& weights,
                                   std::int64_t k, const std::array<std::int64_t, std::size_t{IntegrationDim}>& beta) const {
    std::complex<double> window = 1.0;
    for (int b = 0; b < IntegrationDim; ++b) {
      const double kd = static_cast<double>(k);
      // ν = k v_b + β_b: the product split exactly, one rounding in the sum.
      const double p = kd * v_[static_cast<std::size_t>(b)];
      const double nu = p + static_cast<double>(beta[static_cast<std::size_t>(b)]) +
                        std::fma(kd, v_[static_cast<std::size_t>(b)], -p);
      window *= weights[static_cast<std::size_t>(b)].transform(nu);
    }
    return harmonic(k) * window;
  }

  /// The profile's Fourier coefficient along n, with its offset: f = Σ_k b_k e^{2πik(n·x − v·t)}.
  /// @param k the harmonic.
  /// @return b_0 = outside + (inside − outside)·a, b_k = (inside − outside) ĝ_k e^{−2πikc}.
  std::complex<double> harmonic(std::int64_t k) const noexcept {
    if (k == 0) return outside_ + (inside_ - outside_) * a_;
    // ĝ_k e^{−2πikc} = e^{−2πik(a/2 + c)} sin(πka)/(πk), the turns reduced exactly.
    const double kd = static_cast<double>(k);
    double s = 0, cs = 0, sn = 0, cn = 0;
    detail::sincos_turn(-(detail::phase(kd, 0.5 * a_) + detail::phase(kd, c_)), s, cs);
    detail::sincos_turn(detail::phase(kd, 0.5 * a_), sn, cn);  // sin(πka)
    const double magnitude = (inside_ - outside_) * sn / (detail::pi * kd);
    return {magnitude * cs, magnitude * s};
  }
  /// @return c.
  double offset() const noexcept { return c_; }
  /// @return a.
  double width() const noexcept { return a_; }
  /// @return the value in the box.
  double inside() const noexcept { return inside_; }
  /// @return the value outside it.
  double outside() const noexcept { return outside_; }

  /// f̂ at an integer frequency (the uniform weights).
  /// @param image m.
  /// @param integration β.
  /// @return f̂(m, β): zero unless m is a multiple kn of the direction.
  std::complex<double> spectrum(const std::array<std::int64_t, std::size_t{ImageDim}>& image,
                                const std::array<std::int64_t, std::size_t{IntegrationDim}>& integration) const {
    std::int64_t k = 0;
    for (int a = 0; a < ImageDim; ++a)
      if (n_[static_cast<std::size_t>(a)] != 0) {
        if (image[static_cast<std::size_t>(a)] % n_[static_cast<std::size_t>(a)] != 0) return 0.0;
        k = image[static_cast<std::size_t>(a)] / n_[static_cast<std::size_t>(a)];
        break;
      }
    for (int a = 0; a < ImageDim; ++a)
      if (image[static_cast<std::size_t>(a)] != k * n_[static_cast<std::size_t>(a)]) return 0.0;
    return coefficient({}, k, integration);
  }

  /// ĝ on the support |k| ≤ H, |β_b + k v_b| ≤ R (see the file comment).
  /// @param setup the pixels, filter and weights.
  /// @param cut H and R.
  /// @pre 0 ≤ H, R ≤ 2^20 and (2H + 1)(2R + 1)^q ≤ 2^26 terms (throws freqmc::invalid_argument).
  /// @return the nonzero terms; mass and left_out are infinite (an edge's Σ|ĝ| diverges)
  ///         unless inside = outside.
  WeightedSpectrum<ImageDim, IntegrationDim> weighted_spectrum(const ImageSetup<ImageDim, IntegrationDim>& setup,
                                                               const SceneTruncation& cut) const {
    detail::check_truncation(cut);
    if (inside_ == outside_)  // a constant: its one term, with the weights' band
      return detail::finite_weighted_spectrum<ImageDim, IntegrationDim>({{{}, {}, outside_}}, setup, cut);
    WeightedSpectrum<ImageDim, IntegrationDim> out;
    out.terms = modulated_spectrum(setup, {{{}, {}, 1.0}}, cut);
    out.mass = out.left_out = std::numeric_limits<double>::infinity();
    return out;
  }

  /// The weighted spectrum of the box times a finite modulation Σ_t c_t e^{2πi(a_t·x + b_t·t)}
  /// (a texture's terms): each term shifts the box's, ĝ(kn + a_t, β) = c_t ĝ_w(kn, β − b_t),
  /// kept for |k| ≤ H and |β − b_t + k v| ≤ R per integration axis.
  /// @param setup the pixels, filter and weights.
  /// @param terms the modulation's terms.
  /// @param cut H and R.
  /// @pre 0 ≤ H, R ≤ 2^20 and terms·(2H + 1)(2R + 1)^q ≤ 2^26 (throws freqmc::invalid_argument).
  /// @return the nonzero terms (a frequency may appear once per modulation term).
  std::vector<SceneFrequency<ImageDim, IntegrationDim>> modulated_spectrum(
      const ImageSetup<ImageDim, IntegrationDim>& setup, const std::vector<SceneFrequency<ImageDim, IntegrationDim>>& terms,
      const SceneTruncation& cut) const {
    detail::check_truncation(cut);
    double count = static_cast<double>(terms.size()) * static_cast<double>(2 * cut.harmonics + 1);
    for (int b = 0; b < IntegrationDim; ++b) count *= static_cast<double>(2 * cut.weight_band + 1);
    if (count > 67108864.0) detail::fail("a moving box's support of ", count, " terms is past 2^26");
    std::vector<SceneFrequency<ImageDim, IntegrationDim>> out;
    for (const auto& t : terms)
      for (std::int64_t k = -cut.harmonics; k <= cut.harmonics; ++k) {
        // β − b_t within R of the box's line −k·v.
        std::array<std::int64_t, std::size_t{IntegrationDim}> first{}, last{}, beta{}, shifted{};
        for (int b = 0; b < IntegrationDim; ++b) {
          const double centre = static_cast<double>(t.integration[static_cast<std::size_t>(b)]) -
                                static_cast<double>(k) * v_[static_cast<std::size_t>(b)];
          first[static_cast<std::size_t>(b)] = static_cast<std::int64_t>(std::ceil(centre - static_cast<double>(cut.weight_band)));
          last[static_cast<std::size_t>(b)] = static_cast<std::int64_t>(std::floor(centre + static_cast<double>(cut.weight_band)));
        }
        beta = first;
        while (true) {
          for (int b = 0; b < IntegrationDim; ++b)
            shifted[static_cast<std::size_t>(b)] = beta[static_cast<std::size_t>(b)] - t.integration[static_cast<std::size_t>(b)];
          const std::complex<double> g = t.coefficient * coefficient(setup.weights(), k, shifted);
          if (g != std::complex<double>{}) {
            SceneFrequency<ImageDim, IntegrationDim> term{};
            for (int a = 0; a < ImageDim; ++a)
              term.image[static_cast<std::size_t>(a)] = k * n_[static_cast<std::size_t>(a)] + t.image[static_cast<std::size_t>(a)];
            term.integration = beta;
            term.coefficient = g;
            out.push_back(term);
          }
          int b = 0;
          for (; b < IntegrationDim; ++b) {
            if (++beta[static_cast<std::size_t>(b)] <= last[static_cast<std::size_t>(b)]) break;
            beta[static_cast<std::size_t>(b)] = first[static_cast<std::size_t>(b)];
          }
          if (b == IntegrationDim) break;
        }
      }
    return out;
  }

  /// The true image I(x_j), eq. (21), in closed form (the file comment's box spline).
  /// @param setup the pixels, filter and weights.
  /// Under the Gaussian filter the image is modulated_image()'s series instead.
  /// @pre the shears' condition κ ≤ 2^44 (throws freqmc::invalid_argument); for the
  ///      Gaussian, modulated_image()'s preconditions.
  /// @return the P^p pixel values, j_0 fastest.
  std::vector<double> true_image(const ImageSetup<ImageDim, IntegrationDim>& setup) const {
    if (setup.filter().shape() == FilterShape::gaussian) {  // no box spline: the series
      std::vector<double> image;
      for (const auto& v : modulated_image(setup, {{{}, {}, 1.0}})) image.push_back(v.real());
      return image;
    }
    const std::int64_t P = setup.pixels();
    const detail::UniformSumBox box = uniform_sum(setup);
    // The pixel enters s_j only through n·x_j's numerator (detail::pixel_numerator): at most 2P
    // distinct values.
    const std::int64_t period = 2 * P;
    std::vector<double> by_phase(ImageDim == 2 ? static_cast<std::size_t>(period) : 0,
                                 std::numeric_limits<double>::quiet_NaN());
    std::vector<double> image(setup.pixel_count());
    for (std::size_t index = 0; index < image.size(); ++index) {
      const std::int64_t numerator = detail::pixel_numerator<ImageDim>(n_, setup.pixel(index), P);
      double* cached = ImageDim == 2 ? &by_phase[static_cast<std::size_t>(numerator)] : nullptr;
      double probability = cached != nullptr ? *cached : std::numeric_limits<double>::quiet_NaN();
      if (std::isnan(probability)) {
        probability = box(centre(numerator, P));
        if (cached != nullptr) *cached = probability;
      }
      image[index] = outside_ + (inside_ - outside_) * probability;
    }
    return image;
  }

  /// The image of the box times a finite modulation Σ_t c_t e^{2πi(a_t·x + b_t·t)} (a
  /// texture's terms), I_j = ∫∫ f(x, t) m(x, t) ℓ(x_j − x) w(t) dx dt, by the box's Fourier
  /// series: with E over the filter's and weights' offsets,
  ///   I_j = Σ_t c_t Σ_h C_{t,h} e^{2πi(hn + a_t)·x_j},  C_{t,h} = ĝ_w(hn, −b_t) ℓ̂(hn + a_t),
  /// ĝ_w the box's weighted coefficient (coefficient()). The pixel enters through the
  /// integers N_j = Σ n_a(2j_a + 1) and A_tj = Σ a_t(2j_a + 1) mod 2P (the half-pixel
  /// centres), so the series folds h mod 2P and is summed once per class of N_j: cost
  /// O(terms·(H + P²) + pixels·terms). |h| ≤ H with H doubled until the tail, bounded term
  /// by term (|ĝ_h| ≤ |Δ|/(π|h|), the filter's and weights' windows by their envelopes
  /// min(1, 1/(π|ν|)) or its square, the Gaussian's by itself), is below 10^-13 of the
  /// modulation's mass Σ|c_t|·(|inside| + |outside|).
  /// @param setup the pixels, filter and weights.
  /// @param terms the modulation's terms (image part a_t, integration part b_t).
  /// @pre a tail below the tolerance at some H ≤ 2^24 (throws freqmc::invalid_argument).
  /// @return the complex images Σ_t (real for a real modulation), j_0 fastest.
  std::vector<std::complex<double>> modulated_image(const ImageSetup<ImageDim, IntegrationDim>& setup,
                                                    const std::vector<SceneFrequency<ImageDim, IntegrationDim>>& terms) const {
    const std::int64_t P = setup.pixels(), period = 2 * P;
    const double contrast = inside_ - outside_;
    double mass = 0.0;
    for (const auto& t : terms) mass += std::abs(t.coefficient);
    mass *= std::fabs(inside_) + std::fabs(outside_);
    // The tail's envelope at harmonic h (h > 0; −h is the same bound).
    auto envelope = [&](double h, const SceneFrequency<ImageDim, IntegrationDim>& t) {
      double b = std::fabs(contrast) / (detail::pi * h);
      for (int a = 0; a < ImageDim; ++a) {
        const double nu = (h * std::fabs(static_cast<double>(n_[static_cast<std::size_t>(a)])) -
                           std::fabs(static_cast<double>(t.image[static_cast<std::size_t>(a)]))) / static_cast<double>(P);
        if (n_[static_cast<std::size_t>(a)] == 0 || nu <= 0.0) continue;
        const PixelFilter& f = setup.filter();
        if (f.shape() == FilterShape::gaussian) {
          b *= f.spectrum(nu);
        } else {
          const double e = nu > 1.0 / detail::pi ? 1.0 / (detail::pi * nu) : 1.0;
          b *= f.shape() == FilterShape::tent ? e * e : e;
        }
      }
      for (int c = 0; c < IntegrationDim; ++c) {
        const double nu = h * std::fabs(v_[static_cast<std::size_t>(c)]) -
                          std::fabs(static_cast<double>(t.integration[static_cast<std::size_t>(c)]));
        if (v_[static_cast<std::size_t>(c)] == 0.0 || nu <= 0.0) continue;
        if (setup.weight(c).shape() == WeightShape::hat) {
          const double e = nu > 2.0 / detail::pi ? 2.0 / (detail::pi * nu) : 1.0;
          b *= e * e;
        } else {
          b *= nu > 1.0 / detail::pi ? 1.0 / (detail::pi * nu) : 1.0;
        }
      }
      return b;
    };
    // γ, the envelope's decay: 1 + one per sheared box or uniform axis, two per tent or hat
    // one, two for the Gaussian (it decays faster than any power). Past the onset where
    // every gap exceeds 2/π, envelope(h)·h^γ decreases, so Σ_{h > K} ≤ envelope(K)·K/(γ − 1).
    double gamma = 1.0;
    for (int a = 0; a < ImageDim; ++a)
      if (n_[static_cast<std::size_t>(a)] != 0) gamma += setup.filter().shape() == FilterShape::box ? 1.0 : 2.0;
    for (int c = 0; c < IntegrationDim; ++c)
      if (v_[static_cast<std::size_t>(c)] != 0.0) gamma += setup.weight(c).shape() == WeightShape::hat ? 2.0 : 1.0;
    auto tail = [&](std::int64_t H) {
      double sum = 0.0;
      for (const auto& t : terms) {
        double onset = static_cast<double>(H + 1);
        for (int a = 0; a < ImageDim; ++a)
          if (n_[static_cast<std::size_t>(a)] != 0)
            onset = std::max(onset, std::ceil((std::fabs(static_cast<double>(t.image[static_cast<std::size_t>(a)])) +
                                               static_cast<double>(P)) /
                                              std::fabs(static_cast<double>(n_[static_cast<std::size_t>(a)]))));
        for (int c = 0; c < IntegrationDim; ++c)
          if (v_[static_cast<std::size_t>(c)] != 0.0)
            onset = std::max(onset, std::ceil((std::fabs(static_cast<double>(t.integration[static_cast<std::size_t>(c)])) + 1.0) /
                                              std::fabs(v_[static_cast<std::size_t>(c)])));
        const double last = onset + 64.0;
        double s = 0.0;
        for (double h = static_cast<double>(H + 1); h <= last; h += 1.0) s += envelope(h, t);
        s += envelope(last, t) * last / (gamma - 1.0);
        sum += 2.0 * std::abs(t.coefficient) * s;
      }
      return sum;
    };
    const double tolerance = 1e-13 * std::max(mass, 1e-300);
    std::int64_t H = 64;
    while (tail(H) > tolerance) {
      if (H >= (std::int64_t{1} << 24))
        detail::fail("a moving box's modulated image needs more than 2^24 harmonics to reach 10^-13 of its mass");
      H *= 2;
    }
    const auto roots = detail::pixel_roots(P);  // e^{−2πi r/(2P)}
    auto phasor = [&](std::int64_t r) {  // e^{+2πi r/(2P)}, r any integer
      const std::int64_t m = ((r % period) + period) % period;
      return std::conj(roots[static_cast<std::size_t>(m)]);
    };
    std::vector<std::complex<double>> image(setup.pixel_count(), 0.0);
    std::vector<std::complex<double>> folded(static_cast<std::size_t>(period));
    std::vector<std::complex<double>> by_class(static_cast<std::size_t>(period));
    std::vector<char> known(static_cast<std::size_t>(period));
    for (const auto& t : terms) {
      std::fill(folded.begin(), folded.end(), std::complex<double>{});
      std::array<std::int64_t, std::size_t{IntegrationDim}> beta{};
      for (int c = 0; c < IntegrationDim; ++c) beta[static_cast<std::size_t>(c)] = -t.integration[static_cast<std::size_t>(c)];
      std::vector<CompensatedSum> re(static_cast<std::size_t>(period)), im(static_cast<std::size_t>(period));
      for (std::int64_t h = -H; h <= H; ++h) {
        std::array<std::int64_t, std::size_t{ImageDim}> m{};
        for (int a = 0; a < ImageDim; ++a)
          m[static_cast<std::size_t>(a)] = h * n_[static_cast<std::size_t>(a)] + t.image[static_cast<std::size_t>(a)];
        const double window = setup.filter_spectrum(m);
        if (window == 0.0) continue;
        const std::complex<double> C = t.coefficient * coefficient(setup.weights(), h, beta) * window;
        const auto r = static_cast<std::size_t>(((h % period) + period) % period);
        re[r].add(C.real());
        im[r].add(C.imag());
      }
      for (std::size_t r = 0; r < folded.size(); ++r) folded[r] = {re[r].value(), im[r].value()};
      std::fill(known.begin(), known.end(), 0);
      for (std::size_t index = 0; index < image.size(); ++index) {
        const auto j = setup.pixel(index);
        const auto cls = static_cast<std::size_t>(detail::pixel_numerator<ImageDim>(n_, j, P));
        const std::int64_t A = detail::pixel_numerator<ImageDim>(t.image, j, P);
        if (!known[cls]) {  // F(N) = Σ_r folded[r] e^{2πi rN/(2P)}
          CompensatedSum fr, fi;
          for (std::size_t r = 0; r < folded.size(); ++r) {
            const std::complex<double> v = folded[r] * phasor(static_cast<std::int64_t>(r) * static_cast<std::int64_t>(cls));
            fr.add(v.real());
            fi.add(v.imag());
          }
          by_class[cls] = {fr.value(), fi.value()};
          known[cls] = 1;
        }
        image[index] += phasor(A) * by_class[cls];
      }
    }
    return image;
  }

  /// The pixel integrand's spectrum on its own torus (image/pixel_variance.hpp), for the
  /// box filter and uniform weights: h_j(u, t) = f((j + u)/P, t),
  ///   ĥ_j(κ, β) = outside·[κ, β = 0] + Δ Σ_{|k| ≤ H} ĝ_k e^{2πik(n·j/P − c)} Π_a E(κ_a − kn_a/P) Π_b E(β_b + kv_b),
  /// E(ν) = ∫_0^1 e^{−2πiνu} du, on the tube |κ_a − kn_a/P| ≤ R, |β_b + kv_b| ≤ R around the
  /// sheared line; the harmonics past H are bounded term by term (|ĝ_k| ≤ |Δ|/(π|k|) and
  /// |E(ν)| ≤ 1/(π|ν|)), and ‖h_j‖² = outside² + (inside² − outside²)·P(box) is exact.
  /// @param setup the pixels (the box filter, uniform weights).
  /// @param pixel j, each 0 ≤ j_a < P.
  /// @param cut H and R.
  /// @pre the box filter and uniform weights, j inside the image, 0 ≤ H, R ≤ 2^20, the tube
  ///      of at most 2^24 frequencies (throws freqmc::invalid_argument).
  /// @return the terms, the exact energy and mean, each coefficient's error bound.
  PixelSpectrum<ImageDim, IntegrationDim> pixel_spectrum(const ImageSetup<ImageDim, IntegrationDim>& setup,
                                                         const std::array<std::int64_t, std::size_t{ImageDim}>& pixel,
                                                         const SceneTruncation& cut) const {
    constexpr int Dim = ImageDim + IntegrationDim;
    detail::check_truncation(cut);
    if (setup.filter().shape() != FilterShape::box)
      detail::fail("a pixel's own spectrum needs the box filter (the pixel is the integration domain)");
    for (int b = 0; b < IntegrationDim; ++b)
      if (setup.weight(b).shape() != WeightShape::uniform)
        detail::fail("a pixel's own spectrum needs uniform weights (its energy ‖h‖² is then exact)");
    const std::int64_t P = setup.pixels();
    for (std::int64_t j : pixel)
      if (j < 0 || j >= P) detail::fail("pixel coordinate ", j, " is outside the image's 0 … ", P - 1);
    const auto H = cut.harmonics, R = cut.weight_band;
    double tube = static_cast<double>(2 * H + 1);
    for (int d = 0; d < Dim; ++d) tube *= static_cast<double>(2 * R + 1);
    if (tube > 16777216.0) detail::fail("a pixel's tube of ", tube, " frequencies is past 2^24");
    // The shear of axis d per harmonic: n_a/P on the image axes, −v_b on the others.
    std::array<double, std::size_t{Dim}> shear{};
    for (int a = 0; a < ImageDim; ++a)
      shear[static_cast<std::size_t>(a)] = static_cast<double>(n_[static_cast<std::size_t>(a)]) / static_cast<double>(P);
    for (int b = 0; b < IntegrationDim; ++b) shear[static_cast<std::size_t>(ImageDim + b)] = -v_[static_cast<std::size_t>(b)];
    using Key = std::array<std::int64_t, std::size_t{Dim}>;
    std::set<Key> support;
    for (std::int64_t k = -H; k <= H; ++k) {
      Key first{}, last{}, key{};
      for (std::size_t d = 0; d < std::size_t{Dim}; ++d) {
        const double centre = static_cast<double>(k) * shear[d];
        first[d] = static_cast<std::int64_t>(std::ceil(centre - static_cast<double>(R)));
        last[d] = static_cast<std::int64_t>(std::floor(centre + static_cast<double>(R)));
      }
      key = first;
      while (true) {
        support.insert(key);
        std::size_t d = 0;
        for (; d < std::size_t{Dim}; ++d) {
          if (++key[d] <= last[d]) break;
          key[d] = first[d];
        }
        if (d == std::size_t{Dim}) break;
      }
    }
    // e^{2πik(n·j/P − c − a/2)} sin(πka)/(πk): n·j mod P in integers.
    std::int64_t nj = 0;
    for (int a = 0; a < ImageDim; ++a)
      nj = (nj + (n_[static_cast<std::size_t>(a)] % P) * pixel[static_cast<std::size_t>(a)]) % P;
    if (nj < 0) nj += P;
    std::vector<std::complex<double>> harmonic(static_cast<std::size_t>(2 * H + 1));
    for (std::int64_t k = -H; k <= H; ++k) {
      if (k == 0) {
        harmonic[static_cast<std::size_t>(H)] = a_;
        continue;
      }
      const auto kd = static_cast<double>(k);
      const double turn = static_cast<double>((((k % P) * nj) % P + P) % P) / static_cast<double>(P) -
                          detail::phase(kd, 0.5 * a_) - detail::phase(kd, c_);
      double s = 0, cs = 0, sn = 0, cn = 0;
      detail::sincos_turn(turn, s, cs);
      detail::sincos_turn(detail::phase(kd, 0.5 * a_), sn, cn);
      const double magnitude = sn / (detail::pi * kd);
      harmonic[static_cast<std::size_t>(k + H)] = {magnitude * cs, magnitude * s};
    }
    const IntegrationWeight uniform;
    const double contrast = inside_ - outside_;
    PixelSpectrum<ImageDim, IntegrationDim> out;
    out.terms.reserve(support.size());
    std::array<double, std::size_t{Dim}> reach{};  // max |key_d|
    for (const Key& key : support) {
      std::complex<double> sum = 0.0;
      bool zero = true;
      for (std::size_t d = 0; d < std::size_t{Dim}; ++d) {
        zero = zero && key[d] == 0;
        reach[d] = std::max(reach[d], std::fabs(static_cast<double>(key[d])));
      }
      for (std::int64_t k = -H; k <= H; ++k) {
        std::complex<double> product = harmonic[static_cast<std::size_t>(k + H)];
        for (std::size_t d = 0; d < std::size_t{Dim}; ++d) {
          // ν = key_d − k·shear_d, the product split exactly.
          const double kd = static_cast<double>(k), p = kd * shear[d];
          const double nu = (static_cast<double>(key[d]) - p) - std::fma(kd, shear[d], -p);
          product *= uniform.transform(nu);
        }
        sum += product;
      }
      SceneFrequency<ImageDim, IntegrationDim> term{};
      for (int a = 0; a < ImageDim; ++a) term.image[static_cast<std::size_t>(a)] = key[static_cast<std::size_t>(a)];
      for (int b = 0; b < IntegrationDim; ++b)
        term.integration[static_cast<std::size_t>(b)] = key[static_cast<std::size_t>(ImageDim + b)];
      term.coefficient = contrast * sum + (zero ? outside_ : 0.0);
      out.terms.push_back(term);
    }
    for (double r : reach) out.cube_bound = std::max(out.cube_bound, static_cast<std::int64_t>(r));
    // δ per frequency: Σ_{|k| > H} |Δ|/(π|k|) Π_d min(1, 1/(π(|k shear_d| − |key_d|))) over the
    // sheared axes, summed while some factor is still 1 and 64 terms on, then bounded by
    // the last term's k^{1−γ} tail (γ = 1 + the sheared axes; term(k)·k^γ decreases once
    // every gap is positive, so Σ_{k > K} term ≤ term(K)·K/(γ − 1)).
    double gamma = 1.0;
    for (double sh : shear) gamma += sh != 0.0 ? 1.0 : 0.0;
    const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * static_cast<double>(2 * H + 1) *
                            (std::fabs(contrast) + std::fabs(outside_));
    out.coefficient_errors.reserve(out.terms.size());
    for (const Key& key : support) {
      auto term = [&](double k) {
        double b = std::fabs(contrast) / (detail::pi * k);
        for (std::size_t d = 0; d < std::size_t{Dim}; ++d) {
          if (shear[d] == 0.0) continue;
          const double gap = k * std::fabs(shear[d]) - std::fabs(static_cast<double>(key[d]));
          b *= gap > 1.0 / detail::pi ? 1.0 / (detail::pi * gap) : 1.0;
        }
        return b;
      };
      double onset = static_cast<double>(H + 1);  // where every gap exceeds 1/π
      for (std::size_t d = 0; d < std::size_t{Dim}; ++d)
        if (shear[d] != 0.0)
          onset = std::max(onset, std::ceil((std::fabs(static_cast<double>(key[d])) + 1.0) / std::fabs(shear[d])));
      const double last = onset + 64.0;
      double delta = 0.0;
      for (double k = static_cast<double>(H + 1); k <= last; k += 1.0) delta += 2.0 * term(k);
      delta += 2.0 * term(last) * last / (gamma - 1.0);
      out.coefficient_errors.push_back(delta * (1.0 + 1e-12) + rounding);
    }
    // A frequency whose coefficient is not known to 10^-3 of itself (the tube's rim, where
    // harmonics past H still weigh) is left out: Parseval's left-out energy counts it
    // exactly, where keeping it would cost its δ in the bound.
    std::size_t kept = 0;
    for (std::size_t t = 0; t < out.terms.size(); ++t)
      if (out.coefficient_errors[t] <= 1e-3 * std::abs(out.terms[t].coefficient)) {
        out.terms[kept] = out.terms[t];
        out.coefficient_errors[kept] = out.coefficient_errors[t];
        ++kept;
      }
    out.terms.resize(kept);
    out.coefficient_errors.resize(kept);
    // The mean and the energy from the pixel's box spline.
    std::array<std::int64_t, std::size_t{ImageDim}> j = pixel;
    const double probability = uniform_sum(setup)(centre(detail::pixel_numerator<ImageDim>(n_, j, P), P));
    out.mean = outside_ + contrast * probability;
    out.energy = outside_ * outside_ + (inside_ * inside_ - outside_ * outside_) * probability;
    return out;
  }

 private:
  // The box spline of the filter's and weights' uniforms along n (file comment).
  detail::UniformSumBox uniform_sum(const ImageSetup<ImageDim, IntegrationDim>& setup) const {
    const std::int64_t P = setup.pixels();
    double alpha[detail::kMaxUniforms] = {};
    int m = 0;
    const int copies = setup.filter().shape() == FilterShape::tent ? 2 : 1;
    for (int a = 0; a < ImageDim; ++a)
      for (int c = 0; c < copies; ++c)
        if (n_[static_cast<std::size_t>(a)] != 0)
          alpha[m++] = std::fabs(static_cast<double>(n_[static_cast<std::size_t>(a)])) / static_cast<double>(P);
    for (int b = 0; b < IntegrationDim; ++b) {
      const double v = std::fabs(v_[static_cast<std::size_t>(b)]);
      if (v == 0.0) continue;
      if (setup.weight(b).shape() == WeightShape::hat) {
        alpha[m++] = 0.5 * v;
        alpha[m++] = 0.5 * v;
      } else {
        alpha[m++] = v;
      }
    }
    detail::UniformSumBox box(alpha, m, a_);
    if (!(box.condition() <= 17592186044416.0))  // 2^44: the rounding stays below 2^-53
      detail::fail("a moving box's shears differ too much for its closed-form image (condition ", box.condition(),
                   " past 2^44): the image's 1/P and the velocities must be within about 2^44/m! of each other");
    return box;
  }
  // s_j = n·x_j − v·½ − c in double-double.
  detail::DoubleDouble centre(std::int64_t numerator, std::int64_t P) const noexcept {
    detail::DoubleDouble s = detail::dd_quotient({static_cast<double>(numerator), 0.0}, static_cast<double>(2 * P));
    s = detail::dd_sum(s, {-c_, 0.0});
    for (int b = 0; b < IntegrationDim; ++b) s = detail::dd_sum(s, {-0.5 * v_[static_cast<std::size_t>(b)], 0.0});
    return s;
  }

  std::array<std::int64_t, std::size_t{ImageDim}> n_;
  double c_, a_;
  std::array<double, std::size_t{IntegrationDim}> v_;
  double inside_, outside_;
};

/// Motion blur: an edge (the box of half a period, with its return edge half a period on)
/// moving along n over the shutter interval.
/// @param direction n.
/// @param position where the edge is along n at the shutter's opening.
/// @param velocity how far it moves along n during the shutter interval.
/// @return the scene over (x, t).
template <int ImageDim>
MovingBox<ImageDim, 1> moving_edge(std::array<std::int64_t, std::size_t{ImageDim}> direction, double position,
                                   double velocity) {
  return MovingBox<ImageDim, 1>(direction, position, 0.5, {velocity});
}

/// Motion blur: a bright box of a width moving along n over the shutter interval.
/// @param direction n.
/// @param position where the box starts along n at the shutter's opening.
/// @param width its width along n, in (0, 1).
/// @param velocity how far it moves along n during the shutter interval.
/// @return the scene over (x, t).
template <int ImageDim>
MovingBox<ImageDim, 1> moving_box(std::array<std::int64_t, std::size_t{ImageDim}> direction, double position,
                                  double width, double velocity) {
  return MovingBox<ImageDim, 1>(direction, position, width, {velocity});
}

/// A soft shadow: a strip occluder of a width between a lit receiver and a linear light
/// source. The light's point t ∈ [0, 1) casts the strip's shadow displaced by
/// penumbra·(t − ½) along n, so the shadow (0) is a moving box over the light's
/// parameter, lit (1) around it.
/// @param direction n.
/// @param position where the shadow of the light's centre starts along n.
/// @param width the shadow's width along n, in (0, 1).
/// @param penumbra how far the shadow moves along n from one end of the light to the other.
/// @return the scene over (x, light).
template <int ImageDim>
MovingBox<ImageDim, 1> soft_shadow(std::array<std::int64_t, std::size_t{ImageDim}> direction, double position,
                                   double width, double penumbra) {
  return MovingBox<ImageDim, 1>(direction, position - 0.5 * penumbra, width, {penumbra}, 0.0, 1.0);
}

/// Defocus: an edge seen through a square lens, each lens point u ∈ [0, 1)^p moving the
/// edge's image by blur·(u − ½), so the velocity along lens axis b is blur·n_b.
/// @param direction n.
/// @param position where the edge is along n through the lens's centre.
/// @param blur the circle of confusion's side, in image widths.
/// @return the scene over (x, lens).
template <int ImageDim>
MovingBox<ImageDim, ImageDim> defocused_edge(std::array<std::int64_t, std::size_t{ImageDim}> direction,
                                             double position, double blur) {
  std::array<double, std::size_t{ImageDim}> v{};
  double centre = 0.0;
  for (int b = 0; b < ImageDim; ++b) {
    v[static_cast<std::size_t>(b)] = blur * static_cast<double>(direction[static_cast<std::size_t>(b)]);
    centre += 0.5 * v[static_cast<std::size_t>(b)];
  }
  return MovingBox<ImageDim, ImageDim>(direction, position - centre, 0.5, v);
}

}  // namespace freqmc
