// SPDX-License-Identifier: MIT
// freqmc/image/scene.hpp — what a scene of Durand (2011) §3 is to the image analysis:
// f(x, t) over p image and q integration axes, declared at compile time, with its true
// image and its spectrum times the weights on the support the analysis asks for.
//
// A scene type has
//   static constexpr int image_dimensions, integration_dimensions;   // p, q
//   double operator()(const Point<p + q>& y) const;                   // f(x, t)
//   std::vector<double> true_image(const ImageSetup<p, q>&) const;    // I(x_j), eq. (21)
//   WeightedSpectrum<p, q> weighted_spectrum(const ImageSetup<p, q>&,
//                                            const SceneTruncation&) const;
// The weighted spectrum is ĝ = (f·w)^, ĝ(a, β) = ∫∫ f(x, t) w(t) e^{−2πi(a·x + β·t)} dx dt,
// the scene as the pixels see it through the weights: the analysis (image/prediction.hpp)
// evaluates the pattern's spectrum at the frequencies of its terms alone, so its cost grows
// with the support a scene declares, not with a (2K + 1)^{p+q} cube. Each scene says what
// the support leaves out (a bound on Σ|ĝ| outside it, infinite where ĝ is not absolutely
// summable, as at an edge).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <type_traits>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/image/image_setup.hpp"

