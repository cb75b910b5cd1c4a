// SPDX-License-Identifier: MIT
// freqmc/image/error_analysis.hpp — what an error image's spectrum across pixels says
// about how the error looks (Durand 2011 §3): fine grain (white or blue) or structure.
//
// From the power |Ê(ω)|² of an error image (image/image_spectrum.hpp, or its FFT in
// image/fast_image_spectrum.hpp), with ω folded to the signed frequencies
// ω_a ∈ (−P/2, P/2] and its radius ρ = |ω| in cycles per image:
//   - the radial power: the mean of |Ê|² over each ring r − ½ ≤ ρ < r + ½;
//   - the anisotropy: per ring, the variance of |Ê|² over its mean squared (Lagae and
//     Dutré's measure; 1, that is 0 dB, for white noise, whose |Ê|² are exponential);
//   - the fraction of the error energy at ρ ≤ a cutoff (the mean error, ω = 0, included);
//   - the energy in the strongest frequencies: stripes put it into a few;
//   - the neighbour-pixel correlation along each axis, by Wiener–Khinchin from the same
//     power: ρ_a = Σ_ω |Ê|² cos(2πω_a/P) / Σ_ω |Ê|², which is Σ_j e_j e_{j+1_a} / Σ_j e_j²
//     on the torus of pixels.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/image/image_spectrum.hpp"

namespace freqmc {

/// The statistics of an error image's spectrum (see the file comment).
/// @tparam ImageDim p.
template <int ImageDim>
struct ErrorImageAnalysis {
  /// P.
  std::int64_t pixels = 0;
  /// |Ê(ω)|², ω ∈ [0, P)^p at index ω_0 + P·ω_1 (as ImageSpectrum).
  std::vector<double> power;
  /// Σ_ω |Ê(ω)|², the image's mean square error (Parseval).
  double energy = 0.0;
  /// Per ring r = 0, 1, …: the frequencies in it.
  std::vector<std::size_t> ring_count;
  /// Per ring: the mean of |Ê|² (0 for an empty ring).
  std::vector<double> radial_power;
  /// Per ring: the variance of |Ê|² over its mean squared (0 for an empty ring or one
  /// without power).
  std::vector<double> anisotropy;
  /// ρ_a, the correlation of neighbouring pixels along each axis.
  std::array<double, std::size_t{ImageDim}> neighbour_correlation{};

  /// The signed frequency of an index on one axis, in (−P/2, P/2].
  /// @param w the index, in [0, P).
  /// @return w or w − P.
  std::int64_t signed_frequency(std::int64_t w) const noexcept { return 2 * w <= pixels ? w : w - pixels; }
  /// The radius |ω| of a frequency index, in cycles per image.
  /// @param index ω_0 + P·ω_1.
  /// @return the radius.
  double radius(std::size_t index) const noexcept {
    double r2 = 0;
    for (int a = 0; a < ImageDim; ++a) {
      const auto w = static_cast<double>(signed_frequency(static_cast<std::int64_t>(index % static_cast<std::size_t>(pixels))));
      r2 += w * w;
      index /= static_cast<std::size_t>(pixels);
    }
    return std::sqrt(r2);
  }
  /// The fraction of the error energy at radii |ω| ≤ cutoff.
  /// @param cutoff in cycles per image, ≥ 0.
  /// @pre cutoff ≥ 0 and not NaN (throws freqmc::invalid_argument).
  /// @return in [0, 1]; 0 for an image without error.
  double low_frequency_fraction(double cutoff) const {
    if (!(cutoff >= 0.0)) detail::fail("the low-frequency cutoff ", cutoff, " must be ≥ 0");
    CompensatedSum low;
    for (std::size_t i = 0; i < power.size(); ++i)
      if (radius(i) <= cutoff) low.add(power[i]);
    return energy > 0.0 ? std::min(1.0, low.value() / energy) : 0.0;
  }
  /// The fraction of the error energy in the `count` strongest frequencies.
  /// @param count how many, ≤ P^p.
  /// @pre count ≤ P^p (throws freqmc::invalid_argument).
  /// @return in [0, 1]; 0 for an image without error.
  double strongest_fraction(std::size_t count) const {
    if (count > power.size()) detail::fail("the strongest ", count, " of ", power.size(), " frequencies do not exist");
    std::vector<double> sorted(power);
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(count), sorted.end(),
                     std::greater<double>());
    CompensatedSum top;
    for (std::size_t i = 0; i < count; ++i) top.add(sorted[i]);
    return energy > 0.0 ? std::min(1.0, top.value() / energy) : 0.0;
  }
};

