// SPDX-License-Identifier: MIT
// freqmc/image/textured_box.hpp — an edge times a texture (Durand 2011 §3): a moving box
// whose inside and outside carry a texture of finite spectrum, f = f_box·f_tex, the
// product of scene_product(box, texture).
//
// Spectrum: MovingBox::modulated_spectrum(), the texture's terms shifting the box's
// sheared spectrum, ĝ(a, β) = Σ_t c_t ĝ_box,w(a − a_t, β − b_t) (the weights act once, on
// the product); an edge's Σ|ĝ| diverges, so no truncation bound exists (the prediction
// converges as the support grows). True image: MovingBox::modulated_image(), the box's
// series folded on the pixel grid, to 10^-13 of the scene's mass.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/image/moving_box.hpp"
#include "freqmc/image/scene.hpp"
#include "freqmc/image/scene_algebra.hpp"

namespace freqmc {

/// A moving box times a texture of finite spectrum (see the file comment).
/// @tparam ImageDim p.
/// @tparam IntegrationDim q.
/// @tparam Texture a scene with spectrum_terms() (MovingTexture, or sums and products of them).
template <int ImageDim, int IntegrationDim, class Texture>
class TexturedBox {
  static_assert(detail::has_spectrum_terms<Texture>::value,
                "freqmc: a textured box's texture needs a finite spectrum; an edge times an edge is "
                "MovingRectangle (image/moving_rectangle.hpp)");
  static_assert(Texture::image_dimensions == ImageDim && Texture::integration_dimensions == IntegrationDim,
                "freqmc: the box and the texture of a product must have the same image and integration axes");

 public:
  /// p.
  static constexpr int image_dimensions = ImageDim;
  /// q.
  static constexpr int integration_dimensions = IntegrationDim;
  /// p + q.
  static constexpr int dimension = ImageDim + IntegrationDim;
  /// The setup it is analysed under.
  using Setup = ImageSetup<ImageDim, IntegrationDim>;

  /// @param box the edge.
  /// @param texture the texture, with a finite spectrum.
  TexturedBox(MovingBox<ImageDim, IntegrationDim> box, Texture texture)
      : box_(std::move(box)), texture_(std::move(texture)) {}

  /// @param y the joint point.
  /// @return f_box(y)·f_tex(y).
  double operator()(const Point<dimension>& y) const { return box_(y) * texture_(y); }

  /// @param setup the pixels, filter and weights.
  /// @pre MovingBox::modulated_image()'s preconditions (throws freqmc::invalid_argument).
  /// @return the true image, the real part of the box's modulated series.
  std::vector<double> true_image(const Setup& setup) const {
    std::vector<double> image;
    for (const auto& v : box_.modulated_image(setup, texture_.spectrum_terms())) image.push_back(v.real());
    return image;
  }

  /// @param setup the pixels, filter and weights.
  /// @param cut the box's harmonics H and window R, per texture term.
  /// @pre 0 ≤ H, R ≤ 2^20 and the support within 2^26 terms (throws freqmc::invalid_argument).
  /// @return the terms merged per frequency; mass and left_out infinite (an edge's).
  WeightedSpectrum<ImageDim, IntegrationDim> weighted_spectrum(const Setup& setup, const SceneTruncation& cut) const {
    WeightedSpectrum<ImageDim, IntegrationDim> out;
    out.terms = detail::merge_terms(box_.modulated_spectrum(setup, texture_.spectrum_terms(), cut));
    out.mass = out.left_out = std::numeric_limits<double>::infinity();
    return out;
  }

 private:
  MovingBox<ImageDim, IntegrationDim> box_;
  Texture texture_;
};

/// @param box an edge.
/// @param texture a scene with a finite spectrum, of the same axes.
/// @return box·texture.
template <int ImageDim, int IntegrationDim, class Texture>
TexturedBox<ImageDim, IntegrationDim, Texture> scene_product(MovingBox<ImageDim, IntegrationDim> box, Texture texture) {
  return {std::move(box), std::move(texture)};
}
/// @param texture a scene with a finite spectrum.
/// @param box an edge, of the same axes.
/// @return texture·box.
template <int ImageDim, int IntegrationDim, class Texture>
TexturedBox<ImageDim, IntegrationDim, Texture> scene_product(Texture texture, MovingBox<ImageDim, IntegrationDim> box) {
  return {std::move(box), std::move(texture)};
}

}  // namespace freqmc
