// SPDX-License-Identifier: MIT
// freqmc/image/image_spectrum.hpp — the spectrum of an image across its pixels.
//
// For pixel values e_j at the centres x_j = (j + ½)/P, the image spectrum is
//   Ê(ω) = P^{-p} Σ_j e_j e^{−2πi ω·x_j},   ω ∈ [0, P)^p,
// the DFT with the pixel centres' half-pixel phase, normalized so that a constant image
// c has Ê(0) = c, and Parseval reads Σ_ω |Ê(ω)|² = P^{-p} Σ_j e_j² (the image's mean
// square). Phases are exact: ω(2j + 1) mod 2P in integers indexes a table of the 2P
// roots e^{−2πi m/(2P)}, each from sincos_turn() of an exact turn. The sums are
// compensated, one axis at a time: O(P^{p+1}).
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/image/image_setup.hpp"

namespace freqmc {

/// An image's spectrum across pixels (see the file comment), ω_0 fastest.
/// @tparam ImageDim p.
template <int ImageDim>
struct ImageSpectrum {
  /// P.
  std::int64_t pixels = 0;
  /// Ê(ω) for ω ∈ [0, P)^p at index ω_0 + P·ω_1.
  std::vector<std::complex<double>> values;

  /// Ê(ω).
  /// @param omega ω, each 0 ≤ ω_a < P (FREQMC_ASSERT).
  /// @return the coefficient.
  const std::complex<double>& at(const std::array<std::int64_t, std::size_t{ImageDim}>& omega) const {
    std::size_t index = 0;
    for (int a = ImageDim; a-- > 0;) {
      FREQMC_ASSERT(omega[static_cast<std::size_t>(a)] >= 0 && omega[static_cast<std::size_t>(a)] < pixels);
      index = index * static_cast<std::size_t>(pixels) + static_cast<std::size_t>(omega[static_cast<std::size_t>(a)]);
    }
    return values[index];
  }
  /// Σ_ω |Ê(ω)|²: by Parseval the image's mean square P^{-p} Σ_j e_j².
  /// @return the energy.
  double energy() const {
    CompensatedSum s;
    for (const auto& v : values) s.add(std::norm(v));
    return s.value();
  }
};

namespace detail {

/// e^{−2πi m/(2P)} for m ∈ [0, 2P).
inline std::vector<std::complex<double>> pixel_roots(std::int64_t P) {
  std::vector<std::complex<double>> roots(static_cast<std::size_t>(2 * P));
  for (std::int64_t m = 0; m < 2 * P; ++m) {
    // The turn −m/(2P) mod 1 taken in (−½, ½]: exact in integers, one rounding.
    const std::int64_t r = m > P ? m - 2 * P : m;
    double s = 0, c = 0;
    sincos_turn(-static_cast<double>(r) / static_cast<double>(2 * P), s, c);
    roots[static_cast<std::size_t>(m)] = {c, s};
  }
  return roots;
}

/// Refuses an image that is not P^p finite values; returns P^p.
template <int ImageDim>
std::size_t check_image(const std::vector<double>& image, std::int64_t pixels) {
  check_pixels<ImageDim>(pixels);
  const auto P = static_cast<std::size_t>(pixels);
  const std::size_t count = ImageDim == 1 ? P : P * P;
  if (image.size() != count) fail("an image of ", pixels, " pixels per axis has ", count, " values, not ", image.size());
  for (std::size_t j = 0; j < count; ++j)
    if (!std::isfinite(image[j])) fail("pixel ", j, " of the image is ", image[j], ", not finite");
  return count;
}

}  // namespace detail

/// The spectrum across pixels of an image of P^p pixels (j_0 fastest).
/// @tparam ImageDim p, 1 or 2.
/// @param image the pixel values.
/// @param pixels P.
/// @pre P ≥ 1, image.size() = P^p, every value finite (throws freqmc::invalid_argument).
/// @return Ê(ω) = P^{-p} Σ_j e_j e^{−2πi ω·x_j}.
template <int ImageDim>
ImageSpectrum<ImageDim> image_spectrum(const std::vector<double>& image, std::int64_t pixels) {
  static_assert(ImageDim == 1 || ImageDim == 2, "freqmc: an image has 1 or 2 axes");
  const std::size_t count = detail::check_image<ImageDim>(image, pixels);
  const auto P = static_cast<std::size_t>(pixels);
  const auto roots = detail::pixel_roots(pixels);
  const std::size_t period = 2 * P;
  // One axis: out[ω] = Σ_j in[j·stride] e^{−2πi ω(2j + 1)/(2P)}, compensated.
  const auto transform = [&](const std::complex<double>* in, std::size_t stride, std::complex<double>* out,
                             std::size_t out_stride) {
    for (std::size_t w = 0; w < P; ++w) {
      CompensatedSum re, im;
      std::size_t m = w % period;  // ω(2j + 1) mod 2P, advanced by 2ω per pixel
      const std::size_t step = (2 * w) % period;
      for (std::size_t j = 0; j < P; ++j) {
        const std::complex<double> v = in[j * stride] * roots[m];
        re.add(v.real());
        im.add(v.imag());
        m += step;
        if (m >= period) m -= period;
      }
      out[w * out_stride] = {re.value(), im.value()};
    }
  };
  ImageSpectrum<ImageDim> result;
  result.pixels = pixels;
  result.values.assign(count, {0.0, 0.0});
  std::vector<std::complex<double>> in(image.begin(), image.end());
  if constexpr (ImageDim == 1) {
    transform(in.data(), 1, result.values.data(), 1);
  } else {
    std::vector<std::complex<double>> rows(count);
    for (std::size_t y = 0; y < P; ++y) transform(in.data() + y * P, 1, rows.data() + y * P, 1);
    for (std::size_t w0 = 0; w0 < P; ++w0) transform(rows.data() + w0, P, result.values.data() + w0, P);
  }
  const double scale = 1.0 / static_cast<double>(count);
  for (auto& v : result.values) v *= scale;
  return result;
}

}  // namespace freqmc
