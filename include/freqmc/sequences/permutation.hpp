// SPDX-License-Identifier: MIT
// freqmc/sequences/permutation.hpp — a random permutation of [0, n) evaluated at one
// index: what stratified samplers use to decorrelate their dimension pairs.
#pragma once

#include <cstdint>

#include "freqmc/sequences/config.hpp"

namespace freqmc {
namespace detail {

/// A random permutation of [0, n), n ≥ 1, evaluated at i in expected O(1): a keyed
/// bijection of the w-bit words (the least w ≥ 2 with 2^w ≥ n) — multiplications by
/// odd numbers, additions and right xor-shifts, each invertible mod 2^w — applied
/// again until the value lands below n ("cycle walking", J. Black and P. Rogaway,
/// "Ciphers with arbitrary finite domains", CT-RSA 2002). The walk stays on i's cycle,
/// so the map is a bijection of [0, n); its expected length is below 2^w/n ≤ 2 for
/// n ≥ 3. Needs i < n (a cycle through i ≥ n may hold no value below n).
FREQMC_HOST_DEVICE constexpr std::uint32_t permute(std::uint32_t i, std::uint32_t n, std::uint64_t seed) noexcept {
  int w = 2;
  while (w < 32 && (std::uint64_t{1} << w) < n) ++w;
  const std::uint64_t mask = (std::uint64_t{1} << w) - 1;
  const auto k0 = static_cast<std::uint32_t>(seed), k1 = static_cast<std::uint32_t>(seed >> 32);
  std::uint64_t x = i;
  do {
    for (int round = 0; round < 2; ++round) {
      x = (x * (0x9E3779B1u | 1u)) & mask;
      x ^= x >> (w / 2 + 1);
      x = (x + (round ? k1 : k0)) & mask;
      x = (x * ((round ? k0 : k1) | 1u)) & mask;
      x ^= x >> (w / 2);
    }
  } while (x >= n);
  return static_cast<std::uint32_t>(x);
}

}  // namespace detail
}  // namespace freqmc
