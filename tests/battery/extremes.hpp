// SPDX-License-Identifier: MIT
// The extreme values the core and integrand batteries feed to the library.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace battery {

inline constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
inline constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
inline constexpr std::int64_t k48 = std::int64_t{1} << 48;  // FrequencyGrid::max_bound
inline constexpr std::uint64_t kU64Max = std::numeric_limits<std::uint64_t>::max();
inline constexpr std::size_t kSizeMax = std::numeric_limits<std::size_t>::max();
inline const double kNaN = std::numeric_limits<double>::quiet_NaN();
inline const double kInf = std::numeric_limits<double>::infinity();
inline const double kMaxDouble = std::numeric_limits<double>::max();
inline const double kDenormMin = std::numeric_limits<double>::denorm_min();
inline const double kBelowOne = std::nextafter(1.0, 0.0);
inline constexpr double kU = 0x1.0p-53;  // the unit roundoff

}  // namespace battery
