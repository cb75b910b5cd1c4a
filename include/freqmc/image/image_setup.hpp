// SPDX-License-Identifier: MIT
// freqmc/image/image_setup.hpp — the image of Durand (2011) §3: P pixels per axis on
// the image torus [0, 1)^p, a pixel filter, and a weight per integration axis.
//
// The joint domain is [0, 1)^{p+q}: a point y = (x, t) has its p image coordinates
// first, then its q integration coordinates (time, lens u and v, a light's parameter).
// Pixel j = (j_0, …, j_{p−1}), 0 ≤ j_a < P, is centred at x_j = (j + ½)/P and stored at
// the linear index j_0 + P·j_1 (x fastest, as an image's rows). The true image is
//   I(x_j) = ∫∫ f(x, t) ℓ(x_j − x) w(t) dx dt                                   (21)
// with ℓ the pixel filter (image/filter.hpp) and w(t) = Π_b w_b(t_b) the weights
// (image/weight.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/image/filter.hpp"
#include "freqmc/image/weight.hpp"

namespace freqmc {

namespace detail {

/// The largest P of an image of p axes: pixel phases ω(2j + 1) mod 2P stay exact
/// integers, and P^p pixels and their spectrum fit in memory.
template <int ImageDim>
inline constexpr std::int64_t kMaxPixels = ImageDim == 1 ? (std::int64_t{1} << 24) : (std::int64_t{1} << 14);

/// Refuses P outside [1, kMaxPixels]: the one check of every image function.
template <int ImageDim>
void check_pixels(std::int64_t pixels) {
  if (pixels < 1 || pixels > kMaxPixels<ImageDim>)
    fail("an image of ", ImageDim, " axes needs 1 to ", kMaxPixels<ImageDim>, " pixels per axis, not ", pixels);
}

}  // namespace detail

/// P pixels per image axis, the pixel filter and the integration axes' weights.
/// @tparam ImageDim p, the image axes (1: a scanline, 2: an image).
/// @tparam IntegrationDim q, the integration axes (time, lens, light), q ≥ 0.
template <int ImageDim, int IntegrationDim>
class ImageSetup {
  static_assert(ImageDim == 1 || ImageDim == 2, "freqmc: an image has 1 (a scanline) or 2 image axes");
  static_assert(IntegrationDim >= 0 && IntegrationDim <= 3, "freqmc: an image integrates over 0 to 3 axes");

 public:
  /// p.
  static constexpr int image_dimensions = ImageDim;
  /// q.
  static constexpr int integration_dimensions = IntegrationDim;
  /// p + q, the joint domain's dimension.
  static constexpr int dimension = ImageDim + IntegrationDim;
  /// The largest P (detail::kMaxPixels).
  static constexpr std::int64_t max_pixels = detail::kMaxPixels<ImageDim>;

  /// @param pixels P, per image axis.
  /// @param filter the pixel filter.
  /// @param weights the weight of each integration axis.
  /// @pre 1 ≤ P ≤ max_pixels (throws freqmc::invalid_argument).
  ImageSetup(std::int64_t pixels, PixelFilter filter, std::array<IntegrationWeight, std::size_t{IntegrationDim}> weights = {})
      : pixels_(pixels), filter_(filter), weights_(weights) {
    detail::check_pixels<ImageDim>(pixels);
  }

  /// @return P.
  std::int64_t pixels() const noexcept { return pixels_; }
  /// @return P^p, the pixels of the image.
  std::size_t pixel_count() const noexcept {
    std::size_t n = 1;
    for (int a = 0; a < ImageDim; ++a) n *= static_cast<std::size_t>(pixels_);
    return n;
  }
  /// @return the pixel filter ℓ.
  const PixelFilter& filter() const noexcept { return filter_; }
  /// @param b the integration axis, 0 ≤ b < q.
  /// @return its weight w_b.
  const IntegrationWeight& weight(int b) const { return weights_[static_cast<std::size_t>(b)]; }
  /// @return every integration axis's weight.
  const std::array<IntegrationWeight, std::size_t{IntegrationDim}>& weights() const noexcept { return weights_; }

  /// The pixel at a linear index.
  /// @param index the linear index, < pixel_count().
  /// @return its coordinates j, j_0 fastest.
  std::array<std::int64_t, std::size_t{ImageDim}> pixel(std::size_t index) const noexcept {
    std::array<std::int64_t, std::size_t{ImageDim}> j{};
    for (int a = 0; a < ImageDim; ++a) {
      j[static_cast<std::size_t>(a)] = static_cast<std::int64_t>(index % static_cast<std::size_t>(pixels_));
      index /= static_cast<std::size_t>(pixels_);
    }
    return j;
  }
  /// ℓ̂(m) = Π_a λ̂(m_a/P).
  /// @param m the image frequency.
  /// @return the filter's coefficient.
  double filter_spectrum(const std::array<std::int64_t, std::size_t{ImageDim}>& m) const noexcept {
    double v = 1.0;
    for (int a = 0; a < ImageDim; ++a)
      v *= filter_.spectrum(static_cast<double>(m[static_cast<std::size_t>(a)]) / static_cast<double>(pixels_));
    return v;
  }
  /// ŵ(r) = Π_b ŵ_b(r_b).
  /// @param r the integration frequency.
  /// @return the weights' coefficient.
  double weight_spectrum(const std::array<std::int64_t, std::size_t{IntegrationDim}>& r) const noexcept {
    double v = 1.0;
    for (int b = 0; b < IntegrationDim; ++b)
      v *= weights_[static_cast<std::size_t>(b)].spectrum(r[static_cast<std::size_t>(b)]);
    return v;
  }
  /// w(t) = Π_b w_b(t_b) of a joint point's integration coordinates.
  /// @param t the q integration coordinates.
  /// @return the weight.
  double weight_at(const double* t) const noexcept {
    double v = 1.0;
    for (int b = 0; b < IntegrationDim; ++b) v *= weights_[static_cast<std::size_t>(b)](t[b]);
    return v;
  }

 private:
  std::int64_t pixels_;
  PixelFilter filter_;
  std::array<IntegrationWeight, std::size_t{IntegrationDim}> weights_;
};

}  // namespace freqmc
