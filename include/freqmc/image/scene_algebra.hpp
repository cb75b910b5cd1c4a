// SPDX-License-Identifier: MIT
// freqmc/image/scene_algebra.hpp — sums and products of the scenes of Durand (2011) §3.
//
// A sum f = f₁ + f₂ is linear in everything the analysis asks of a scene: its value, its
// true image, its weighted spectrum (the terms add at each frequency, the masses and what
// is left out add). A product f₁·f₂ convolves the spectra, ĝ = f̂₁ ⊛ f̂₂ ⊛_t ŵ; it is offered
// where both factors have a finite spectrum (a texture times a texture, or times a sum of
// textures): the product of an edge and anything else has no closed-form pixel reference
// here, and its spectrum would be a convolution of two infinite ones.
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <map>
#include <type_traits>
#include <utility>
#include <vector>

#include "freqmc/core/pattern.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/image/scene.hpp"

namespace freqmc {

namespace detail {

/// The terms of a spectrum merged per frequency, the zeros dropped.
template <int ImageDim, int IntegrationDim>
std::vector<SceneFrequency<ImageDim, IntegrationDim>> merge_terms(
    const std::vector<SceneFrequency<ImageDim, IntegrationDim>>& terms) {
  using Key = std::pair<std::array<std::int64_t, std::size_t{ImageDim}>, std::array<std::int64_t, std::size_t{IntegrationDim}>>;
  std::map<Key, std::complex<double>> merged;
  for (const auto& t : terms) merged[{t.image, t.integration}] += t.coefficient;
  std::vector<SceneFrequency<ImageDim, IntegrationDim>> out;
  out.reserve(merged.size());
  for (const auto& [key, c] : merged)
    if (c != std::complex<double>{}) out.push_back({key.first, key.second, c});
  return out;
}

template <class S, class = void>
struct has_spectrum_terms : std::false_type {};
template <class S>
struct has_spectrum_terms<S, std::void_t<decltype(std::declval<const S&>().spectrum_terms())>> : std::true_type {};

}  // namespace detail

/// f₁ + f₂ (see the file comment).
/// @tparam First a scene.
/// @tparam Second a scene of the same p and q.
template <class First, class Second>
class SceneSum {
  static_assert(First::image_dimensions == Second::image_dimensions &&
                    First::integration_dimensions == Second::integration_dimensions,
                "freqmc: the scenes of a sum must have the same image and integration axes");

 public:
  /// p.
  static constexpr int image_dimensions = First::image_dimensions;
  /// q.
  static constexpr int integration_dimensions = First::integration_dimensions;
  /// p + q.
  static constexpr int dimension = image_dimensions + integration_dimensions;
  /// The setup the sum is analysed under.
  using Setup = ImageSetup<image_dimensions, integration_dimensions>;

  /// @param first f₁.
  /// @param second f₂.
  SceneSum(First first, Second second) : first_(std::move(first)), second_(std::move(second)) {}

  /// @param y the joint point.
  /// @return f₁(y) + f₂(y).
  double operator()(const Point<dimension>& y) const { return first_(y) + second_(y); }

  /// @param setup the pixels, filter and weights.
  /// @return the true images added.
  std::vector<double> true_image(const Setup& setup) const {
    std::vector<double> image = first_.true_image(setup);
    const std::vector<double> other = second_.true_image(setup);
    for (std::size_t j = 0; j < image.size(); ++j) image[j] += other[j];
    return image;
  }

  /// @param setup the pixels, filter and weights.
  /// @param cut the truncation, applied to each scene.
  /// @return the terms added per frequency, the masses and what is left out added.
  WeightedSpectrum<image_dimensions, integration_dimensions> weighted_spectrum(const Setup& setup,
                                                                               const SceneTruncation& cut) const {
    auto out = first_.weighted_spectrum(setup, cut);
    const auto other = second_.weighted_spectrum(setup, cut);
    out.terms.insert(out.terms.end(), other.terms.begin(), other.terms.end());
    out.terms = detail::merge_terms(out.terms);
    out.mass += other.mass;
    out.left_out += other.left_out;
    return out;
  }

