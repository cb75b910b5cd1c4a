// SPDX-License-Identifier: MIT
// freqmc/image/fast_image_spectrum.hpp — an image's spectrum across pixels by FFTW, in
// O(P^p log P) where image_spectrum() takes O(P^{p+1}); needs FFTW (freqmc/fft.hpp).
//
// Ê(ω) = P^{-p} e^{−iπ Σ_a ω_a/P} X(ω), X the real-to-complex DFT of the pixels (the
// half-pixel phase of the centres from the exact roots of image_spectrum.hpp), and
// X(−ω) = conj X(ω) for the half FFTW leaves out. Accuracy: a Cooley–Tukey FFT errs in
// the 2-norm by at most log₂(n)·η·‖X‖₂, η = μ + γ₄(√2 + μ) ≈ 7ε for twiddles accurate
// to μ ≈ ε (Higham, "Accuracy and Stability of Numerical Algorithms", Thm. 24.2), and
// ‖X‖₂ = √n‖e‖₂, n = P^p; FFTW's other algorithms keep that order. So every |Ê(ω)|
// errs by at most fast_image_spectrum_accuracy(P)·‖e‖₂/√n, with a factor 2 of margin
// and the phase's and the scaling's roundings.
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/image/image_spectrum.hpp"
#include "freqmc/spectrum/fftw.hpp"

namespace freqmc {

/// The bound of the file comment: |Ê(ω) error| ≤ this·(P^{-p} Σ_j e_j²)^{1/2}.
/// @tparam ImageDim p.
/// @param pixels P.
/// @return 2·(7·log₂(P^p) + 4)·ε.
template <int ImageDim>
double fast_image_spectrum_accuracy(std::int64_t pixels) noexcept {
  const double n = std::pow(static_cast<double>(pixels), ImageDim);
  return 2.0 * (7.0 * std::log2(std::max(n, 2.0)) + 4.0) * std::numeric_limits<double>::epsilon();
}

/// The spectrum across pixels of an image of P^p pixels (j_0 fastest), by FFTW.
/// @tparam ImageDim p, 1 or 2.
/// @param image the pixel values.
/// @param pixels P.
/// @pre 1 ≤ P ≤ the image grid's limit, image.size() = P^p, every value finite (throws
///      freqmc::invalid_argument).
/// @return Ê(ω) = P^{-p} Σ_j e_j e^{−2πi ω·x_j}, within fast_image_spectrum_accuracy().
template <int ImageDim>
ImageSpectrum<ImageDim> fast_image_spectrum(const std::vector<double>& image, std::int64_t pixels) {
  static_assert(ImageDim == 1 || ImageDim == 2, "freqmc: an image has 1 or 2 axes");
  const std::size_t count = detail::check_image<ImageDim>(image, pixels);
  const auto P = static_cast<std::size_t>(pixels);
  // Row-major dims: (j_1, j_0) for an image, j_0 contiguous as in the pixel layout.
  const std::vector<int> dims(std::size_t{ImageDim}, static_cast<int>(pixels));
  const auto plan = fftw::plan(fftw::Kind::real_to_complex, dims);
  fftw::AlignedArray<double> in(count);
  const std::size_t half = P / 2 + 1;
  fftw::AlignedArray<std::complex<double>> out(plan->complex_size());
  for (std::size_t j = 0; j < count; ++j) in[j] = image[j];
  plan->execute(in.data(), out.data());

  const auto roots = detail::pixel_roots(pixels);  // e^{−2πi m/(2P)}
  const double scale = 1.0 / static_cast<double>(count);
  ImageSpectrum<ImageDim> result;
  result.pixels = pixels;
  result.values.resize(count);
  for (std::size_t index = 0; index < count; ++index) {
    const std::size_t w0 = index % P, w1 = ImageDim == 1 ? 0 : index / P;
    std::complex<double> x;
    if (w0 < half) {
      x = out[w1 * half + w0];
    } else {  // X(ω) = conj X(−ω)
      x = std::conj(out[((P - w1) % P) * half + (P - w0)]);
    }
    const std::size_t m = (w0 + w1) % (2 * P);  // e^{−iπ(ω_0 + ω_1)/P} = root[(ω_0 + ω_1) mod 2P]
    result.values[index] = x * roots[m] * scale;
  }
  return result;
}

}  // namespace freqmc
