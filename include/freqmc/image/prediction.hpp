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
#include <optional>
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
/// @pre 0 ≤ S, H, R ≤ 2^20, and the frequencies (the number of terms × ((2S + 1)P)^p) fit in memory and
///      below 2^48 (throws freqmc::invalid_argument).
/// @return the prediction, its truncation bound (none for the box filter) and rounding
///         bound.
template <class Scene, class Pattern, int ImageDim, int IntegrationDim>
ImageErrorPrediction<ImageDim> predicted_error_spectrum(const Scene& scene, const Pattern& pattern,
                                                        const ImageSetup<ImageDim, IntegrationDim>& setup,
                                                        std::int64_t replicas, const SceneTruncation& cut = {}) {
  constexpr int Dim = ImageDim + IntegrationDim;
  detail::check_scene<Scene, ImageDim, IntegrationDim>();
  static_assert(std::decay_t<Pattern>::dimension == Dim,
                "freqmc: the pattern must cover the joint domain, image axes then integration axes");
  if (replicas < 0 || replicas > (std::int64_t{1} << 20))
    detail::fail("the replicas of the pixel grid kept, S = ", replicas, ", must lie in [0, 2^20]");
  const std::int64_t P = setup.pixels();
  const WeightedSpectrum<ImageDim, IntegrationDim> weighted = scene.weighted_spectrum(setup, cut);
  const auto& g = weighted.terms;
  // m = ω + sP over [−SP, SP + P) per image axis: M values, M^p combinations.
  const std::int64_t span = (2 * replicas + 1) * P;
  std::size_t per_term = 1;
  for (int a = 0; a < ImageDim; ++a) per_term *= static_cast<std::size_t>(span);
  // Ŝ(a − m, β) for every term and m, column t, row lin(m) (image/support_spectrum.hpp).
  const Eigen::MatrixXcd spectra = detail::support_spectrum<ImageDim, IntegrationDim>(pattern, g, -replicas * P, span);
  const std::complex<double>* S = spectra.data();

  ImageErrorPrediction<ImageDim> out;
  out.replicas = replicas;
  out.truncation = cut;
  out.frequencies = g.size() * per_term;
  out.spectrum.pixels = P;
  out.spectrum.values.assign(setup.pixel_count(), {0.0, 0.0});
  double window_mass = 0.0;  // max over ω of Σ |ℓ̂ ĝ| over the terms kept
  for (std::size_t w = 0; w < setup.pixel_count(); ++w) {
    const auto omega = setup.pixel(w);
    CompensatedSum re, im, mass;
    std::array<std::int64_t, std::size_t{ImageDim}> s{};
    for (int a = 0; a < ImageDim; ++a) s[static_cast<std::size_t>(a)] = -replicas;
    while (true) {
      std::array<std::int64_t, std::size_t{ImageDim}> m{};
      std::size_t lin = 0, stride = 1;
      std::int64_t parity = 0;
      for (int a = 0; a < ImageDim; ++a) {
        m[static_cast<std::size_t>(a)] = omega[static_cast<std::size_t>(a)] + s[static_cast<std::size_t>(a)] * P;
        lin += static_cast<std::size_t>(m[static_cast<std::size_t>(a)] + replicas * P) * stride;
        stride *= static_cast<std::size_t>(span);
        parity += s[static_cast<std::size_t>(a)];
      }
      const double L = setup.filter_spectrum(m) * ((parity & 1) != 0 ? -1.0 : 1.0);
      if (L != 0.0)
        for (std::size_t t = 0; t < g.size(); ++t) {
          // T(k) = conj Ŝ(k) − [k = 0], k = (a − m, β).
          std::complex<double> T = std::conj(S[t * per_term + lin]);
          bool zero = true;
          for (int a = 0; a < ImageDim; ++a)
            zero = zero && g[t].image[static_cast<std::size_t>(a)] == m[static_cast<std::size_t>(a)];
          for (int b = 0; b < IntegrationDim; ++b) zero = zero && g[t].integration[static_cast<std::size_t>(b)] == 0;
          if (zero) T -= 1.0;
          const std::complex<double> v = L * g[t].coefficient * T;
          re.add(v.real());
          im.add(v.imag());
          mass.add(std::fabs(L) * std::abs(g[t].coefficient));
        }
      int a = 0;
      for (; a < ImageDim; ++a) {
        if (++s[static_cast<std::size_t>(a)] <= replicas) break;
        s[static_cast<std::size_t>(a)] = -replicas;
      }
      if (a == ImageDim) break;
    }
    out.spectrum.values[w] = {re.value(), im.value()};
    window_mass = std::max(window_mass, mass.value());
  }

  // The bounds (file comment).
  CompensatedSum abs_weights;
  for (std::size_t i = 0; i < pattern.size(); ++i) abs_weights.add(std::fabs(pattern.weight(i)));
  const double W1 = abs_weights.value();
  const double eps = std::numeric_limits<double>::epsilon();
  out.rounding_bound =
      (detail::support_spectrum_accuracy(pattern.size(), ImageDim, IntegrationDim) * W1 + 8.0 * eps * (W1 + 1.0)) * window_mass;
  const PixelFilter& filter = setup.filter();
  const double L_full = std::pow(filter.replica_sum_bound(), ImageDim);
  const double L_tail = ImageDim * filter.replica_tail_bound(replicas) * std::pow(filter.replica_sum_bound(), ImageDim - 1);
  const double bound = (W1 + 1.0) * (L_tail * weighted.mass + L_full * weighted.left_out);
  if (std::isfinite(bound)) out.truncation_bound = bound;
  return out;
}

}  // namespace freqmc
