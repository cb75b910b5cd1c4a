// SPDX-License-Identifier: MIT
// freqmc/core/constants.hpp — the constants every part shares: π, once.
#pragma once

namespace freqmc {
namespace detail {

/// π to 36 digits, as long double (rounded once) and as double (correctly rounded).
inline constexpr long double kPi = 3.141592653589793238462643383279502884L;
inline constexpr double pi = 3.14159265358979323846;

}  // namespace detail
}  // namespace freqmc
