// SPDX-License-Identifier: MIT
// freqmc/image/prediction.hpp — the error image's spectrum from the spectra of the
// scene and the pattern, without rendering: the image analogue of the error as
// aliasing at DC (Durand 2011 §3, eqs. 22–26).
//
// Derivation (DESIGN.md's conventions; y = (x, t), k = (k_x, k_t)). Write g = f·w, the
// scene times the weights, so ĝ(a, β) = Σ_r f̂(a, β − r) ŵ(r), and h_j(y) = g(y) ℓ(x_j − x).
// Pixel j's error is the aliasing at DC of h_j (the 1-D error formula):
//   e_j = Σ_i w_i h_j(y_i) − ∫h_j = Σ_k ĥ_j(k) T(k),   T(k) = conj Ŝ(k) − [k = 0],
// and expanding ℓ(x_j − x) = Σ_m ℓ̂(m) e^{2πi m·(x_j − x)},
//   ĥ_j(k) = Σ_m ℓ̂(m) e^{2πi m·x_j} ĝ(k_x + m, k_t).
// The image spectrum Ê(ω) = P^{-p} Σ_j e_j e^{−2πi ω·x_j} keeps the m with m ≡ ω (mod P),
// m = ω + sP, where P^{-p} Σ_j e^{2πi sP·x_j} = (−1)^{Σ s} (the half-pixel centres):
//   Ê(ω) = Σ_{s ∈ Z^p} (−1)^{Σ s} ℓ̂(ω + sP) Σ_k T(k) ĝ(k_x + ω + sP, k_t),       (23)
// the replicas of the pixel grid s, each windowed by the filter ℓ̂, of the aliases of the
// scene by the pattern; the sum over k_t is eq. (23)'s integral over ω_t, and with the
// weights in ĝ the window is ŵ′ = ℓ̂·ŵ. For one pixel (P = 1, the box filter, ℓ̂(m) =
// [m = 0]) it is Ê(0) = Σ_k ĝ(k) T(k): the error at DC of g, as aliasing_error() gives.
// By Parseval the image's mean square error is Σ_ω |Ê(ω)|² (eqs. 24–26).
//
// Model only what the scene needs: ĝ is the list of terms (a, β) of the support the scene
// declares (image/scene.hpp: a finite spectrum times the weights' band, or a moving edge's
// harmonics and the window around its sheared line), so the pattern's spectrum is
// evaluated exactly at the frequencies (a − ω − sP, β) alone, |s_a| ≤ S:
// #terms × ((2S + 1)P)^p frequencies, not a (2K + 1)^{p+q} cube. What the truncation
// leaves out is bounded, with |T(k)| ≤ Σ|w_i| + 1, G ≥ Σ|ĝ| and G_tail ≥ Σ|ĝ| outside
// the support (the scene's mass and left_out), by
//   (Σ|w_i| + 1)·[L_tail·G + L·G_tail],
// L = Π_a Σ_s|λ̂|, L_tail ≥ Σ_{s outside} Π_a|λ̂| (≤ p·tail·L^{p−1}). The box filter's
// replica sum diverges, and so does an edge's Σ|ĝ|: there is no bound then.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/image/image_spectrum.hpp"
#include "freqmc/image/scene.hpp"
#include "freqmc/image/support_spectrum.hpp"

namespace freqmc {

/// The predicted spectrum of the error image, and what its truncation may leave out.
/// @tparam ImageDim p.
template <int ImageDim>
struct ImageErrorPrediction {
  /// Ê(ω) from the spectra, the replicas |s_a| ≤ S and the weights' band kept.
  ImageSpectrum<ImageDim> spectrum;
  /// S, the replicas of the pixel grid kept per axis.
  std::int64_t replicas = 0;
  /// The part of the scene's weighted spectrum kept.
  SceneTruncation truncation;
  /// ≥ |Ê(ω) − spectrum(ω)| for every ω, what the truncation leaves out; absent where no
  /// finite bound exists (the box filter).
  std::optional<double> truncation_bound;
  /// ≥ the rounding error of every spectrum(ω): the pattern's spectra's accuracy
  /// (support_spectrum_accuracy·Σ|w_i|, image/support_spectrum.hpp) and the sums',
  /// times Σ|ℓ̂ ĝ| over the terms kept.
  double rounding_bound = 0.0;
  /// The pattern's spectrum was evaluated at this many frequencies.
  std::size_t frequencies = 0;
};

namespace detail {

/// The aliases of the file comment for a scene's support and a pattern: Ŝ at every
/// (a − m, β), and for each ω the terms L·ĝ·T of eq. (23), L = (−1)^{Σs} ℓ̂(m), m = ω + sP.
template <int ImageDim, int IntegrationDim>
class ImageAliases {
 public:
  static constexpr int Dim = ImageDim + IntegrationDim;
  using Key = std::array<std::int64_t, std::size_t{Dim}>;