  /// The finite spectrum, where both scenes have one.
  /// @return f̂₁'s terms then f̂₂'s.
  template <class F = First, class = decltype(std::declval<const F&>().spectrum_terms()),
            class = decltype(std::declval<const Second&>().spectrum_terms())>
  std::vector<SceneFrequency<image_dimensions, integration_dimensions>> spectrum_terms() const {
    auto terms = first_.spectrum_terms();
    const auto other = second_.spectrum_terms();
    terms.insert(terms.end(), other.begin(), other.end());
    return terms;
  }

 private:
  First first_;
  Second second_;
};

/// f₁·f₂ of two scenes with finite spectra (see the file comment).
/// @tparam First a scene with spectrum_terms().
/// @tparam Second a scene of the same p and q with spectrum_terms().
template <class First, class Second>
class SceneProduct {
  static_assert(detail::has_spectrum_terms<First>::value && detail::has_spectrum_terms<Second>::value,
                "freqmc: SceneProduct multiplies scenes with finite spectra; an edge times a texture is "
                "TexturedBox (image/textured_box.hpp, scene_product(box, texture))");
  static_assert(First::image_dimensions == Second::image_dimensions &&
                    First::integration_dimensions == Second::integration_dimensions,
                "freqmc: the scenes of a product must have the same image and integration axes");

 public:
  /// p.
  static constexpr int image_dimensions = First::image_dimensions;
  /// q.
  static constexpr int integration_dimensions = First::integration_dimensions;
  /// p + q.
  static constexpr int dimension = image_dimensions + integration_dimensions;
  /// The setup the product is analysed under.
  using Setup = ImageSetup<image_dimensions, integration_dimensions>;

  /// @param first f₁, with a finite spectrum.
  /// @param second f₂, with a finite spectrum.
  SceneProduct(First first, Second second) : first_(std::move(first)), second_(std::move(second)) {}

  /// @param y the joint point.
  /// @return f₁(y)·f₂(y).
  double operator()(const Point<dimension>& y) const { return first_(y) * second_(y); }

  /// f̂₁ ⊛ f̂₂: every pair of terms, frequencies added, coefficients multiplied.
  /// @return the terms, merged per frequency.
  std::vector<SceneFrequency<image_dimensions, integration_dimensions>> spectrum_terms() const {
    const auto a = first_.spectrum_terms();
    const auto b = second_.spectrum_terms();
    std::vector<SceneFrequency<image_dimensions, integration_dimensions>> terms;
    terms.reserve(a.size() * b.size());
    for (const auto& s : a)
      for (const auto& t : b) {
        SceneFrequency<image_dimensions, integration_dimensions> u{};
        for (std::size_t d = 0; d < std::size_t{image_dimensions}; ++d) u.image[d] = s.image[d] + t.image[d];
        for (std::size_t d = 0; d < std::size_t{integration_dimensions}; ++d)
          u.integration[d] = s.integration[d] + t.integration[d];
        u.coefficient = s.coefficient * t.coefficient;
        terms.push_back(u);
      }
    return detail::merge_terms(terms);
  }

  /// @param setup the pixels, filter and weights.
  /// @return the true image from the product's finite spectrum.
  std::vector<double> true_image(const Setup& setup) const {
    return detail::finite_true_image(spectrum_terms(), setup);
  }

  /// @param setup the pixels, filter and weights.
  /// @param cut the weights' band R.
  /// @return ĝ = (f̂₁ ⊛ f̂₂) ⊛_t ŵ with its mass and what the band leaves out.
  WeightedSpectrum<image_dimensions, integration_dimensions> weighted_spectrum(const Setup& setup,
                                                                               const SceneTruncation& cut) const {
    return detail::finite_weighted_spectrum(spectrum_terms(), setup, cut);
  }

 private:
  First first_;
  Second second_;
};

/// @param first f₁.
/// @param second f₂, of the same axes.
/// @return f₁ + f₂.
template <class First, class Second>
SceneSum<First, Second> scene_sum(First first, Second second) {
  return {std::move(first), std::move(second)};
}

/// @param first f₁, with a finite spectrum.
/// @param second f₂, with a finite spectrum, of the same axes.
/// @return f₁·f₂.
template <class First, class Second>
SceneProduct<First, Second> scene_product(First first, Second second) {
  return {std::move(first), std::move(second)};
}

}  // namespace freqmc
