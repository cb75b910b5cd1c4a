// SPDX-License-Identifier: MIT
// freqmc/core/error.hpp — the library's exception and its precondition macro.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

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

// The parts of a message, appended to a string without iostreams (<sstream> and
// <locale> would cost every includer, the samplers too, a third of a second):
// text, characters, integers in decimal, and floating-point numbers as the fewest
// significant digits (15, 16 or 17) that read back as the same double: 1e-12, not
// 9.9999999999999998e-13 (printf and strtod use the "C" locale's decimal point unless
// a program calls setlocale, which it then also does for its own output).
inline void append_part(std::string& out, const char* text) { out += text; }
inline void append_part(std::string& out, const std::string& text) { out += text; }
inline void append_part(std::string& out, char c) { out += c; }
inline void append_part(std::string& out, bool b) { out += b ? "true" : "false"; }
inline void append_part(std::string& out, double v) {
  char buffer[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (digits == 17 || std::strtod(buffer, nullptr) == v || v != v) break;
  }
  out += buffer;
}
inline void append_part(std::string& out, float v) { append_part(out, static_cast<double>(v)); }
inline void append_part(std::string& out, long double v) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.17Lg", v);
  out += buffer;
}
template <class Integer, std::enable_if_t<std::is_integral_v<Integer>, int> = 0>
void append_part(std::string& out, Integer v) {
  char buffer[24];
  if constexpr (std::is_signed_v<Integer>)
    std::snprintf(buffer, sizeof buffer, "%lld", static_cast<long long>(v));
  else
    std::snprintf(buffer, sizeof buffer, "%llu", static_cast<unsigned long long>(v));
  out += buffer;
}
template <class Enum, std::enable_if_t<std::is_enum_v<Enum>, int> = 0>
void append_part(std::string& out, Enum v) {
  append_part(out, static_cast<std::underlying_type_t<Enum>>(v));
}

/// A complex number (anything with real() and imag(), so that <complex> is not
/// included here) as (re,im), as iostreams write it.
template <class Complex, class = decltype(std::declval<const Complex&>().imag())>
void append_part(std::string& out, const Complex& z) {
  out += '(';
  append_part(out, z.real());
  out += ',';
  append_part(out, z.imag());
  out += ')';
}

/// A vector v written as (v_0, …, v_{Dim−1}) in a message (see detail::text).
template <class Vector, int Dim>
struct ComponentsText {
  const Vector& v;
};
template <class Vector, int Dim>
void append_part(std::string& out, const ComponentsText<Vector, Dim>& t) {
  using Index = decltype(t.v.size());  // std::size_t for std::array, Eigen::Index for Eigen
  out += '(';
  for (Index j = 0; j < static_cast<Index>(Dim); ++j) {
    if (j > 0) out += ", ";
    append_part(out, t.v[j]);
  }
  out += ')';
}

/// Builds a message from its parts (doubles in the fewest digits that are exact) and
/// throws freqmc::invalid_argument; built without exceptions (-fno-exceptions), writes
/// the message to stderr and aborts.
template <class... Parts>
[[noreturn]] void fail(const Parts&... parts) {
  std::string message = "freqmc: ";
  (append_part(message, parts), ...);
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
  throw invalid_argument(message);
#else
  std::fprintf(stderr, "%s\n", message.c_str());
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