  template <class Scene, class Pattern>
  ImageAliases(const Scene& scene, const Pattern& pattern, const ImageSetup<ImageDim, IntegrationDim>& setup,
               std::int64_t replicas, const SceneTruncation& cut)
      : setup_(setup), replicas_(replicas) {
    check_scene<Scene, ImageDim, IntegrationDim>();
    static_assert(std::decay_t<Pattern>::dimension == Dim,
                  "freqmc: the pattern must cover the joint domain, image axes then integration axes");
    if (replicas < 0 || replicas > (std::int64_t{1} << 20))
      fail("the replicas of the pixel grid kept, S = ", replicas, ", must lie in [0, 2^20]");
    weighted_ = scene.weighted_spectrum(setup, cut);
    const std::int64_t P = setup.pixels();
    // m = ω + sP over [−SP, SP + P) per image axis: M values, M^p combinations.
    span_ = (2 * replicas + 1) * P;
    per_term_ = 1;
    for (int a = 0; a < ImageDim; ++a) per_term_ *= static_cast<std::size_t>(span_);
    // Every frequency a − m, β must stay where the phases are exact (core/phase.hpp).
    constexpr std::int64_t limit = std::int64_t{1} << 40;
    for (const auto& term : weighted_.terms) {
      for (std::int64_t a : term.image)
        if (std::abs(a) + span_ >= limit) fail("the scene's support reaches image frequency ", a, ", past the grid's 2^40");
      for (std::int64_t b : term.integration)
        if (std::abs(b) >= limit) fail("the scene's support reaches integration frequency ", b, ", past the grid's 2^40");
    }
    // Ŝ(a − m, β) for every term and m, column t, row lin(m) (image/support_spectrum.hpp).
    spectra_ = support_spectrum<ImageDim, IntegrationDim>(pattern, weighted_.terms, -replicas * P, span_);
    CompensatedSum abs_weights;
    for (std::size_t i = 0; i < pattern.size(); ++i) abs_weights.add(std::fabs(pattern.weight(i)));
    weight_mass_ = abs_weights.value();
    points_ = pattern.size();
  }

  /// visit(t, k, L·ĝ_t, T(k)) for every replica m = ω + sP and term t at image frequency ω
  /// (its linear index); returns max Σ|L ĝ| over the terms, for the rounding bound.
  template <class Visit>
  double for_each(std::size_t omega_index, Visit&& visit) const {
    const std::int64_t P = setup_.pixels();
    const auto omega = setup_.pixel(omega_index);
    const auto& g = weighted_.terms;
    const std::complex<double>* S = spectra_.data();
    CompensatedSum mass;
    std::array<std::int64_t, std::size_t{ImageDim}> s{};
    for (int a = 0; a < ImageDim; ++a) s[static_cast<std::size_t>(a)] = -replicas_;
    while (true) {
      std::array<std::int64_t, std::size_t{ImageDim}> m{};
      std::size_t lin = 0, stride = 1;
      std::int64_t parity = 0;
      for (int a = 0; a < ImageDim; ++a) {
        m[static_cast<std::size_t>(a)] = omega[static_cast<std::size_t>(a)] + s[static_cast<std::size_t>(a)] * P;
        lin += static_cast<std::size_t>(m[static_cast<std::size_t>(a)] + replicas_ * P) * stride;
        stride *= static_cast<std::size_t>(span_);
        parity += s[static_cast<std::size_t>(a)];
      }
      const double L = setup_.filter_spectrum(m) * ((parity & 1) != 0 ? -1.0 : 1.0);
      if (L != 0.0)
        for (std::size_t t = 0; t < g.size(); ++t) {
          // T(k) = conj Ŝ(k) − [k = 0], k = (a − m, β).
          Key k{};
          bool zero = true;
          for (int a = 0; a < ImageDim; ++a) {
            k[static_cast<std::size_t>(a)] = g[t].image[static_cast<std::size_t>(a)] - m[static_cast<std::size_t>(a)];
            zero = zero && k[static_cast<std::size_t>(a)] == 0;
          }
          for (int b = 0; b < IntegrationDim; ++b) {
            k[static_cast<std::size_t>(ImageDim + b)] = g[t].integration[static_cast<std::size_t>(b)];
            zero = zero && k[static_cast<std::size_t>(ImageDim + b)] == 0;
          }
          std::complex<double> T = std::conj(S[t * per_term_ + lin]);
          if (zero) T -= 1.0;
          visit(k, L * g[t].coefficient, T);
          mass.add(std::fabs(L) * std::abs(g[t].coefficient));
        }
      int a = 0;
      for (; a < ImageDim; ++a) {
        if (++s[static_cast<std::size_t>(a)] <= replicas_) break;
        s[static_cast<std::size_t>(a)] = -replicas_;
      }
      if (a == ImageDim) break;
    }
    return mass.value();
  }

