// SPDX-License-Identifier: MIT
// tests/nets.hpp — the tests' one check of (0, m, 2)-nets in base 2.
//
// Points [first, first + 2^m) form a (0, m, 2)-net in base 2 when every elementary
// interval [a/2^i, (a+1)/2^i) × [b/2^(m−i), (b+1)/2^(m−i)), i = 0 … m, holds exactly one
// of them. The strata ⌊x·2^i⌋ of a coordinate x ∈ [0, 1) are exact (x·2^i is: a power of
// two). 2^m points of which no two share an interval of one shape fill all 2^m of them.
// Header-only and without freqmc's headers, so that the Eigen-free sampler battery can
// use it: patterns are taken through coordinate(axis, i), pairs as (x, y).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace nets {
namespace detail {

/// "" or what fails, for the points point(i) = (x, y), i ∈ [first, first + 2^m).
template <class Point>
std::string failure(const Point& point, std::size_t first, int m) {
  const std::size_t count = std::size_t{1} << m;
  for (std::size_t i = first; i < first + count; ++i) {
    const std::pair<double, double> p = point(i);
    if (!(p.first >= 0.0 && p.first < 1.0 && p.second >= 0.0 && p.second < 1.0))
      return "point " + std::to_string(i) + " (" + std::to_string(p.first) + ", " + std::to_string(p.second) +
             ") lies outside [0, 1)^2";
  }
  for (int a = 0; a <= m; ++a) {
    std::vector<std::size_t> owner(count, SIZE_MAX);
    for (std::size_t i = first; i < first + count; ++i) {
      const std::pair<double, double> p = point(i);
      const std::size_t cell = (static_cast<std::size_t>(std::ldexp(p.second, m - a)) << a) |
                               static_cast<std::size_t>(std::ldexp(p.first, a));
      if (owner[cell] != SIZE_MAX)
        return "block [" + std::to_string(first) + ", +2^" + std::to_string(m) + "), intervals 2^-" + std::to_string(a) +
               " x 2^-" + std::to_string(m - a) + ": points " + std::to_string(owner[cell]) + " and " +
               std::to_string(i) + " share one";
      owner[cell] = i;
    }
  }
  return "";
}

/// m with 2^m = n, or −1.
inline int log2_exact(std::size_t n) {
  int m = 0;
  while ((std::size_t{1} << m) < n) ++m;
  return (std::size_t{1} << m) == n ? m : -1;
}

}  // namespace detail

/// "" when points [first, first + 2^m) of a 2-D pattern (axes 0 and 1) form a
/// (0, m, 2)-net in base 2; otherwise what fails.
template <class Pattern>
std::string net_failure(const Pattern& p, std::size_t first, int m) {
  return detail::failure([&](std::size_t i) { return std::pair<double, double>(p.coordinate(0, i), p.coordinate(1, i)); },
                         first, m);
}
/// The same for points given as (x, y) pairs.
inline std::string net_failure(const std::vector<std::pair<double, double>>& p, std::size_t first, int m) {
  return detail::failure([&](std::size_t i) { return p[i]; }, first, m);
}

/// All the points (a power of two of them) form a (0, m, 2)-net in base 2.
template <class Points>
bool is_net(const Points& p) {
  const int m = detail::log2_exact(p.size());
  return m >= 0 && net_failure(p, 0, m).empty();
}

/// Every aligned block of 2^m points is a (0, m, 2)-net in base 2 (a trailing partial
/// block is not checked).
template <class Pattern>
bool blocks_are_nets(const Pattern& p, int m) {
  const std::size_t block = std::size_t{1} << m;
  for (std::size_t first = 0; first + block <= p.size(); first += block)
    if (!net_failure(p, first, m).empty()) return false;
  return true;
}

}  // namespace nets
