// SPDX-License-Identifier: MIT
// freqmc/core/error.hpp — the library's exception and its precondition macro.
#pragma once

#include <cassert>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace freqmc {

/// Thrown for bad input: the message names the parameter and the value.
class invalid_argument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {

/// A vector v written as (v_0, …, v_{Dim−1}) in a message (see detail::text).
template <class Vector, int Dim>
struct ComponentsText {
  const Vector& v;
  friend std::ostream& operator<<(std::ostream& os, const ComponentsText& t) {
    os << '(';
    for (int j = 0; j < Dim; ++j) os << (j == 0 ? "" : ", ") << t.v[j];
    return os << ')';
  }
};

/// Builds a message from its parts (numbers printed with 17 significant digits)
/// and throws freqmc::invalid_argument.
template <class... Parts>
[[noreturn]] void fail(const Parts&... parts) {
  std::ostringstream os;
  os.precision(17);
  os << "freqmc: ";
  (os << ... << parts);
  throw invalid_argument(os.str());
}

}  // namespace detail
}  // namespace freqmc

/// Precondition checks inside hot loops (unchecked indexing, stream indices). Define
/// FREQMC_ASSERT before including any freqmc header to route them elsewhere, to a
/// handler that throws or to nothing; the functions that use it are not noexcept.
#ifndef FREQMC_ASSERT
#define FREQMC_ASSERT(condition) assert(condition)
#endif
