// SPDX-License-Identifier: MIT
// PNG output for the examples (not part of the library): power-spectrum heat maps and
// point plots, by stb_image_write (Debian's libstb-dev). Include it from one source
// file per program: it carries stb's implementation.
#pragma once

#include <freqmc/analysis/power.hpp>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace examples {

/// A perceptually ordered dark-blue → yellow ramp at t ∈ [0, 1].
inline std::array<unsigned char, 3> color(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double r = std::clamp(1.6 * t - 0.3, 0.0, 1.0), g = std::clamp(1.4 * t - 0.1, 0.0, 1.0) * 0.95,
               b = std::clamp(0.55 + 0.6 * std::sin(3.14159 * (t + 0.1)) - 0.7 * t, 0.0, 1.0);
  return {static_cast<unsigned char>(255 * r), static_cast<unsigned char>(255 * g), static_cast<unsigned char>(255 * b)};
}

inline void write_rgb(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb) {
  if (stbi_write_png(path.c_str(), width, height, 3, rgb.data(), width * 3) == 0)
    std::fprintf(stderr, "could not write %s\n", path.c_str());
}

/// The heat map of a 2-D power spectrum: log10 P mapped from [−2, 1] (0.01× to 10×
/// white noise) onto the ramp, DC at the center (shown at 1), k_1 upward.
inline void write_power_png(const std::string& path, const freqmc::PowerSpectrum<2>& p) {
  const auto K = p.grid().bound();
  const int side = static_cast<int>(2 * K + 1);
  const auto n = static_cast<std::size_t>(side);
  std::vector<unsigned char> rgb(n * n * 3);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const freqmc::Frequency<2> k{x - K, K - y};
      const double v = freqmc::max_norm<2>(k) == 0 ? 1.0 : p(k);
      const auto c = color((std::log10(std::max(v, 1e-300)) + 2.0) / 3.0);
      const std::size_t at = 3 * (static_cast<std::size_t>(y) * n + static_cast<std::size_t>(x));
      std::copy(c.begin(), c.end(), rgb.begin() + static_cast<std::ptrdiff_t>(at));
    }
  write_rgb(path, side, side, rgb);
}

/// A point plot: the first two coordinates of each point as a dark 2 × 2 dot on a
/// white square of `side` pixels, x to the right and y upward.
template <class Pattern>
void write_points_png(const std::string& path, const Pattern& pattern, int side = 512) {
  const auto n = static_cast<std::size_t>(side);
  std::vector<unsigned char> rgb(n * n * 3, 255);
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const auto p = pattern.point(i);
    const int x = std::min(side - 2, static_cast<int>(p(0) * side)), y = std::min(side - 2, static_cast<int>((1 - p(1)) * side));
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx)
        for (std::size_t c = 0; c < 3; ++c)
          rgb[3 * (static_cast<std::size_t>(y + dy) * n + static_cast<std::size_t>(x + dx)) + c] = c == 2 ? 120 : 20;
  }
  write_rgb(path, side, side, rgb);
}

}  // namespace examples