/// The statistics of an error image from its spectrum (see the file comment).
/// @param spectrum Ê, exact (image_spectrum) or fast (fast_image_spectrum).
/// @pre a spectrum of P^p finite values, 1 ≤ P (throws freqmc::invalid_argument).
/// @return the power, radial power, anisotropy and neighbour correlation.
template <int ImageDim>
ErrorImageAnalysis<ImageDim> analyze_error_spectrum(const ImageSpectrum<ImageDim>& spectrum) {
  detail::check_pixels<ImageDim>(spectrum.pixels);
  const auto P = static_cast<std::size_t>(spectrum.pixels);
  const std::size_t count = ImageDim == 1 ? P : P * P;
  if (spectrum.values.size() != count)
    detail::fail("a spectrum of ", spectrum.pixels, " pixels per axis has ", count, " values, not ",
                 spectrum.values.size());
  ErrorImageAnalysis<ImageDim> out;
  out.pixels = spectrum.pixels;
  out.power.resize(count);
  CompensatedSum energy;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& v = spectrum.values[i];
    if (!std::isfinite(v.real()) || !std::isfinite(v.imag()))
      detail::fail("the spectrum's value ", i, " is ", v, ", not finite");
    out.power[i] = std::norm(v);
    energy.add(out.power[i]);
  }
  out.energy = energy.value();
  // Rings r = round(ρ), up to √p·P/2.
  const auto rings = static_cast<std::size_t>(std::floor(std::sqrt(double{ImageDim}) * 0.5 * static_cast<double>(P) + 0.5)) + 1;
  std::vector<CompensatedSum> sum(rings), square(rings);
  out.ring_count.assign(rings, 0);
  for (std::size_t i = 0; i < count; ++i) {
    const auto r = static_cast<std::size_t>(std::floor(out.radius(i) + 0.5));
    ++out.ring_count[r];
    sum[r].add(out.power[i]);
    square[r].add(out.power[i] * out.power[i]);
  }
  out.radial_power.assign(rings, 0.0);
  out.anisotropy.assign(rings, 0.0);
  for (std::size_t r = 0; r < rings; ++r) {
    if (out.ring_count[r] == 0) continue;
    const auto n = static_cast<double>(out.ring_count[r]);
    const double mean = sum[r].value() / n;
    out.radial_power[r] = mean;
    if (mean > 0.0) out.anisotropy[r] = std::max(0.0, square[r].value() / n - mean * mean) / (mean * mean);
  }
  // Wiener–Khinchin: cos(2πω_a/P) from the exact turn ω_a/P.
  for (int a = 0; a < ImageDim; ++a) {
    CompensatedSum c;
    std::size_t stride = a == 0 ? 1 : P;
    for (std::size_t i = 0; i < count; ++i) {
      const auto w = static_cast<std::int64_t>((i / stride) % P);
      double s = 0, cs = 0;
      detail::sincos_turn(static_cast<double>(out.signed_frequency(w)) / static_cast<double>(P), s, cs);
      c.add(out.power[i] * cs);
    }
    out.neighbour_correlation[static_cast<std::size_t>(a)] = out.energy > 0.0 ? c.value() / out.energy : 0.0;
  }
  return out;
}

/// The statistics of an error image (its exact spectrum, image_spectrum()).
/// @param image the P^p pixel errors, j_0 fastest.
/// @param pixels P.
/// @pre 1 ≤ P, image.size() = P^p, every value finite (throws freqmc::invalid_argument).
/// @return the power, radial power, anisotropy and neighbour correlation.
template <int ImageDim>
ErrorImageAnalysis<ImageDim> analyze_error_image(const std::vector<double>& image, std::int64_t pixels) {
  return analyze_error_spectrum<ImageDim>(image_spectrum<ImageDim>(image, pixels));
}

}  // namespace freqmc