  /// @return the frequencies where Ŝ was evaluated.
  std::size_t frequencies() const noexcept { return weighted_.terms.size() * per_term_; }
  /// The truncation bound of the file comment, ≥ |Ê(ω) − the kept sum| for every ω and
  /// every pattern with Σ|w_i| as this one's (so for every shift of it); +∞ if none.
  double truncation_bound() const {
    const PixelFilter& filter = setup_.filter();
    const double L_full = std::pow(filter.replica_sum_bound(), ImageDim);
    const double L_tail =
        ImageDim * filter.replica_tail_bound(replicas_) * std::pow(filter.replica_sum_bound(), ImageDim - 1);
    const double bound = (weight_mass_ + 1.0) * (L_tail * weighted_.mass + L_full * weighted_.left_out);
    return std::isfinite(bound) ? bound : std::numeric_limits<double>::infinity();
  }
  /// The rounding of a sum of terms of mass `window_mass` (file comment).
  double rounding_bound(double window_mass) const noexcept {
    const double eps = std::numeric_limits<double>::epsilon();
    return (support_spectrum_accuracy(points_, ImageDim, IntegrationDim) * weight_mass_ +
            8.0 * eps * (weight_mass_ + 1.0)) *
           window_mass;
  }

 private:
  const ImageSetup<ImageDim, IntegrationDim>& setup_;
  std::int64_t replicas_;
  WeightedSpectrum<ImageDim, IntegrationDim> weighted_;
  std::int64_t span_ = 0;
  std::size_t per_term_ = 1;
  Eigen::MatrixXcd spectra_;
  double weight_mass_ = 0.0;
  std::size_t points_ = 0;
};

}  // namespace detail

/// The error image's spectrum Ê(ω) from Ŝ and f̂ (see the file comment), without
/// rendering.
/// @tparam Scene a scene of the setup's p and q (image/scene.hpp).
/// @tparam Pattern a SamplingPattern<p + q> or its view, image axes first.
/// @param scene f.
/// @param pattern S over the joint domain.
/// @param setup the pixels, the filter and the weights.
/// @param replicas S ≥ 0, the replicas of the pixel grid kept per image axis.
/// @param cut the part of the scene's weighted spectrum kept (its harmonics H and band
///        R; a finite scene under the uniform weight needs neither).
/// @pre 0 ≤ S, H, R ≤ 2^20, every frequency of the support and its replicas below 2^40,
///      and the frequencies (the number of terms × ((2S + 1)P)^p) fit in memory (throws
///      freqmc::invalid_argument).
/// @return the prediction, its truncation bound (none for the box filter or an edge) and
///         rounding bound.
template <class Scene, class Pattern, int ImageDim, int IntegrationDim>
ImageErrorPrediction<ImageDim> predicted_error_spectrum(const Scene& scene, const Pattern& pattern,
                                                        const ImageSetup<ImageDim, IntegrationDim>& setup,
                                                        std::int64_t replicas, const SceneTruncation& cut = {}) {
  const detail::ImageAliases<ImageDim, IntegrationDim> aliases(scene, pattern, setup, replicas, cut);
  ImageErrorPrediction<ImageDim> out;
  out.replicas = replicas;
  out.truncation = cut;
  out.frequencies = aliases.frequencies();
  out.spectrum.pixels = setup.pixels();
  out.spectrum.values.assign(setup.pixel_count(), {0.0, 0.0});
  double window_mass = 0.0;  // max over ω of Σ |ℓ̂ ĝ| over the terms kept
  for (std::size_t w = 0; w < setup.pixel_count(); ++w) {
    CompensatedSum re, im;
    const double mass = aliases.for_each(w, [&](const auto&, std::complex<double> c, std::complex<double> T) {
      const std::complex<double> v = c * T;
      re.add(v.real());
      im.add(v.imag());
    });
    out.spectrum.values[w] = {re.value(), im.value()};
    window_mass = std::max(window_mass, mass);
  }
  out.rounding_bound = aliases.rounding_bound(window_mass);
  const double bound = aliases.truncation_bound();
  if (std::isfinite(bound)) out.truncation_bound = bound;
  return out;
}

/// The expected power of the error image's spectrum over a uniform random toroidal shift
/// of the pattern, and the expected image L2 error (see the file comment's expectation).
/// @tparam ImageDim p.
template <int ImageDim>
struct ExpectedImageError {
  /// P.
  std::int64_t pixels = 0;
  /// E|Ê(ω)|², ω as in ImageSpectrum.
  std::vector<double> power;
  /// Σ_ω E|Ê(ω)|²: the expected mean square pixel error (Parseval).
  double energy = 0.0;
  /// ≥ |E|Ê(ω)|² − power(ω)| for every ω from the truncation; absent where no finite bound
  /// exists (the box filter, an edge).
  std::optional<double> truncation_bound;
  /// The same for the energy (the sum over ω).
  std::optional<double> energy_bound;
  /// The pattern's spectrum was evaluated at this many frequencies.
  std::size_t frequencies = 0;
};

/// The error image's expected power spectrum under a uniform random toroidal shift Δ of
/// the pattern over the joint domain (a Cranley–Patterson rotation of the whole image
/// × time pattern), from Ŝ and f̂, without rendering. Shifting multiplies Ŝ(k) by
/// e^{−2πik·Δ}, so the cross terms of |Σ_k T(k) c_ω(k)|² average to zero and
///   E|Ê(ω)|² = Σ_k |T(k)|² |c_ω(k)|²,   c_ω(k) = Σ_s (−1)^{Σs} ℓ̂(ω + sP) ĝ(k_x + ω + sP, k_t),
/// |T(k)|² = |Ŝ(k)|² for k ≠ 0 and |Ŝ(0) − 1|² at k = 0. The truncation bound B of
/// predicted_error_spectrum holds for every shift, so |E|Ê|² − E|Ê_kept|²| ≤ B(2√E|Ê_kept|² + B)
/// (Cauchy–Schwarz).
/// @param scene f.
/// @param pattern the pattern before its shift, over the joint domain.
/// @param setup the pixels, the filter and the weights.
/// @param replicas S ≥ 0, the replicas of the pixel grid kept per image axis.
/// @param cut the part of the scene's weighted spectrum kept.
/// @pre as predicted_error_spectrum() (throws freqmc::invalid_argument).
/// @return E|Ê(ω)|², the expected L2 image error, and their truncation bounds.
template <class Scene, class Pattern, int ImageDim, int IntegrationDim>
ExpectedImageError<ImageDim> expected_error_spectrum(const Scene& scene, const Pattern& pattern,
                                                     const ImageSetup<ImageDim, IntegrationDim>& setup,
                                                     std::int64_t replicas, const SceneTruncation& cut = {}) {
  using Aliases = detail::ImageAliases<ImageDim, IntegrationDim>;
  const Aliases aliases(scene, pattern, setup, replicas, cut);
  ExpectedImageError<ImageDim> out;
  out.pixels = setup.pixels();
  out.frequencies = aliases.frequencies();
  out.power.assign(setup.pixel_count(), 0.0);
  const double B = aliases.truncation_bound();
  CompensatedSum energy, energy_bound;
  for (std::size_t w = 0; w < setup.pixel_count(); ++w) {
    // c_ω(k) gathers the terms of every replica that meet at the same k.
    std::map<typename Aliases::Key, std::pair<std::complex<double>, double>> c;
    aliases.for_each(w, [&](const typename Aliases::Key& k, std::complex<double> v, std::complex<double> T) {
      auto& entry = c[k];
      entry.first += v;
      entry.second = std::norm(T);
    });
    CompensatedSum power;
    for (const auto& [k, entry] : c) power.add(std::norm(entry.first) * entry.second);
    out.power[w] = power.value();
    energy.add(out.power[w]);
    energy_bound.add(B * (2.0 * std::sqrt(out.power[w]) + B));
  }
  out.energy = energy.value();
  if (std::isfinite(B)) {
    double worst = 0.0;
    for (double p : out.power) worst = std::max(worst, B * (2.0 * std::sqrt(p) + B));
    out.truncation_bound = worst;
    out.energy_bound = energy_bound.value();
  }
  return out;
}

}  // namespace freqmc
