// SPDX-License-Identifier: MIT
// freqmc/samplers/contract.hpp — what a per-pixel sampler is: the PixelSampler
// contract that ZOrder, the bridge to the analyses (bridge.hpp) and a renderer's own
// sampler share.
//
// A type S is a pixel sampler when, for a const S& s,
//   s.value(Pixel, std::uint32_t index, std::uint32_t dimension)   → double in [0, 1)
//   s.index_bits()           → int: indices below 2^index_bits() are sample indices
//   s.samples_per_pixel()    → std::uint64_t: how many indices are valid (≤ 2^index_bits)
//   s.dimensions()           → std::uint64_t: how many dimensions it holds (2^32: any)
// freqmc's samplers also say seed() and decorrelation(), and value() is noexcept
// (FREQMC_NOEXCEPT) with its preconditions under FREQMC_ASSERT. A sampler written
// elsewhere takes part by an adaptor of a few lines (tests/test_pixel_contract.cpp
// wraps one with get1D/get2D calls).
#pragma once

#include <cstdint>
#include <type_traits>
#include <utility>

#include "freqmc/samplers/pixel.hpp"

namespace freqmc {
namespace detail {

template <class S, class = void>
struct has_pixel_value : std::false_type {};
template <class S>
struct has_pixel_value<S, std::void_t<decltype(std::declval<const S&>().value(samplers::Pixel{}, std::uint32_t{},
                                                                               std::uint32_t{}))>>
    : std::is_convertible<decltype(std::declval<const S&>().value(samplers::Pixel{}, std::uint32_t{}, std::uint32_t{})),
                          double> {};

template <class S, class = void>
struct has_sampler_index_bits : std::false_type {};
template <class S>
struct has_sampler_index_bits<S, std::void_t<decltype(std::declval<const S&>().index_bits())>>
    : std::is_convertible<decltype(std::declval<const S&>().index_bits()), int> {};

template <class S, class = void>
struct has_samples_per_pixel : std::false_type {};
template <class S>
struct has_samples_per_pixel<S, std::void_t<decltype(std::declval<const S&>().samples_per_pixel())>>
    : std::is_convertible<decltype(std::declval<const S&>().samples_per_pixel()), std::uint64_t> {};

template <class S, class = void>
struct has_sampler_dimensions : std::false_type {};
template <class S>
struct has_sampler_dimensions<S, std::void_t<decltype(std::declval<const S&>().dimensions())>>
    : std::is_convertible<decltype(std::declval<const S&>().dimensions()), std::uint64_t> {};

}  // namespace detail

namespace samplers {

/// S keeps the PixelSampler contract (see the file comment).
template <class S>
inline constexpr bool is_pixel_sampler_v =
    detail::has_pixel_value<S>::value && detail::has_sampler_index_bits<S>::value &&
    detail::has_samples_per_pixel<S>::value && detail::has_sampler_dimensions<S>::value;

#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
/// C++20: `is_pixel_sampler_v<S>`.
template <class S>
concept PixelSampler = is_pixel_sampler_v<S>;
#endif

}  // namespace samplers

namespace detail {

/// Fails to compile, saying what is missing, unless S keeps the contract.
template <class S>
constexpr void require_pixel_sampler() noexcept {
  static_assert(has_pixel_value<S>::value,
                "freqmc: a pixel sampler needs double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const");
  static_assert(has_sampler_index_bits<S>::value,
                "freqmc: a pixel sampler needs int index_bits() const: indices below 2^index_bits() are samples");
  static_assert(has_samples_per_pixel<S>::value,
                "freqmc: a pixel sampler needs std::uint64_t samples_per_pixel() const: how many indices are valid");
  static_assert(has_sampler_dimensions<S>::value,
                "freqmc: a pixel sampler needs std::uint64_t dimensions() const: how many dimensions it holds "
                "(2^32 for any)");
}

}  // namespace detail
}  // namespace freqmc