namespace freqmc {

/// One term of a scene's spectrum: a coefficient at the joint frequency (image part,
/// integration part).
template <int ImageDim, int IntegrationDim>
struct SceneFrequency {
  /// The image frequency.
  std::array<std::int64_t, std::size_t{ImageDim}> image;
  /// The integration frequency.
  std::array<std::int64_t, std::size_t{IntegrationDim}> integration;
  /// The coefficient there (f̂, or ĝ in a WeightedSpectrum).
  std::complex<double> coefficient;
};

/// Which part of a scene's spectrum the analysis keeps.
struct SceneTruncation {
  /// H: the harmonics |k| ≤ H of a scene with an infinite profile (an edge's).
  std::int64_t harmonics = 64;
  /// R: per integration axis, the frequencies within R of where the scene's energy lies
  /// (the weights' band for a scene with a finite spectrum; the window around the
  /// sheared line β = −k·v for a moving profile).
  std::int64_t weight_band = 0;
};

/// ĝ = (f·w)^ on the support kept (see the file comment).
template <int ImageDim, int IntegrationDim>
struct WeightedSpectrum {
  /// The terms kept; a frequency appears at most once.
  std::vector<SceneFrequency<ImageDim, IntegrationDim>> terms;
  /// ≥ Σ|ĝ| over every frequency; infinite where ĝ is not absolutely summable.
  double mass = 0.0;
  /// ≥ Σ|ĝ| over the frequencies not kept; infinite where no finite bound exists.
  double left_out = 0.0;
};

namespace detail {

/// Refuses a truncation outside [0, 2^20] per parameter.
inline void check_truncation(const SceneTruncation& cut) {
  constexpr std::int64_t limit = std::int64_t{1} << 20;
  if (cut.harmonics < 0 || cut.harmonics > limit)
    fail("the scene's harmonics kept, H = ", cut.harmonics, ", must lie in [0, 2^20]");
  if (cut.weight_band < 0 || cut.weight_band > limit)
    fail("the scene's band kept, R = ", cut.weight_band, ", must lie in [0, 2^20]");
}

/// The scene's static interface against the setup's p and q, in plain words.
template <class Scene, int ImageDim, int IntegrationDim>
constexpr void check_scene() {
  static_assert(Scene::image_dimensions == ImageDim && Scene::integration_dimensions == IntegrationDim,
                "freqmc: the scene's image and integration axes must be the setup's");
}

/// ĝ = f̂ ⊛_t ŵ for a finite f̂ and the weights' band R, merged per frequency, with its
/// mass F·W and what the band leaves out, F·W_tail (F = Σ|f̂|, W = Π_b Σ|ŵ_b|).
template <int ImageDim, int IntegrationDim>
WeightedSpectrum<ImageDim, IntegrationDim> finite_weighted_spectrum(
    const std::vector<SceneFrequency<ImageDim, IntegrationDim>>& spectrum,
    const ImageSetup<ImageDim, IntegrationDim>& setup, const SceneTruncation& cut) {
  check_truncation(cut);
  using Key = std::array<std::int64_t, std::size_t{ImageDim + IntegrationDim}>;
  std::map<Key, std::complex<double>> merged;
  std::array<std::int64_t, std::size_t{IntegrationDim}> band{};
  for (int b = 0; b < IntegrationDim; ++b)
    band[static_cast<std::size_t>(b)] = setup.weight(b).band(cut.weight_band);
  CompensatedSum F;
  for (const auto& term : spectrum) {
    F.add(std::abs(term.coefficient));
    std::array<std::int64_t, std::size_t{IntegrationDim}> r{};
    for (int b = 0; b < IntegrationDim; ++b) r[static_cast<std::size_t>(b)] = -band[static_cast<std::size_t>(b)];
    while (true) {
      const double w = setup.weight_spectrum(r);
      if (w != 0.0) {
        Key key{};
        for (int a = 0; a < ImageDim; ++a) key[static_cast<std::size_t>(a)] = term.image[static_cast<std::size_t>(a)];
        for (int b = 0; b < IntegrationDim; ++b)
          key[static_cast<std::size_t>(ImageDim + b)] =
              term.integration[static_cast<std::size_t>(b)] + r[static_cast<std::size_t>(b)];
        merged[key] += term.coefficient * w;
      }
      int b = 0;  // the next r in the box, the first axis fastest
      for (; b < IntegrationDim; ++b) {
        if (++r[static_cast<std::size_t>(b)] <= band[static_cast<std::size_t>(b)]) break;
        r[static_cast<std::size_t>(b)] = -band[static_cast<std::size_t>(b)];
      }
      if (b == IntegrationDim) break;
    }
  }
  WeightedSpectrum<ImageDim, IntegrationDim> out;
  for (const auto& [key, c] : merged) {
    if (c == std::complex<double>{}) continue;
    SceneFrequency<ImageDim, IntegrationDim> t{};
    for (int a = 0; a < ImageDim; ++a) t.image[static_cast<std::size_t>(a)] = key[static_cast<std::size_t>(a)];
    for (int b = 0; b < IntegrationDim; ++b)
      t.integration[static_cast<std::size_t>(b)] = key[static_cast<std::size_t>(ImageDim + b)];
    t.coefficient = c;
    out.terms.push_back(t);
  }
  double W = 1.0, W_tail = 0.0;  // Π_b Σ|ŵ_b| and Σ over the r outside the band
  for (int b = 0; b < IntegrationDim; ++b) {
    const IntegrationWeight& w = setup.weight(b);
    W_tail = W_tail * w.spectrum_sum() + W * w.tail_bound(band[static_cast<std::size_t>(b)]);
    W *= w.spectrum_sum();
  }
  const double slack = 1.0 + 4.0 * static_cast<double>(spectrum.size() + 2) * std::numeric_limits<double>::epsilon();
  out.mass = F.value() * W * slack;
  out.left_out = F.value() * W_tail * slack;
  return out;
}

/// Σ_a a_a(2j_a + 1) mod 2P in [0, 2P): a·x_j mod 1 times 2P for the half-pixel centres
/// x_j = (j + ½)/P, exact in integers for any |a| < 2^40 and P ≤ 2^24.
template <int ImageDim>
std::int64_t pixel_numerator(const std::array<std::int64_t, std::size_t{ImageDim}>& a,
                             const std::array<std::int64_t, std::size_t{ImageDim}>& j, std::int64_t P) noexcept {
  const std::int64_t period = 2 * P;
  std::int64_t sum = 0;
  for (int d = 0; d < ImageDim; ++d) {
    const std::int64_t r = a[static_cast<std::size_t>(d)] % period;  // |r| < 2P ≤ 2^25
    sum = (sum + r * (2 * j[static_cast<std::size_t>(d)] + 1)) % period;
  }
  return sum < 0 ? sum + period : sum;
}

/// The turn a·x_j mod 1 of pixel j: pixel_numerator()/(2P), one rounding.
template <int ImageDim>
double pixel_turn(const std::array<std::int64_t, std::size_t{ImageDim}>& a,
                  const std::array<std::int64_t, std::size_t{ImageDim}>& j, std::int64_t P) noexcept {
  return static_cast<double>(pixel_numerator<ImageDim>(a, j, P)) / static_cast<double>(2 * P);
}

/// The true image (21) of a scene with a finite spectrum:
///   I(x_j) = Σ_{(a,b)} f̂(a, b) ℓ̂(a) ŵ(−b) e^{2πi a·x_j}
/// (∫ e^{2πi a·x} ℓ(x_j − x) dx = ℓ̂(a) e^{2πi a·x_j}, ∫ e^{2πi b·t} w(t) dt = ŵ(−b)).
template <int ImageDim, int IntegrationDim>
std::vector<double> finite_true_image(const std::vector<SceneFrequency<ImageDim, IntegrationDim>>& spectrum,
                                      const ImageSetup<ImageDim, IntegrationDim>& setup) {
  std::vector<double> image(setup.pixel_count(), 0.0);
  for (std::size_t index = 0; index < image.size(); ++index) {
    const auto j = setup.pixel(index);
    CompensatedSum sum;
    for (const auto& term : spectrum) {
      std::array<std::int64_t, std::size_t{IntegrationDim}> minus_b{};
      for (int b = 0; b < IntegrationDim; ++b)
        minus_b[static_cast<std::size_t>(b)] = -term.integration[static_cast<std::size_t>(b)];
      const double window = setup.filter_spectrum(term.image) * setup.weight_spectrum(minus_b);
      if (window == 0.0) continue;
      double s = 0, c = 0;
      sincos_turn(pixel_turn<ImageDim>(term.image, j, setup.pixels()), s, c);
      // Re(f̂ e^{2πiθ}) = Re f̂ cos − Im f̂ sin: a real scene's terms come in conjugate
      // pairs, so the imaginary parts cancel and the real parts are the image.
      sum.add(window * (term.coefficient.real() * c - term.coefficient.imag() * s));
    }
    image[index] = sum.value();
  }
  return image;
}

}  // namespace detail

/// The least band R whose support leaves out at most `tolerance` of Σ|ĝ| (the scene's
/// left_out), the harmonics H of `start` kept: the support a scene declares for a stated
/// tolerance. Found by doubling R, then bisecting (left_out decreases with R).
/// @tparam Scene a scene of the setup's p and q.
/// @param scene f.
/// @param setup the pixels, filter and weights.
/// @param tolerance the bound asked for on Σ|ĝ| outside the support, > 0.
/// @param start the truncation to start from (its H is kept, its R is the least tried).
/// @pre tolerance > 0 and finite; the scene's ĝ absolutely summable (a finite left_out),
///      and some R ≤ 2^20 reaching the tolerance (an edge's is not: throws
///      freqmc::invalid_argument, saying so).
/// @return the truncation {H, R}.
template <class Scene, int ImageDim, int IntegrationDim>
SceneTruncation support_for_tolerance(const Scene& scene, const ImageSetup<ImageDim, IntegrationDim>& setup,
                                      double tolerance, SceneTruncation start = {}) {
  detail::check_scene<Scene, ImageDim, IntegrationDim>();
  if (!(tolerance > 0.0) || !std::isfinite(tolerance))
    detail::fail("a support's tolerance ", tolerance, " must be positive and finite");
  detail::check_truncation(start);
  auto left_out = [&](std::int64_t R) { return scene.weighted_spectrum(setup, {start.harmonics, R}).left_out; };
  std::int64_t lo = start.weight_band;
  const double first = left_out(lo);
  if (first <= tolerance) return start;
  if (!std::isfinite(first))  // no finite bound at one band: the scene's are all infinite
    detail::fail("the scene's weighted spectrum is not absolutely summable (an edge's): no support holds what it "
                 "leaves out to a tolerance; choose its harmonics and band and check the prediction's convergence");
  std::int64_t hi = std::max<std::int64_t>(1, lo);
  while (left_out(hi) > tolerance) {
    lo = hi;
    if (hi >= (std::int64_t{1} << 20))
      detail::fail("no band up to 2^20 leaves out at most ", tolerance, " of the scene's spectrum");
    hi = std::min<std::int64_t>(2 * hi, std::int64_t{1} << 20);
  }
  while (hi - lo > 1) {  // left_out(lo) > tolerance ≥ left_out(hi)
    const std::int64_t mid = lo + (hi - lo) / 2;
    (left_out(mid) > tolerance ? lo : hi) = mid;
  }
  return {start.harmonics, hi};
}

}  // namespace freqmc
