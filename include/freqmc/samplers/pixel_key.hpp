// SPDX-License-Identifier: MIT
// freqmc/samplers/pixel_key.hpp — Pixel: the 64-bit key a per-pixel query names its
// pixel by.
#pragma once

#include <cstdint>

namespace freqmc {
namespace samplers {

/// A pixel: (x, y) packed into 64 bits, or any 64-bit key (a pixel index, a hash of a
/// path vertex, …).
struct Pixel {
  /// The key: x in the low 32 bits, y in the high 32 (or any key).
  std::uint64_t key = 0;

  /// @param x the pixel's column.
  /// @param y the pixel's row.
  /// @return the pixel of key x + 2^32·y.
  static constexpr Pixel at(std::uint32_t x, std::uint32_t y) noexcept {
    return Pixel{std::uint64_t{x} | (std::uint64_t{y} << 32)};
  }
  /// @param key any 64-bit key.
  /// @return the pixel of that key.
  static constexpr Pixel from_key(std::uint64_t key) noexcept { return Pixel{key}; }
  /// @return x, the key's low 32 bits.
  constexpr std::uint32_t x() const noexcept { return static_cast<std::uint32_t>(key); }
  /// @return y, the key's high 32 bits.
  constexpr std::uint32_t y() const noexcept { return static_cast<std::uint32_t>(key >> 32); }
};

}  // namespace samplers
}  // namespace freqmc
