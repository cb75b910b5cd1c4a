// SPDX-License-Identifier: MIT
// freqmc/core/error.hpp — the library's exception and its precondition macro.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <locale>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "freqmc/sequences/config.hpp"

/// Frequency analysis of Monte-Carlo and other numerical integration schemes (F. Durand,
/// "A Frequency Analysis of Monte-Carlo and other Numerical Integration Schemes",
/// MIT-CSAIL-TR-2011-052): the error of a sampling pattern S(x) = Σ_i w_i δ(x − x_i) on
/// an integrand f is the aliasing at DC of their spectra, I_N − I = (Ŝ(0) − 1)·f̂(0) +
/// Σ_{k≠0} f̂(k)·conj(Ŝ(k)), with f̂(k) = ∫ f(x) e^{−2πi k·x} dx and
/// Ŝ(k) = Σ_i w_i e^{−2πi k·x_i} on the unit torus [0,1)^Dim.
namespace freqmc {

/// Thrown for bad input: the message names the parameter and the value.
class invalid_argument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {

/// A part of a message; a double as the fewest significant digits (15, 16 or 17) that
/// read back as the same double: 1e-12, not 9.9999999999999998e-13. Other numbers keep
/// the stream's precision, 17 digits in fail().
template <class Part>
void write_part(std::ostream& os, const Part& part) {
  os << part;
}
inline void write_part(std::ostream& os, double v) {
  for (int digits = 15; digits < 17; ++digits) {
    std::ostringstream shorter;
    shorter.imbue(std::locale::classic());
    shorter.precision(digits);
    shorter << v;
    std::istringstream back(shorter.str());
    back.imbue(std::locale::classic());
    double read = 0.0;
    if (back >> read && read == v) {
      os << shorter.str();
      return;
    }
  }
  std::ostringstream exact;
  exact.imbue(std::locale::classic());
  exact.precision(17);
  exact << v;
  os << exact.str();
}

/// A vector v written as (v_0, …, v_{Dim−1}) in a message (see detail::text).
template <class Vector, int Dim>
struct ComponentsText {
  const Vector& v;
  friend std::ostream& operator<<(std::ostream& os, const ComponentsText& t) {
    os << '(';
    for (int j = 0; j < Dim; ++j) {
      if (j > 0) os << ", ";
      write_part(os, t.v[j]);
    }
    return os << ')';
  }
};

/// Builds a message from its parts (doubles in the fewest digits that are exact) and
/// throws freqmc::invalid_argument; built without exceptions (-fno-exceptions), writes
/// the message to stderr and aborts.
template <class... Parts>
[[noreturn]] void fail(const Parts&... parts) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(17);
  os << "freqmc: ";
  (write_part(os, parts), ...);
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
  throw invalid_argument(os.str());
#else
  std::fprintf(stderr, "%s\n", os.str().c_str());
  std::abort();
#endif
}

/// Refuses an enumerator outside an enumeration's `count` values (a cast from an integer).
template <class Enum>
void check_enum(Enum value, int count, const char* what) {
  const auto v = static_cast<long long>(value);
  if (v < 0 || v >= count) fail(what, " = ", v, " is not one of its ", count, " values");
}

/// Throws `e` again with `context` (the realization, the cell…) in front of its message.
template <class... Parts>
[[noreturn]] void rethrow_with(const invalid_argument& e, const Parts&... context) {
  std::string message = e.what();
  const std::string prefix = "freqmc: ";
  if (message.compare(0, prefix.size(), prefix) == 0) message.erase(0, prefix.size());
  fail(context..., ": ", message);
}

}  // namespace detail
}  // namespace freqmc
